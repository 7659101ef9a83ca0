// Parameters set on an instance, and frames rendered to EXR files.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "crackfx/status.h"
#include "io/exr_write.h"
#include "job/param_text.h"
#include "job/passes.h"
#include "job/shot_key.h"
#include "ofx/instance.h"

namespace crackfx::job {

// Sets every value on the instance (keys when `keyed`), then tells the plug-in which
// parameters changed (at time `time`). Unknown names fail with the closest known name.
Status applySettings(host::Instance& instance, const std::vector<ParamSetting>& settings,
                     double time);

// Metadata of a frame: the plug-in and its version, the context, and every parameter's value
// at `time` ("crackfx:param:NAME"). Deterministic: no clocks, hosts or users.
std::vector<std::pair<std::string, std::string>> frameMetadata(const host::Instance& instance,
                                                               double time);

struct OutputOptions {
  std::string pattern;       // "out/shot.####.exr"; without a pattern only one frame
  bool floatPixels = false;  // 32-bit float channels instead of half
  io::ExrCompression compression = io::ExrCompression::Zip;
  int tiles = 1;  // render each frame as this many horizontal strips
};

// What frame `frame`'s file carries besides its pixels: frameMetadata (less the pass parameter
// and plus "crackfx:layers" when `plan` is given), the inputs' identity and, last, the shot key.
Status frameWriteOptions(const host::Instance& instance, const OutputOptions& output,
                         const PassPlan* plan, int frame, io::ExrWriteOptions* options);

// Told about each frame; the CLI shows progress with it.
class FrameObserver {
 public:
  virtual ~FrameObserver() = default;
  virtual void frameStarted(int index, int count, int frame) {}
  virtual void frameWritten(int index, int count, int frame, const std::string& path) {}
  // Something the user should know about the frames written (a value a half cannot hold).
  virtual void warning(const std::string& text) {}
};

// Checks the output before any work: a pattern when there are several frames, a writable
// folder.
Status checkOutput(const OutputOptions& output, const std::vector<int>& frames);
// The first of those checks alone, for a shot planned here and rendered elsewhere (a farm).
Status checkOutputPattern(const std::string& pattern, const std::vector<int>& frames);

// An input file named by a clip: a still, or a sequence pattern (####, %04d).
struct InputFile {
  std::string clip, path;
};
// Fails when a frame's output would replace an input's file (the same file, however spelt):
// an --out that names the plate would lose it.
Status checkOutputSparesInputs(const std::string& pattern, const std::vector<int>& frames,
                               const std::vector<InputFile>& inputs);

// Renders `frames` in order inside one Begin/EndSequenceRender and writes each as an EXR,
// atomically. Stops at the first failure; `written` counts the frames written.
Status renderToFiles(host::Instance& instance, const std::vector<int>& frames,
                     const OutputOptions& output, FrameObserver* observer, int* written);

// The same, but each frame is rendered once per pass of `plan` (the pass parameter set to
// that option before its render, in the plan's order) and written as one EXR whose channels
// are the passes' (passes.h). The parameter is not keyed: it must have no keys.
Status renderPassesToFiles(host::Instance& instance, const std::vector<int>& frames,
                           const OutputOptions& output, const PassPlan& plan,
                           FrameObserver* observer, int* written);

}  // namespace crackfx::job
