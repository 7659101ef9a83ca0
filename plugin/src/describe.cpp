#include "describe.h"

#include <string>

#include "clips.h"
#include "params_ofx.h"
#include "plugin_info.h"
#include "suites.h"

namespace crackfx::ofx {

OfxStatus describe(OfxImageEffectHandle descriptor) {
  OfxPropertySetHandle handle = nullptr;
  if (OfxStatus s = suites().imageEffect->getPropertySet(descriptor, &handle); s != kOfxStatOK) {
    return s;
  }
  const Properties p(handle);
  p.set(kOfxPropLabel, kPluginLabel);
  p.set(kOfxPropShortLabel, kPluginShortLabel);
  p.set(kOfxPropLongLabel, kPluginLabel);
  p.set(kOfxPropPluginDescription, kPluginDescription);
  p.set(kOfxImageEffectPluginPropGrouping, kPluginGrouping);
  const int version[2] = {int(kPluginVersionMajor), int(kPluginVersionMinor)};
  p.setInts(kOfxPropVersion, version, 2);
  p.set(kOfxPropVersionLabel, kPluginVersionLabel);

  p.setStrings(kOfxImageEffectPropSupportedContexts,
               {kOfxImageEffectContextGeneral, kOfxImageEffectContextFilter});
  // Float is asked for in the clip preferences; 8 and 16-bit are converted, for hosts that
  // work in them.
  p.setStrings(kOfxImageEffectPropSupportedPixelDepths,
               {kOfxBitDepthFloat, kOfxBitDepthShort, kOfxBitDepthByte});
  p.set(kOfxImageEffectPluginPropSingleInstance, 0);
  // crackfx::renderFrame may run concurrently (its caches are locked); it threads itself.
  p.set(kOfxImageEffectPluginRenderThreadSafety, kOfxImageEffectRenderFullySafe);
  p.set(kOfxImageEffectPluginPropHostFrameThreading, 0);
  p.set(kOfxImageEffectPropSupportsMultiResolution, 1);
  p.set(kOfxImageEffectPropSupportsTiles, 1);
  p.set(kOfxImageEffectPropTemporalClipAccess, 0);
  p.set(kOfxImageEffectPropSupportsMultipleClipDepths, 0);
  p.set(kOfxImageEffectPropSupportsMultipleClipPARs, 0);
  p.set(kOfxImageEffectPluginPropFieldRenderTwiceAlways, 0);
  p.set(kOfxImageEffectInstancePropSequentialRender, 0);  // any frame, any order, any node
  return kOfxStatOK;
}

OfxStatus describeInContext(OfxImageEffectHandle descriptor, const Properties& inArgs) {
  const std::string context = inArgs.getString(kOfxImageEffectPropContext);
  const bool general = context == kOfxImageEffectContextGeneral;
  if (!general && context != kOfxImageEffectContextFilter) return kOfxStatErrMissingHostFeature;
  if (OfxStatus s = describeClips(descriptor, general); s != kOfxStatOK) return s;
  return describeParams(descriptor);
}

}  // namespace crackfx::ofx
