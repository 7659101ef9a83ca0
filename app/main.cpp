// crackfx: the command-line OpenFX host and the built-in demo in one program. The host's
// library knows nothing of the demo's scenes; here their commands are put side by side.
#include "cli/commands.h"
#include "demo_command.h"

int main(int argc, char** argv) {
  using namespace crackfx;
  return cli::runCommand(argc, argv,
                         {cli::renderCommand(), cli::describeCommand(), cli::bakeCommand(),
                          cli::farmCommand(), demo::demoCommand()});
}
