// The parameter table (param_table.h) through the OFX parameter suite: describing it to a host
// and reading every value at a render time.
#pragma once

#include <vector>

#include "crackfx/status.h"
#include "ofxImageEffect.h"
#include "param_table.h"

namespace crackfx::ofx {

// kOfxImageEffectActionDescribeInContext: defines the groups, every table entry (with core's
// defaults) and, on hosts with paged layout, one page holding them all.
OfxStatus describeParams(OfxImageEffectHandle descriptor);

// One handle per table entry, in table order; null where the host has no such parameter (a
// limited host may lack a parameter type): that entry keeps core's default.
struct ParamHandles {
  std::vector<OfxParamHandle> handles;
};

// kOfxActionCreateInstance: looks every table entry up in the instance. Fails only without a
// parameter set at all.
OfxStatus fetchParamHandles(OfxImageEffectHandle instance, ParamHandles& out);

// Every parameter's value at `time` (frames) over core's defaults for this frame size (core
// pixels), so fields without an entry still get core's default. Values outside an entry's hard
// limits are clamped into them (a host should have done so). `pixelAspect`: OFX canonical x is
// pixel x times the pixel aspect ratio; core works in square full-resolution pixels, so handle
// positions are divided by it. Lengths and areas (ParamDef::unit) come from the host in pixels at
// 1080 lines and are converted to canonical pixels of this frame height. A value the host cannot
// give keeps its default, with a warning.
Status readSettings(const ParamHandles& params, OfxTime time, int frameWidth, int frameHeight,
                    double pixelAspect, Settings& out, Diagnostics& diagnostics);

}  // namespace crackfx::ofx
