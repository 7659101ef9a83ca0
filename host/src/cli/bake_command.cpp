// `crackfx bake`: loads the effect with the clips and parameters `render` would use and presses
// its Bake Simulation button (kOfxActionInstanceChanged, as a user in a compositor would), so the
// shot's simulation is written into its Cache Folder once, before the frames are rendered.
#include <cstdio>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/console.h"
#include "cli/render_setup.h"
#include "io/temp_files.h"
#include "job/profile.h"

namespace crackfx::cli {
namespace {

constexpr const char* kBakeButton = "bakeSimulation";

void help() {
  std::fputs(
      "usage: crackfx bake [render options]\n"
      "\n"
      "Bakes a shot's simulation: loads the effect with the clips and parameters of the same\n"
      "`crackfx render` command line and presses its Bake Simulation button, which simulates\n"
      "the pieces' fall once, to rest, and writes it into Cache Folder (--set\n"
      "cacheFolder=DIR, a folder every render node sees). Renders of the shot then read it\n"
      "and never simulate. A shot whose simulation is already there is left as it is. The\n"
      "inputs are read at the first of --frames. Options that only shape output files (--out,\n"
      "--float, --tiles, --passes, --resume) are accepted and ignored; --render-scale S\n"
      "bakes the simulation of the proxy at S, the one renders at S read.\n"
      "\n",
      stdout);
  printRenderOptions();
  std::fputs(
      "\n"
      "example:\n"
      "  crackfx bake --clip Source=plate.exr --clip FrontMatte=fh.exr --clip BackMatte=bh.exr \\\n"
      "      --set cacheFolder=/shared/cache\n",
      stdout);
}

Status bake(const Args& args, Console& console) {
  // Stopped, a bake ends at once and says so (its file is renamed into place whole, or not).
  io::setStopNote("the bake did not finish (its simulation file is there whole or not at all)");
  io::installTempFileCleanup();
  RenderSetup shot(args, console);
  Status status = shot.open(RenderSetup::Purpose::Bake);
  if (!status.ok()) return status;
  host::Instance& instance = shot.instance();
  if (instance.param(kBakeButton) == nullptr) {
    return Status::error("plug-in " + instance.plugin()->id() + " has no " + kBakeButton +
                         " button, so it has no simulation to bake; render it directly");
  }
  return instance.paramsChanged({kBakeButton}, shot.frames().front());
}

}  // namespace

int runBakeCommand(int argc, char** argv) {
  Args args;
  if (int exit = parseRenderCommandLine(argc, argv, help, &args); exit >= 0) return exit;
  job::profile::reportSinceProcessStart("start (to bake)");
  Console console(args.has("quiet"), args.has("verbose"));
  const Status status = bake(args, console);
  if (!status.ok()) {
    console.error(status.message());
    return 1;
  }
  char summary[64];
  std::snprintf(summary, sizeof summary, "baked in %.1f s", console.elapsedSeconds());
  console.info(summary);
  return 0;
}

Command bakeCommand() {
  return {"bake",
          "  crackfx bake [render options]          (the shot's simulation into its Cache Folder)",
          runBakeCommand};
}

}  // namespace crackfx::cli
