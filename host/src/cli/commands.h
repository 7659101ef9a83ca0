// The commands of a crackfx program, and `crackfx COMMAND ...` dispatched to them. Each
// command returns the process exit code: 0 only when everything asked for was done, 1 for a
// failed render or bad input, 2 for a bad command line. The host has four (render, describe, bake,
// farm); a program puts them beside its own (the demo's) in main().
#pragma once

#include <string>
#include <vector>

namespace crackfx::cli {

struct Command {
  std::string name;   // "render"
  std::string usage;  // its lines of `crackfx --help`, each starting with "crackfx NAME"
  int (*run)(int argc, char** argv) = nullptr;  // argv[0] is the command's name
};

Command renderCommand();
Command describeCommand();
Command bakeCommand();  // the shot's simulation into its Cache Folder (bake_command.cpp)
Command farmCommand();  // a shot on Slurm, or its chunks for another manager (farm_command.cpp)

// Runs the command named by argv[1] with the arguments after the program's name; also
// --help (every command's usage) and --version.
int runCommand(int argc, char** argv, const std::vector<Command>& commands);

}  // namespace crackfx::cli
