#include "clips.h"

#include "properties.h"
#include "suites.h"

namespace crackfx::ofx {

const std::array<ClipSpec, kClipCount>& clipSpecs() {
  static const std::array<ClipSpec, kClipCount> specs = {{
      {ClipId::Source, kOfxImageEffectSimpleSourceClipName, "Source", false, false, false},
      {ClipId::FrontMatte, "FrontMatte", "Front Matte", false, true, true},
      {ClipId::BackMatte, "BackMatte", "Back Matte", true, true, true},
      {ClipId::Background, "Background", "Background", true, false, true},
      {ClipId::ShadowMatte, "ShadowMatte", "Shadow Matte", true, true, true},
      {ClipId::BackTexture, "BackTexture", "Back Texture", true, false, true},
      {ClipId::SideTexture, "SideTexture", "Side Texture", true, false, true},
      {ClipId::Output, kOfxImageEffectOutputClipName, "Output", false, false, false},
  }};
  return specs;
}

const ClipSpec& clipSpec(ClipId id) {
  return clipSpecs()[static_cast<std::size_t>(id)];
}

OfxStatus describeClips(OfxImageEffectHandle descriptor, bool general) {
  for (const ClipSpec& spec : clipSpecs()) {
    if (!clipInContext(spec, general)) continue;
    OfxPropertySetHandle handle = nullptr;
    OfxStatus status = suites().imageEffect->clipDefine(descriptor, spec.name, &handle);
    if (status != kOfxStatOK) return status;
    Properties clip(handle);
    clip.set(kOfxPropLabel, spec.label);
    if (spec.acceptsAlpha) {
      clip.setStrings(kOfxImageEffectPropSupportedComponents,
                      {kOfxImageComponentRGBA, kOfxImageComponentAlpha});
    } else {
      clip.setStrings(kOfxImageEffectPropSupportedComponents, {kOfxImageComponentRGBA});
    }
    clip.set(kOfxImageClipPropOptional, spec.optional ? 1 : 0);
    clip.set(kOfxImageEffectPropSupportsTiles, 1);
    clip.set(kOfxImageEffectPropTemporalClipAccess, 0);
  }
  return kOfxStatOK;
}

}  // namespace crackfx::ofx
