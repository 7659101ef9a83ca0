// Writing rendered frames: RGBA OpenEXR (written with OpenEXR's own API), ZIP compressed unless
// asked otherwise,
// written atomically (a temporary file in the same folder, renamed when complete), with metadata
// that makes the file reproducible: two renders of the same frame are byte-identical files (no
// time stamps, host or user names).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crackfx/image.h"
#include "crackfx/status.h"

namespace crackfx::io {

class ExrRepeats;

// How the pixels are compressed; all but DWAA and DWAB are lossless. DWAA and DWAB are lossy for
// half channels named R, G, B or Y (32- and 16-line blocks), lossless for the others.
enum class ExrCompression { None, Rle, Zips, Zip, Piz, Dwaa, Dwab };

// "zip" -> ExrCompression::Zip (lower case names, as --compression takes them); false when
// `name` is none of them.
bool parseExrCompression(const std::string& name, ExrCompression* compression);
std::string exrCompressionNames();  // "none, rle, zips, zip, piz, dwaa, dwab"

struct ExrWriteOptions {
  bool floatPixels = false;  // 32-bit float channels; default half
  ExrCompression compression = ExrCompression::Zip;
  // String attributes written in this order (e.g. "crackfx:plugin", "crackfx:param:gain").
  std::vector<std::pair<std::string, std::string>> attributes;
  std::optional<int> frame = 0;   // written as the int attribute "crackfx:frame" when set
  double pixelAspectRatio = 1.0;  // the EXR pixelAspectRatio attribute: pixel width / height
  // A sequence's last file (io/exr_repeat.h): a frame with the same pixels copies its compressed
  // pixel data instead of compressing them again. Null: every frame is compressed.
  std::shared_ptr<ExrRepeats> repeats;
  // When given: set to whether a sample rounded to half was over the half range (written as
  // +-65504; maybe one of a component not written as half: look for it to be sure); left as it
  // is when the pixels were copied from the last file, which had the same samples, and when the
  // write fails.
  bool* overHalfRange = nullptr;
};

// `rgba`: 4 channels, rows bottom to top (row 0 is written last, as the bottom of the file).
Status writeExrAtomic(const std::string& path, const Image& rgba, const ExrWriteOptions& options);

// Writes `path` through a hidden temporary file in the same folder: `write(temp)` fills it, and
// it is renamed to `path` when complete; on a failure or a signal it is removed.
Status writeFileAtomically(const std::string& path,
                           const std::function<Status(const std::string& temp)>& write);

// The folder part of `path`: "." for a bare file name, "/" for a file at the root.
std::string folderOf(const std::string& path);

// Fails with a clear message when `folder` does not exist or is not writable.
Status checkWritableFolder(const std::string& folder);

}  // namespace crackfx::io
