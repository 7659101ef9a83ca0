// Files of the demo (OpenImageIO, through its module): the scene's inputs as PNG and EXR,
// rendered frames read back, PNG pictures and animated GIFs. Every file is written to a hidden
// temporary file in its folder and renamed when complete, so a failed or interrupted demo leaves
// no half file.
#pragma once

#include <string>
#include <vector>

#include "crackfx/status.h"
#include "demo_scenes.h"
#include "pictures.h"

namespace crackfx::demo {

// A DemoImage (rows bottom to top) as a file: RGBA images as 8-bit sRGB RGB (`.png`) or float
// RGBA (`.exr`); one-channel mattes as raw 8-bit grey (`.png`) or a float "Y" channel (`.exr`),
// which `crackfx render` reads as luma mattes.
Status writeDemoImage(const std::string& path, const DemoImage& image);

// A rendered frame's RGB (alpha ignored: the demo's frames are opaque), top row first.
Status readFrameRgb(const std::string& path, LinearRgb* out);

Status writePicture(const std::string& path, const Picture& picture);

// An animated GIF that loops forever, `framesPerSecond` (GIF delays are whole hundredths of a
// second: 24 fps plays at 25). Every picture has the same size.
Status writeAnimatedGif(const std::string& path, const std::vector<Picture>& pictures,
                        int framesPerSecond);

// Text, atomically (params.json, scripts).
Status writeTextFile(const std::string& path, const std::string& text, bool executable);

}  // namespace crackfx::demo
