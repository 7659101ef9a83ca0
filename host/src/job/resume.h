// Resuming a render (render --resume; a requeued or restarted farm task): the frames whose file
// is already this shot's finished frame are left as they are and the rest are rendered. A
// finished frame is recognised by its content: an OpenEXR file that reads to its last pixel and
// whose shot key (shot_key.h) is the one this render would write for that frame. A missing,
// half-written, foreign or stale file (other parameters, inputs, plug-in or program version) is
// rendered again.
#pragma once

#include <vector>

#include "crackfx/status.h"
#include "job/passes.h"
#include "job/render_job.h"
#include "ofx/instance.h"

namespace crackfx::job {

struct FrameSplit {
  std::vector<int> finished;  // in the order asked
  std::vector<int> missing;   // the frames still to render, in the order asked
};

// Sorts `frames` of the render `instance` + `output` (+ `plan` for --passes) into finished and
// missing ones.
Status splitFinishedFrames(const host::Instance& instance, const std::vector<int>& frames,
                           const OutputOptions& output, const PassPlan* plan, FrameSplit* split);

}  // namespace crackfx::job
