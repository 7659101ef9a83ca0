// `crackfx demo`: renders the built-in example scenes through the host's C++ API, as a
// command of the crackfx program (app/main.cpp puts it beside the host's commands).
#pragma once

#include "cli/commands.h"

namespace crackfx::demo {

// "demo", its usage line and its entry point (0 only when every frame was written).
cli::Command demoCommand();

}  // namespace crackfx::demo
