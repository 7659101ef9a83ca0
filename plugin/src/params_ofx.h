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

// One handle per table entry, in table order.
struct ParamHandles {
  std::vector<OfxParamHandle> handles;
};

// kOfxActionCreateInstance: looks every table entry up in the instance.
OfxStatus fetchParamHandles(OfxImageEffectHandle instance, ParamHandles& out);

// Every parameter's value at `time` (frames) over core's defaults for this frame size (canonical
// pixels), so fields without an entry still get core's default.
Status readSettings(const ParamHandles& params, OfxTime time, int frameWidth, int frameHeight,
                    Settings& out);

}  // namespace crackfx::ofx
