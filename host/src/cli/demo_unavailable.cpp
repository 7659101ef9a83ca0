// Stand-in for `crackfx demo` while src/demo/demo_command.cpp does not exist.
#include <cstdio>

#include "demo/demo_command.h"

namespace crackfx {

int runDemoCommand(int, char**) {
  std::fprintf(stderr,
               "crackfx: the demo command is not available in this build yet; render your own "
               "plate with `crackfx render --clip Source=plate.png ...`\n");
  return 2;
}

}  // namespace crackfx
