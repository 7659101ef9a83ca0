// The crackfx commands. Each returns the process exit code: 0 only when everything asked for
// was done, 1 for a failed render or bad input, 2 for a bad command line.
#pragma once

namespace crackfx::cli {

int runCli(int argc, char** argv);
int runRenderCommand(int argc, char** argv);    // argv[0] == "render"
int runDescribeCommand(int argc, char** argv);  // argv[0] == "describe"
int runBakeCommand(int argc, char** argv);      // argv[0] == "bake"
int runFarmCommand(int argc, char** argv);      // argv[0] == "farm"

}  // namespace crackfx::cli
