// What `crackfx render` builds from its options before the first frame: the plug-in loaded and
// described, the clips read from their files, the project, and an instance with every parameter
// set. `crackfx bake` and `crackfx farm` build the same shot from the same options.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/console.h"
#include "crackfx/status.h"
#include "job/param_text.h"
#include "job/passes.h"
#include "job/render_job.h"
#include "job/session.h"
#include "ofx/instance.h"

namespace crackfx::io {
class ColourConfig;
}

namespace crackfx::cli {

// Every option of `crackfx render`, and their help text.
const std::vector<OptionSpec>& renderOptionSpecs();
void printRenderOptions();

// Parses the command line of a command taking render's options (argv[0] is the command): on a
// bad command line prints the error and returns 2, on --help prints `help` and returns 0;
// returns -1 when the command should go on with `args`.
int parseRenderCommandLine(int argc, char** argv, void (*help)(), Args* args);

class RenderSetup {
 public:
  enum class Purpose {
    Render,  // frames are written: --out is required and its folder checked
    Bake,    // the simulation is baked: --out is not needed
  };
  RenderSetup(const Args& args, Console& console);
  ~RenderSetup();

  // Parses the options, loads the plug-in, reads the clips and creates the instance with its
  // parameters set. For Render also checks the output and removes the temporary files of dead
  // renders from its folder.
  Status open(Purpose purpose);

  host::Instance& instance() { return *instance_; }
  const std::vector<int>& frames() const { return frames_; }
  void setFrames(std::vector<int> frames) { frames_ = std::move(frames); }
  const job::OutputOptions& output() const { return output_; }
  const job::PassPlan* passes() const { return multiPass_ ? &passes_ : nullptr; }

  // Renders frames() to their files; `written` counts the files written.
  Status render(int* written);
  // Destroys the instance and unloads the plug-in (timed as the teardown).
  void close();

 private:
  struct ClipArg {
    std::string name, path;
  };
  Status parseOptions(Purpose purpose);
  void removeTempFilesOfDeadRenders();
  Status openClips(const host::Effect& descriptor,
                   std::map<std::string, std::shared_ptr<host::ClipSource>>* sources);
  bool loadsImageModule() const;
  Status projectFor(const std::map<std::string, std::shared_ptr<host::ClipSource>>& sources,
                    host::ProjectSettings* project);

  const Args& args_;
  Console& console_;
  int threads_ = 0;
  double fps_ = 24.0;
  double par_ = 0.0;          // --par; 0: from the clip files
  double renderScale_ = 1.0;  // --render-scale
  int sizeW_ = 0, sizeH_ = 0;
  job::OutputOptions output_;
  std::vector<int> frames_;
  std::vector<ClipArg> clips_;
  std::map<std::string, std::string> colourSpaces_;
  std::vector<job::ParamSetting> settings_;
  bool multiPass_ = false;  // --passes
  job::PassRequest passRequest_;
  job::PassPlan passes_;
  std::unique_ptr<io::ColourConfig> colour_;
  std::unique_ptr<job::Session> session_;
  host::Plugin* plugin_ = nullptr;
  std::unique_ptr<host::Instance> instance_;
};

}  // namespace crackfx::cli
