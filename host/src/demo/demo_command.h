// `crackfx demo`: renders the built-in example scenes. The CLI dispatches `crackfx demo ...`
// here with the arguments after the program name (argv[0] is "demo").
#pragma once

namespace crackfx {

// Returns the process exit code (0 only when every frame was written).
int runDemoCommand(int argc, char** argv);

}  // namespace crackfx
