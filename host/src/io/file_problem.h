// Why a file a user named cannot be read, in one sentence that names it and the fix.
#pragma once

#include <string>

#include "crackfx/status.h"

namespace crackfx::io {

// Success when `path` is a readable file; else an error naming `what` (e.g. "clip Source image",
// "parameters file") and `path`: it is missing, a folder (give `kind`, e.g. "an image file"), or
// not readable.
Status fileProblem(const std::string& what, const std::string& path, const std::string& kind);

}  // namespace crackfx::io
