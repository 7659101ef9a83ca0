#include "job/resume.h"

#include "io/exr_check.h"
#include "job/output_pattern.h"

namespace crackfx::job {

Status splitFinishedFrames(const host::Instance& instance, const std::vector<int>& frames,
                           const OutputOptions& output, const PassPlan* plan, FrameSplit* split) {
  *split = FrameSplit();
  OutputPattern pattern;
  Status status = parseOutputPattern(output.pattern, &pattern);
  if (!status.ok()) return status;
  for (int frame : frames) {
    io::ExrWriteOptions expected;
    status = frameWriteOptions(instance, output, plan, frame, &expected);
    if (!status.ok()) return status;
    const std::string path = pattern.pathFor(frame);
    // The header first (cheap); the pixels are read only for a file that claims to be the frame.
    const bool finished =
        io::exrStringAttribute(path, kShotKeyAttribute) == expected.attributes.back().second &&
        io::exrReadsWhole(path);
    (finished ? split->finished : split->missing).push_back(frame);
  }
  return Status::success();
}

}  // namespace crackfx::job
