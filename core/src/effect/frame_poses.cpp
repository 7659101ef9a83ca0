#include "effect/frame_poses.h"

#include <algorithm>

namespace crackfx::fracture {
namespace {

// Sample i at the centre of the i-th of `samples` equal parts of a shutter centred on t: one
// sample is the frame's own time exactly.
double shutterSampleTime(const EffectParams& p, const FrameTime& time, int i) {
  const int n = p.motionBlur.samples;
  const double open = p.motionBlur.shutterDegrees / 360.0 * time.frameDuration;
  return time.t + ((i + 0.5) / n - 0.5) * open;
}

}  // namespace

Status framePoses(SimTimeline& timeline, const EffectParams& p, const FrameTime& time, bool motion,
                  bool blurred, int threads, FramePoses& out, Diagnostics* diagnostics) {
  if (Status s = timeline.posesAt(time.t, out.poses, diagnostics, threads, time.cancelled); !s)
    return s;
  if (motion) {
    if (Status s = timeline.posesAt(time.t + time.frameDuration, out.motionEndPoses, nullptr,
                                    threads, time.cancelled);
        !s)
      return s;
    out.motionFrames = 1.0;
  }
  if (!blurred) return Status::success();
  const int n = p.motionBlur.samples;
  out.shutter.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const double ti = shutterSampleTime(p, time, i);
    if (Status s =
            timeline.posesAt(ti, out.shutter[std::size_t(i)], nullptr, threads, time.cancelled);
        !s)
      return s;
  }
  return Status::success();
}

double latestPoseTime(const EffectParams& p, const FrameTime& time, bool motion, bool blurred) {
  double latest = time.t;
  if (motion) latest = std::max(latest, time.t + time.frameDuration);
  if (blurred) latest = std::max(latest, shutterSampleTime(p, time, p.motionBlur.samples - 1));
  return latest;
}

}  // namespace crackfx::fracture
