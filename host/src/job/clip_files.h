// Clip images from files: a still (one file for every frame) or a sequence (a path with ####
// or %04d, one file per frame, read when the plug-in asks for that frame).
#pragma once

#include <memory>
#include <string>

#include "crackfx/status.h"
#include "ofx/clip.h"

namespace crackfx::io {
class ColourConfig;
}

namespace crackfx::job {

struct ClipFile {
  std::string clip;         // OFX clip name, e.g. "Source"
  std::string path;         // file, or sequence pattern
  std::string colourSpace;  // empty: the default for the file (io::defaultColourSpace)
  bool matte = false;       // mattes are raw data and luma mattes by default
  bool alphaOnly = false;   // keep the alpha alone (a matte clip that takes Alpha images)
};

// Opens the file (for a sequence: the frame `firstFrame`) so that bad files fail now, before
// any frame is rendered: an EXR's header is checked now and its pixels read when the plug-in
// fetches them (a frame refused by its size is never read); other files are read now.
// `colour` must outlive the source.
Status openClipFile(const io::ColourConfig& colour, const ClipFile& file, int firstFrame,
                    std::shared_ptr<host::ClipSource>* source);

}  // namespace crackfx::job
