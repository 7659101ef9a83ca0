// The poses a fracture frame renders, sampled from the simulation timeline.
#pragma once

#include "crackfx/effect.h"
#include "crackfx/render.h"
#include "crackfx/simulation.h"
#include "effect/fracture_phase.h"

namespace crackfx::fracture {

// The poses a frame renders: its own, a frame on (with `motion`, for the Motion output), and the
// shutter's (with `blurred`, for motion blur). A simulation it has to run uses at most `threads`.
Status framePoses(SimTimeline& timeline, const EffectParams& p, const FrameTime& time, bool motion,
                  bool blurred, int threads, FramePoses& out, Diagnostics* diagnostics);

// The latest time framePoses asks the timeline for, with the same `motion` and `blurred`: how far
// a simulation run ahead for the frame must go.
double latestPoseTime(const EffectParams& p, const FrameTime& time, bool motion, bool blurred);

}  // namespace crackfx::fracture
