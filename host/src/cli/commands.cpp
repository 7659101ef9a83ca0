#include "cli/commands.h"

#include <cstdio>
#include <cstring>

#include "demo/demo_command.h"

#ifndef CRACKFX_VERSION
#define CRACKFX_VERSION "0.0.0"
#endif

namespace crackfx::cli {
namespace {

void usage(std::FILE* out) {
  std::fputs(
      "crackfx " CRACKFX_VERSION
      " - the Cartoon Crack & Shatter effect, and an OpenFX host\n"
      "\n"
      "usage:\n"
      "  crackfx render --clip Source=plate.png [--clip NAME=FILE...] [--set NAME=VALUE...]\n"
      "                 [--frames 1-96] --out out/shot.####.exr [options]\n"
      "  crackfx describe [PLUGIN-ID | BUNDLE-OR-FOLDER] [--json]\n"
      "  crackfx bake [render options]          (the shot's simulation into its Cache Folder)\n"
      "  crackfx farm slurm|chunks [farm options] -- [render options]\n"
      "  crackfx demo [--out out/demo]\n"
      "  crackfx --version\n"
      "\n"
      "`crackfx COMMAND --help` gives every option of a command.\n",
      out);
}

}  // namespace

int runCli(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const char* command = argv[1];
  if (!std::strcmp(command, "render")) return runRenderCommand(argc - 1, argv + 1);
  if (!std::strcmp(command, "describe")) return runDescribeCommand(argc - 1, argv + 1);
  if (!std::strcmp(command, "bake")) return runBakeCommand(argc - 1, argv + 1);
  if (!std::strcmp(command, "farm")) return runFarmCommand(argc - 1, argv + 1);
  if (!std::strcmp(command, "demo")) return crackfx::runDemoCommand(argc - 1, argv + 1);
  if (!std::strcmp(command, "--version") || !std::strcmp(command, "version")) {
    std::printf("crackfx %s\n", CRACKFX_VERSION);
    return 0;
  }
  if (!std::strcmp(command, "--help") || !std::strcmp(command, "-h") ||
      !std::strcmp(command, "help")) {
    usage(stdout);
    return 0;
  }
  std::fprintf(stderr,
               "crackfx: error: unknown command '%s'; use render, bake, farm, describe or demo\n",
               command);
  return 2;
}

}  // namespace crackfx::cli
