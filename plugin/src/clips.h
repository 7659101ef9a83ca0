// The effect's clips per context, and describing them to the host.
//   General: Source, FrontMatte, optional BackMatte (without it a one-layer crack), Background,
//            ShadowMatte, BackTexture, SideTexture.
//   Filter:  Source only; its alpha is the front matte and there is no back half.
#pragma once

#include <array>

#include "ofxImageEffect.h"

namespace crackfx::ofx {

enum class ClipId : int {
  Source,
  FrontMatte,
  BackMatte,
  Background,
  ShadowMatte,
  BackTexture,
  SideTexture,
  Output,
};
inline constexpr int kClipCount = 8;

struct ClipSpec {
  ClipId id;
  const char* name;   // the OFX clip name (ABI with saved projects: never rename)
  const char* label;  // what the user reads
  bool optional;
  bool acceptsAlpha;  // a matte: RGBA (its alpha is used) or Alpha
  bool generalOnly;   // not in the Filter context
};

const std::array<ClipSpec, kClipCount>& clipSpecs();
const ClipSpec& clipSpec(ClipId id);
inline bool clipInContext(const ClipSpec& spec, bool general) {
  return general || !spec.generalOnly;
}

// kOfxImageEffectActionDescribeInContext: defines the context's clips on `descriptor`.
OfxStatus describeClips(OfxImageEffectHandle descriptor, bool general);

}  // namespace crackfx::ofx
