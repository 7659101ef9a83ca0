// crackfx: the command-line OpenFX host. Everything is in the commands (src/cli/).
#include "cli/commands.h"

int main(int argc, char** argv) {
  return crackfx::cli::runCli(argc, argv);
}
