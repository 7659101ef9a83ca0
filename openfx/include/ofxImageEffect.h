/* crackfx's rendition of the OpenFX C API: the image effect API (contexts, clips, images, the
 * image effect actions and properties, and the image effect suite). Names, values and layouts
 * follow the OpenFX 1.4 specification; see ofxCore.h.
 *
 * Coordinates: canonical coordinates are full-resolution pixels of the project, origin
 * bottom-left, y up (doubles); pixel coordinates are canonical times the render scale (ints).
 * Images are stored bottom row first from kOfxImagePropData; rows are kOfxImagePropRowBytes
 * apart, which may be negative. */
#ifndef CRACKFX_OPENFX_OFXIMAGEEFFECT_H
#define CRACKFX_OPENFX_OFXIMAGEEFFECT_H

#include "ofxCore.h"
#include "ofxInteract.h"
#include "ofxMemory.h"
#include "ofxMessage.h"
#include "ofxMultiThread.h"
#include "ofxParam.h"

#ifdef __cplusplus
extern "C" {
#endif

/* OfxPlugin::pluginApi and apiVersion of an image effect. */
#define kOfxImageEffectPluginApi "OfxImageEffectPluginAPI"
#define kOfxImageEffectPluginApiVersion 1

typedef struct OfxImageEffectStruct* OfxImageEffectHandle;
typedef struct OfxImageClipStruct* OfxImageClipHandle;
typedef struct OfxImageMemoryStruct* OfxImageMemoryHandle;

/* ---- Components (values of kOfxImageEffectPropComponents and friends) -------------------- */

#define kOfxImageComponentNone "OfxImageComponentNone" /* unconnected clip */
#define kOfxImageComponentRGBA "OfxImageComponentRGBA"
#define kOfxImageComponentRGB "OfxImageComponentRGB"
#define kOfxImageComponentAlpha "OfxImageComponentAlpha"
/* Removed in 1.4; listed because older plug-ins and hosts mention it. */
#define kOfxImageComponentYUVA "OfxImageComponentYUVA"

/* ---- Contexts (values of kOfxImageEffectPropContext / SupportedContexts) ----------------- */

#define kOfxImageEffectContextGenerator "OfxImageEffectContextGenerator" /* Output only */
#define kOfxImageEffectContextFilter "OfxImageEffectContextFilter"       /* Source -> Output */
#define kOfxImageEffectContextTransition "OfxImageEffectContextTransition"
#define kOfxImageEffectContextPaint "OfxImageEffectContextPaint"
#define kOfxImageEffectContextGeneral "OfxImageEffectContextGeneral" /* any clips */
#define kOfxImageEffectContextRetimer "OfxImageEffectContextRetimer"

/* ---- Object types (values of kOfxPropType) ----------------------------------------------- */

#define kOfxTypeImageEffectHost "OfxTypeImageEffectHost"
#define kOfxTypeImageEffect "OfxTypeImageEffect"
#define kOfxTypeImageEffectInstance "OfxTypeImageEffectInstance"
#define kOfxTypeClip "OfxTypeClip"
#define kOfxTypeImage "OfxTypeImage"

/* ---- Standard clip and parameter names --------------------------------------------------- */

#define kOfxImageEffectOutputClipName "Output"
#define kOfxImageEffectSimpleSourceClipName "Source"
#define kOfxImageEffectTransitionSourceFromClipName "SourceFrom"
#define kOfxImageEffectTransitionSourceToClipName "SourceTo"
#define kOfxImageEffectTransitionParamName "Transition" /* double, 0..1, Transition context */
#define kOfxImageEffectRetimerParamName "SourceTime"    /* double, Retimer context */

/* ---- Image effect actions ---------------------------------------------------------------- */
/* In/out arguments are listed as "in:" and "out:". Unhandled actions answer
 * kOfxStatReplyDefault, except Describe, DescribeInContext and Render, which must be handled. */

/* Describe the effect in one context. in: kOfxImageEffectPropContext. */
#define kOfxImageEffectActionDescribeInContext "OfxImageEffectActionDescribeInContext"
/* in: kOfxPropTime, kOfxImageEffectPropRenderScale. out: kOfxImageEffectPropRegionOfDefinition
 * (canonical). Default: Source's RoD (Filter, Paint); the union of the non-optional inputs and
 * Source (General); the project (Generator). */
#define kOfxImageEffectActionGetRegionOfDefinition "OfxImageEffectActionGetRegionOfDefinition"
/* in: kOfxPropTime, kOfxImageEffectPropRenderScale, kOfxImageEffectPropRegionOfInterest (the
 * region to render, canonical). out: "OfxImageClipPropRoI_" + clip name, double x 4 per input,
 * preset to the region to render. */
#define kOfxImageEffectActionGetRegionsOfInterest "OfxImageEffectActionGetRegionsOfInterest"
/* General context only. out: kOfxImageEffectPropFrameRange (frames the effect can make). */
#define kOfxImageEffectActionGetTimeDomain "OfxImageEffectActionGetTimeDomain"
/* Only for effects with temporal clip access. in: kOfxPropTime. out: "OfxImageClipPropFrameRange_"
 * + clip name, double x 2N (pairs of first, last frame), preset to (time, time). */
#define kOfxImageEffectActionGetFramesNeeded "OfxImageEffectActionGetFramesNeeded"
/* out: per clip "OfxImageClipPropComponents_", "OfxImageClipPropDepth_", "OfxImageClipPropPAR_"
 * + clip name; for the output kOfxImageEffectPropFrameRate, kOfxImageClipPropFieldOrder,
 * kOfxImageEffectPropPreMultiplication, kOfxImageClipPropContinuousSamples,
 * kOfxImageEffectFrameVarying. */
#define kOfxImageEffectActionGetClipPreferences "OfxImageEffectActionGetClipPreferences"
/* in: kOfxPropTime, kOfxImageEffectPropFieldToRender, kOfxImageEffectPropRenderWindow,
 * kOfxImageEffectPropRenderScale. out: kOfxPropName (the clip to pass through), kOfxPropTime.
 * kOfxStatOK means "do not render, use that clip's frame". */
#define kOfxImageEffectActionIsIdentity "OfxImageEffectActionIsIdentity"
/* in: kOfxPropTime, kOfxImageEffectPropFieldToRender, kOfxImageEffectPropRenderWindow (pixel
 * coordinates), kOfxImageEffectPropRenderScale, kOfxImageEffectPropSequentialRenderStatus,
 * kOfxImageEffectPropInteractiveRenderStatus, kOfxImageEffectPropRenderQualityDraft. */
#define kOfxImageEffectActionRender "OfxImageEffectActionRender"
/* in: kOfxImageEffectPropFrameRange, kOfxImageEffectPropFrameStep, kOfxPropIsInteractive,
 * kOfxImageEffectPropRenderScale, kOfxImageEffectPropSequentialRenderStatus,
 * kOfxImageEffectPropInteractiveRenderStatus. Sent around one or more renders. */
#define kOfxImageEffectActionBeginSequenceRender "OfxImageEffectActionBeginSequenceRender"
#define kOfxImageEffectActionEndSequenceRender "OfxImageEffectActionEndSequenceRender"

/* ---- Host and plug-in descriptor properties ---------------------------------------------- */

/* string x N: contexts the plug-in works in (must be set in Describe); host: those it offers. */
#define kOfxImageEffectPropSupportedContexts "OfxImageEffectPropSupportedContexts"
/* pointer x 1: the descriptor handle given to Describe. Instance. */
#define kOfxImageEffectPropPluginHandle "OfxImageEffectPropPluginHandle"
/* int x 1: 1 for a render-only host that never opens an editor. Host. */
#define kOfxImageEffectHostPropIsBackground "OfxImageEffectHostPropIsBackground"
/* int x 1, default 0: at most one instance may exist. Plug-in. */
#define kOfxImageEffectPluginPropSingleInstance "OfxImageEffectPluginPropSingleInstance"
/* string x 1: how many renders may run at once (default InstanceSafe). Plug-in. */
#define kOfxImageEffectPluginRenderThreadSafety "OfxImageEffectPluginRenderThreadSafety"
/* Values: one render at a time in the whole process / one per instance / any number. */
#define kOfxImageEffectRenderUnsafe "OfxImageEffectRenderUnsafe"
#define kOfxImageEffectRenderInstanceSafe "OfxImageEffectRenderInstanceSafe"
#define kOfxImageEffectRenderFullySafe "OfxImageEffectRenderFullySafe"
/* int x 1, default 1: the host may split one frame into windows rendered concurrently. */
#define kOfxImageEffectPluginPropHostFrameThreading "OfxImageEffectPluginPropHostFrameThreading"
/* int x 1: clips may differ in depth (plug-in default 0). Host and plug-in. Note the value. */
#define kOfxImageEffectPropSupportsMultipleClipDepths "OfxImageEffectPropMultipleClipDepths"
/* int x 1: clips may differ in pixel aspect ratio (plug-in default 0). Host and plug-in. */
#define kOfxImageEffectPropSupportsMultipleClipPARs "OfxImageEffectPropSupportsMultipleClipPARs"
/* string x N: parameters whose change calls GetClipPreferences again. Plug-in. */
#define kOfxImageEffectPropClipPreferencesSlaveParam "OfxImageEffectPropClipPreferencesSlaveParam"
/* int x 1: the plug-in may set the output frame rate / fielding. Host. */
#define kOfxImageEffectPropSetableFrameRate "OfxImageEffectPropSetableFrameRate"
#define kOfxImageEffectPropSetableFielding "OfxImageEffectPropSetableFielding"
/* int x 1: 0 any order, 1 must render in order on one instance, 2 better in order. Plug-in,
 * instance and host (what it can guarantee). */
#define kOfxImageEffectInstancePropSequentialRender "OfxImageEffectInstancePropSequentialRender"
/* int x 1: this render sequence is in order on one instance. Render action arguments. */
#define kOfxImageEffectPropSequentialRenderStatus "OfxImageEffectPropSequentialRenderStatus"
/* string x 1: where the host's user interface puts (0, 0), a hint for overlays. Host. */
#define kOfxImageEffectHostPropNativeOrigin "OfxImageEffectHostPropNativeOrigin"
#define kOfxHostNativeOriginBottomLeft "kOfxImageEffectHostPropNativeOriginBottomLeft"
#define kOfxHostNativeOriginTopLeft "kOfxImageEffectHostPropNativeOriginTopLeft"
#define kOfxHostNativeOriginCenter "kOfxImageEffectHostPropNativeOriginCenter"
/* int x 1: the render answers a user's interactive change. Render action arguments. */
#define kOfxImageEffectPropInteractiveRenderStatus "OfxImageEffectPropInteractiveRenderStatus"
/* UTF-8 string x 1: menu group of the effect. Plug-in. */
#define kOfxImageEffectPluginPropGrouping "OfxImageEffectPluginPropGrouping"
/* int x 1: the host draws plug-in overlays over its viewer. Host. */
#define kOfxImageEffectPropSupportsOverlays "OfxImageEffectPropSupportsOverlays"
/* pointer x 1: the overlay interact's entry point (OfxPluginEntryPoint*). Plug-in. */
#define kOfxImageEffectPluginPropOverlayInteractV1 "OfxImageEffectPluginPropOverlayInteractV1"
/* int x 1, plug-in default 1: images of any size and offset. Host and plug-in. */
#define kOfxImageEffectPropSupportsMultiResolution "OfxImageEffectPropSupportsMultiResolution"
/* int x 1, default 1: images may hold only part of their RoD. Host, plug-in, clip. */
#define kOfxImageEffectPropSupportsTiles "OfxImageEffectPropSupportsTiles"
/* int x 1, default 0: images at other times than the render time. Host, plug-in, clip. */
#define kOfxImageEffectPropTemporalClipAccess "OfxImageEffectPropTemporalClipAccess"
/* string x 1: the context of this instance; also DescribeInContext's argument. */
#define kOfxImageEffectPropContext "OfxImageEffectPropContext"
/* string x N: kOfxBitDepth* the plug-in can process (must be set in Describe) / host offers. */
#define kOfxImageEffectPropSupportedPixelDepths "OfxImageEffectPropSupportedPixelDepths"
/* string x N: kOfxImageComponent* a clip accepts (must be set) / the host offers. */
#define kOfxImageEffectPropSupportedComponents "OfxImageEffectPropSupportedComponents"
/* int x 1, 0 or 1: renders may take shortcuts (draft). Render arguments and host. */
#define kOfxImageEffectPropRenderQualityDraft "OfxImageEffectPropRenderQualityDraft"
/* int x 1, removed in 1.4: an analysis pass. */
#define kOfxImageEffectPropInAnalysis "OfxImageEffectPropInAnalysis"
/* int x 1, default 1: with fields, 0 = render twice only if parameters animate. Plug-in. */
#define kOfxImageEffectPluginPropFieldRenderTwiceAlways \
  "OfxImageEffectPluginPropFieldRenderTwiceAlways"

/* ---- Instance properties ----------------------------------------------------------------- */

/* double x 2: top-right corner of the project's extent (rooted at 0, 0), canonical. */
#define kOfxImageEffectPropProjectExtent "OfxImageEffectPropProjectExtent"
/* double x 2: size of the project's active window, canonical. */
#define kOfxImageEffectPropProjectSize "OfxImageEffectPropProjectSize"
/* double x 2: bottom-left corner of that window, canonical. */
#define kOfxImageEffectPropProjectOffset "OfxImageEffectPropProjectOffset"
/* double x 1: pixel aspect ratio of the project. Note the value. */
#define kOfxImageEffectPropProjectPixelAspectRatio "OfxImageEffectPropPixelAspectRatio"
/* double x 1: duration of the effect, frames. */
#define kOfxImageEffectInstancePropEffectDuration "OfxImageEffectInstancePropEffectDuration"
/* double x 1: frames per second (instance: the project's; clip: the clip's; also an output of
 * GetClipPreferences). */
#define kOfxImageEffectPropFrameRate "OfxImageEffectPropFrameRate"

/* ---- Clip properties --------------------------------------------------------------------- */

/* string x 1: kOfxBitDepth* after clip preferences. Clip and image. */
#define kOfxImageEffectPropPixelDepth "OfxImageEffectPropPixelDepth"
/* string x 1: kOfxImageComponent* after clip preferences. Clip and image. */
#define kOfxImageEffectPropComponents "OfxImageEffectPropComponents"
/* string x 1: kOfxBitDepth* / kOfxImageComponent* before clip preferences. Clip. */
#define kOfxImageClipPropUnmappedPixelDepth "OfxImageClipPropUnmappedPixelDepth"
#define kOfxImageClipPropUnmappedComponents "OfxImageClipPropUnmappedComponents"
/* string x 1: premultiplication state (values below). Clip, image, clip preferences output. */
#define kOfxImageEffectPropPreMultiplication "OfxImageEffectPropPreMultiplication"
#define kOfxImageOpaque "OfxImageOpaque"
#define kOfxImagePreMultiplied "OfxImageAlphaPremultiplied"
#define kOfxImageUnPreMultiplied "OfxImageAlphaUnPremultiplied"
/* int x 1, default 0: the clip is optional. Clip descriptor. */
#define kOfxImageClipPropOptional "OfxImageClipPropOptional"
/* int x 1, default 0: a single-channel mask input (hosts may offer roto). Clip descriptor. */
#define kOfxImageClipPropIsMask "OfxImageClipPropIsMask"
/* double x 1: pixel aspect ratio. Clip, image, clip preferences output. */
#define kOfxImagePropPixelAspectRatio "OfxImagePropPixelAspectRatio"
/* double x 1: the clip's frame rate before clip preferences. */
#define kOfxImageEffectPropUnmappedFrameRate "OfxImageEffectPropUnmappedFrameRate"
/* double x 2: first and last frame with images (clip); the range of a render sequence
 * (Begin/EndSequenceRender); the time domain (GetTimeDomain output). */
#define kOfxImageEffectPropFrameRange "OfxImageEffectPropFrameRange"
#define kOfxImageEffectPropUnmappedFrameRange "OfxImageEffectPropUnmappedFrameRange"
/* double x 1: step between frames of a render sequence (1 frames, 0.5 fields). */
#define kOfxImageEffectPropFrameStep "OfxImageEffectPropFrameStep"
/* int x 1: something is connected to the clip. Clip. */
#define kOfxImageClipPropConnected "OfxImageClipPropConnected"
/* int x 1: the clip can be sampled at any time (then its frame rate is 0). */
#define kOfxImageClipPropContinuousSamples "OfxImageClipPropContinuousSamples"
/* int x 1, default 0: output changes from frame to frame even with constant inputs.
 * GetClipPreferences output. */
#define kOfxImageEffectFrameVarying "OfxImageEffectFrameVarying"
/* string x 1: which field comes first (kOfxImageFieldNone/Lower/Upper). Clip. */
#define kOfxImageClipPropFieldOrder "OfxImageClipPropFieldOrder"
/* string x 1, default Doubled: how fielded images are fetched (Both/Single/Doubled). Clip
 * descriptor. */
#define kOfxImageClipPropFieldExtraction "OfxImageClipPropFieldExtraction"

/* ---- Image properties -------------------------------------------------------------------- */

/* pointer x 1: address of the bottom-left pixel of the bounds. */
#define kOfxImagePropData "OfxImagePropData"
/* int x 4: x1, y1, x2, y2 of the addressable pixels (pixel coordinates, x2/y2 exclusive). */
#define kOfxImagePropBounds "OfxImagePropBounds"
/* int x 4: the image's full region of definition, pixel coordinates. */
#define kOfxImagePropRegionOfDefinition "OfxImagePropRegionOfDefinition"
/* int x 1: bytes from one row to the next; may be negative. */
#define kOfxImagePropRowBytes "OfxImagePropRowBytes"
/* string x 1: the fields present (None/Both/Lower/Upper). */
#define kOfxImagePropField "OfxImagePropField"
/* ASCII string x 1: changes whenever the image content may have changed. */
#define kOfxImagePropUniqueIdentifier "OfxImagePropUniqueIdentifier"
/* double x 2: the proxy scale of images: pixel = canonical * scale (x excludes the pixel
 * aspect ratio). Image, and argument of the render-related and interact actions. */
#define kOfxImageEffectPropRenderScale "OfxImageEffectPropRenderScale"

/* ---- Action arguments -------------------------------------------------------------------- */

/* string x 1: the field being rendered (None/Both/Lower/Upper). Render, IsIdentity. */
#define kOfxImageEffectPropFieldToRender "OfxImageEffectPropFieldToRender"
/* double x 4: canonical region of definition. GetRegionOfDefinition output. */
#define kOfxImageEffectPropRegionOfDefinition "OfxImageEffectPropRegionOfDefinition"
/* double x 4: canonical region the host wants rendered. GetRegionsOfInterest input. */
#define kOfxImageEffectPropRegionOfInterest "OfxImageEffectPropRegionOfInterest"
/* int x 4: pixels to render, x1, y1, x2, y2, pixel coordinates. Render, IsIdentity. */
#define kOfxImageEffectPropRenderWindow "OfxImageEffectPropRenderWindow"

/* Prefixes of the per-clip argument names: the clip's name is appended, e.g.
 * "OfxImageClipPropRoI_Source". The standard gives these strings in prose only; the macro names
 * are this header's own. */
#define kOfxImageClipPropRoIPrefix "OfxImageClipPropRoI_"
#define kOfxImageClipPropFrameRangePrefix "OfxImageClipPropFrameRange_"
#define kOfxImageClipPropComponentsPrefix "OfxImageClipPropComponents_"
#define kOfxImageClipPropDepthPrefix "OfxImageClipPropDepth_"
#define kOfxImageClipPropPARPrefix "OfxImageClipPropPAR_"

/* ---- Fields ------------------------------------------------------------------------------ */

#define kOfxImageFieldNone "OfxFieldNone"       /* not fielded */
#define kOfxImageFieldLower "OfxFieldLower"     /* rows 0, 2, 4... */
#define kOfxImageFieldUpper "OfxFieldUpper"     /* rows 1, 3, 5... */
#define kOfxImageFieldBoth "OfxFieldBoth"       /* both fields interlaced */
#define kOfxImageFieldSingle "OfxFieldSingle"   /* one field, half height */
#define kOfxImageFieldDoubled "OfxFieldDoubled" /* one field, lines doubled, full height */

/* ---- The suite --------------------------------------------------------------------------- */

#define kOfxImageEffectSuite "OfxImageEffectSuite"

/* Member order is ABI. */
typedef struct OfxImageEffectSuiteV1 {
  /* The effect's (descriptor's or instance's) property set. */
  OfxStatus (*getPropertySet)(OfxImageEffectHandle imageEffect, OfxPropertySetHandle* propHandle);
  /* The effect's parameter set. */
  OfxStatus (*getParamSet)(OfxImageEffectHandle imageEffect, OfxParamSetHandle* paramSet);
  /* DescribeInContext only: declares a clip; propertySet receives its descriptor. */
  OfxStatus (*clipDefine)(OfxImageEffectHandle imageEffect, const char* name,
                          OfxPropertySetHandle* propertySet);
  /* Instances only: the named clip; propertySet (may be NULL) receives its properties. */
  OfxStatus (*clipGetHandle)(OfxImageEffectHandle imageEffect, const char* name,
                             OfxImageClipHandle* clip, OfxPropertySetHandle* propertySet);
  OfxStatus (*clipGetPropertySet)(OfxImageClipHandle clip, OfxPropertySetHandle* propHandle);
  /* An image of the clip at `time`, covering at least `region` (canonical; NULL = the region of
   * interest) clipped to the clip's RoD. Valid until clipReleaseImage, which must come before
   * the action returns. kOfxStatFailed: no image there (treat as transparent black). */
  OfxStatus (*clipGetImage)(OfxImageClipHandle clip, OfxTime time, const OfxRectD* region,
                            OfxPropertySetHandle* imageHandle);
  OfxStatus (*clipReleaseImage)(OfxPropertySetHandle imageHandle);
  /* The clip's region of definition at `time`, canonical. */
  OfxStatus (*clipGetRegionOfDefinition)(OfxImageClipHandle clip, OfxTime time, OfxRectD* bounds);
  /* 1 when the host wants the current render stopped, else 0. */
  int (*abort)(OfxImageEffectHandle imageEffect);
  /* Image memory from the host's pool: allocate, free, and lock (nesting; a locked block is
   * 16-byte aligned and may move between unlock and lock, keeping its contents). */
  OfxStatus (*imageMemoryAlloc)(OfxImageEffectHandle instanceHandle, size_t nBytes,
                                OfxImageMemoryHandle* memoryHandle);
  OfxStatus (*imageMemoryFree)(OfxImageMemoryHandle memoryHandle);
  OfxStatus (*imageMemoryLock)(OfxImageMemoryHandle memoryHandle, void** returnedPtr);
  OfxStatus (*imageMemoryUnlock)(OfxImageMemoryHandle memoryHandle);
} OfxImageEffectSuiteV1;

/* ---- Image effect status codes (1000..1999) ---------------------------------------------- */

#define kOfxStatErrImageFormat ((int)1000) /* wrong image format */

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXIMAGEEFFECT_H */
