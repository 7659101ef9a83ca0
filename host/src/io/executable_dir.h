// Where the running program is: the folder its plug-ins, colour config and image module are
// looked for in.
#pragma once

#include <string>

namespace crackfx::io {

// The running executable's absolute path ("" when unknown).
std::string executablePath();

// The folder of the running executable ("" when unknown).
std::string executableDir();

}  // namespace crackfx::io
