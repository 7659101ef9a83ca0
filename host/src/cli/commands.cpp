#include "cli/commands.h"

#include <cstdio>
#include <new>

#ifndef CRACKFX_VERSION
#define CRACKFX_VERSION "0.0.0"
#endif

namespace crackfx::cli {

namespace {

void usage(const std::vector<Command>& commands, std::FILE* out) {
  std::fputs("crackfx " CRACKFX_VERSION
             " - the Cartoon Crack & Shatter effect, and an OpenFX host\n\nusage:\n",
             out);
  std::string names;
  for (const Command& command : commands) {
    std::fprintf(out, "%s\n", command.usage.c_str());
    names += (names.empty() ? "" : ", ") + ("crackfx " + command.name + " --help");
  }
  std::fprintf(out, "  crackfx --version\n\nEvery option of a command: %s.\n", names.c_str());
}

std::string commandList(const std::vector<Command>& commands) {
  std::string list;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == commands.size() ? " or " : ", ") + commands[i].name;
  }
  return list;
}

}  // namespace

int runCommand(int argc, char** argv, const std::vector<Command>& commands) {
  if (argc < 2) {
    usage(commands, stderr);
    return 2;
  }
  const std::string name = argv[1];
  for (const Command& command : commands) {
    if (command.name != name) continue;
    // The last resort of a command whose memory ran out where no message was made for it.
    try {
      return command.run(argc - 1, argv + 1);
    } catch (const std::bad_alloc&) {
      std::fputs(
          "crackfx: error: out of memory; give crackfx more (raise ulimit -v and "
          "ulimit -d, the cgroup's limit), or run fewer programs at once on this machine\n",
          stderr);
      return 1;
    }
  }
  if (name == "--version" || name == "version") {
    std::printf("crackfx %s\n", CRACKFX_VERSION);
    return 0;
  }
  if (name == "--help" || name == "-h" || name == "help") {
    usage(commands, stdout);
    return 0;
  }
  std::fprintf(stderr, "crackfx: error: unknown command '%s'; use %s\n", name.c_str(),
               commandList(commands).c_str());
  return 2;
}

}  // namespace crackfx::cli
