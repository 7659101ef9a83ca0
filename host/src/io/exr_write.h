// Writing rendered frames: RGBA OpenEXR (written with OpenEXR's own API), ZIP compressed,
// written atomically (a temporary file in the same folder, renamed when complete), with metadata
// that makes the file reproducible: two renders of the same frame are byte-identical files (no
// time stamps, host or user names).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crackfx/image.h"
#include "crackfx/status.h"

namespace crackfx::io {

struct ExrWriteOptions {
  bool floatPixels = false;  // 32-bit float channels; default half
  // String attributes written in this order (e.g. "crackfx:plugin", "crackfx:param:gain").
  std::vector<std::pair<std::string, std::string>> attributes;
  std::optional<int> frame = 0;   // written as the int attribute "crackfx:frame" when set
  double pixelAspectRatio = 1.0;  // the EXR pixelAspectRatio attribute: pixel width / height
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
