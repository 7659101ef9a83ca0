// kOfxActionDescribe and kOfxImageEffectActionDescribeInContext.
#pragma once

#include "ofxImageEffect.h"
#include "properties.h"

namespace crackfx::ofx {

OfxStatus describe(OfxImageEffectHandle descriptor);
OfxStatus describeInContext(OfxImageEffectHandle descriptor, const Properties& inArgs);

}  // namespace crackfx::ofx
