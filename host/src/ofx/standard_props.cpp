#include "ofx/standard_props.h"

#include <cfloat>
#include <climits>

#include "ofx/param.h"
#include "ofxImageEffect.h"
#include "ofxOpenGLRender.h"
#include "ofxParametricParam.h"

namespace crackfx::host {
namespace {

// Properties of OFX versions after the one our headers follow, which plug-ins built on newer
// support libraries set on their descriptors. Known, so that setting them succeeds.
constexpr const char* kPropOverlayInteractV2 = "OfxImageEffectPluginPropOverlayInteractV2";
constexpr const char* kPropChoiceOrder = "OfxParamPropChoiceOrder";
constexpr const char* kPropOpenCLRenderSupported = "OfxImageEffectPropOpenCLRenderSupported";
constexpr const char* kPropCudaRenderSupported = "OfxImageEffectPropCudaRenderSupported";
constexpr const char* kPropCudaStreamSupported = "OfxImageEffectPropCudaStreamSupported";
constexpr const char* kPropMetalRenderSupported = "OfxImageEffectPropMetalRenderSupported";
constexpr const char* kPropColourManagementStyle = "OfxImageEffectPropColourManagementStyle";

#ifndef CRACKFX_VERSION
#define CRACKFX_VERSION "0.0.0"
#define CRACKFX_VERSION_MAJOR 0
#define CRACKFX_VERSION_MINOR 0
#define CRACKFX_VERSION_PATCH 0
#endif

void defineLabels(PropertySet& props, const std::string& label) {
  props.defineString(kOfxPropLabel, 1, {label});
  props.defineString(kOfxPropShortLabel, 1, {label});
  props.defineString(kOfxPropLongLabel, 1, {label});
}

}  // namespace

void defineHostProps(PropertySet& props) {
  props.defineString(kOfxPropType, 1, {kOfxTypeImageEffectHost});
  props.defineString(kOfxPropName, 1, {"org.crackfx.host"});
  props.defineString(kOfxPropLabel, 1, {"crackfx"});
  props.defineInt(kOfxPropVersion, 3,
                  {CRACKFX_VERSION_MAJOR, CRACKFX_VERSION_MINOR, CRACKFX_VERSION_PATCH});
  props.defineString(kOfxPropVersionLabel, 1, {CRACKFX_VERSION});
  props.defineInt(kOfxPropAPIVersion, 2, {1, 4});
  props.definePointer(kOfxPropHostOSHandle);
  props.defineInt(kOfxImageEffectHostPropIsBackground, 1, {1});
  props.defineInt(kOfxImageEffectPropSupportsOverlays, 1, {0});
  props.defineInt(kOfxImageEffectPropSupportsMultiResolution, 1, {1});
  props.defineInt(kOfxImageEffectPropSupportsTiles, 1, {1});
  props.defineInt(kOfxImageEffectPropTemporalClipAccess, 1, {1});
  props.defineInt(kOfxImageEffectPropSupportsMultipleClipDepths, 1, {1});
  props.defineInt(kOfxImageEffectPropSupportsMultipleClipPARs, 1, {0});
  props.defineInt(kOfxImageEffectPropSetableFrameRate, 1, {0});
  props.defineInt(kOfxImageEffectPropSetableFielding, 1, {0});
  props.defineInt(kOfxImageEffectInstancePropSequentialRender, 1, {1});
  props.defineInt(kOfxImageEffectPropRenderQualityDraft, 1, {0});
  props.defineString(kOfxImageEffectHostPropNativeOrigin, 1, {kOfxHostNativeOriginBottomLeft});
  props.defineString(kOfxImageEffectPropOpenGLRenderSupported, 1, {"false"});
  props.defineString(kOfxImageEffectPropSupportedComponents, 0,
                     {kOfxImageComponentRGBA, kOfxImageComponentRGB, kOfxImageComponentAlpha});
  props.defineString(kOfxImageEffectPropSupportedContexts, 0,
                     {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral,
                      kOfxImageEffectContextGenerator});
  props.defineString(kOfxImageEffectPropSupportedPixelDepths, 0,
                     {kOfxBitDepthFloat, kOfxBitDepthShort, kOfxBitDepthByte});
  // Parameters: every type but parametric, with animation of all value types.
  props.defineInt(kOfxParamHostPropSupportsCustomInteract, 1, {0});
  props.defineInt(kOfxParamHostPropSupportsStringAnimation, 1, {1});
  props.defineInt(kOfxParamHostPropSupportsChoiceAnimation, 1, {1});
  props.defineInt(kOfxParamHostPropSupportsBooleanAnimation, 1, {1});
  props.defineInt(kOfxParamHostPropSupportsCustomAnimation, 1, {0});
  props.defineInt(kOfxParamHostPropSupportsParametricAnimation, 1, {0});
  props.defineInt(kOfxParamHostPropMaxParameters, 1, {-1});
  props.defineInt(kOfxParamHostPropMaxPages, 1, {0});
  props.defineInt(kOfxParamHostPropPageRowColumnCount, 2, {0, 0});
}

void defineEffectDescriptorProps(PropertySet& props, const std::string& bundleFolder) {
  props.defineString(kOfxPropType, 1, {kOfxTypeImageEffect});
  defineLabels(props, "");
  props.defineInt(kOfxPropVersion, 0);
  props.defineString(kOfxPropVersionLabel, 1, {""});
  props.defineString(kOfxPropPluginDescription, 1, {""});
  props.defineString(kOfxPropIcon, 2, {"", ""});
  props.defineString(kOfxPluginPropFilePath, 1, {bundleFolder});
  props.defineString(kOfxImageEffectPropSupportedContexts, 0);
  props.defineString(kOfxImageEffectPluginPropGrouping, 1, {""});
  props.defineInt(kOfxImageEffectPluginPropSingleInstance, 1, {0});
  props.defineString(kOfxImageEffectPluginRenderThreadSafety, 1,
                     {kOfxImageEffectRenderInstanceSafe});
  props.defineInt(kOfxImageEffectPluginPropHostFrameThreading, 1, {1});
  props.definePointer(kOfxImageEffectPluginPropOverlayInteractV1);
  props.definePointer(kPropOverlayInteractV2);
  props.defineInt(kOfxImageEffectPropSupportsMultiResolution, 1, {1});
  props.defineInt(kOfxImageEffectPropSupportsTiles, 1, {1});
  props.defineInt(kOfxImageEffectPropTemporalClipAccess, 1, {0});
  props.defineString(kOfxImageEffectPropSupportedPixelDepths, 0);
  props.defineInt(kOfxImageEffectPluginPropFieldRenderTwiceAlways, 1, {1});
  props.defineInt(kOfxImageEffectPropSupportsMultipleClipDepths, 1, {0});
  props.defineInt(kOfxImageEffectPropSupportsMultipleClipPARs, 1, {0});
  props.defineString(kOfxImageEffectPropClipPreferencesSlaveParam, 0);
  props.defineInt(kOfxImageEffectInstancePropSequentialRender, 1, {0});
  props.defineString(kOfxImageEffectPropOpenGLRenderSupported, 1, {"false"});
  props.defineString(kOfxPluginPropParamPageOrder, 0);
  props.defineString(kPropOpenCLRenderSupported, 1, {"false"});
  props.defineString(kPropCudaRenderSupported, 1, {"false"});
  props.defineString(kPropCudaStreamSupported, 1, {"false"});
  props.defineString(kPropMetalRenderSupported, 1, {"false"});
  props.defineString(kPropColourManagementStyle, 1, {"OfxImageEffectColourManagementNone"});
}

void defineEffectInstanceProps(PropertySet& props) {
  props.defineString(kOfxPropType, 1, {kOfxTypeImageEffectInstance});
  props.defineString(kOfxImageEffectPropContext, 1, {""});
  props.definePointer(kOfxPropInstanceData);
  props.defineDouble(kOfxImageEffectPropProjectSize, 2);
  props.defineDouble(kOfxImageEffectPropProjectOffset, 2);
  props.defineDouble(kOfxImageEffectPropProjectExtent, 2);
  props.defineDouble(kOfxImageEffectPropProjectPixelAspectRatio, 1, {1.0});
  props.defineDouble(kOfxImageEffectInstancePropEffectDuration, 1, {1.0});
  props.defineDouble(kOfxImageEffectPropFrameRate, 1, {24.0});
  props.defineInt(kOfxPropIsInteractive, 1, {0});
  props.definePointer(kOfxImageEffectPropPluginHandle);
}

void defineClipDescriptorProps(PropertySet& props, const std::string& name) {
  props.defineString(kOfxPropType, 1, {kOfxTypeClip});
  props.defineString(kOfxPropName, 1, {name});
  defineLabels(props, name);
  props.defineString(kOfxImageEffectPropSupportedComponents, 0);
  props.defineInt(kOfxImageEffectPropTemporalClipAccess, 1, {0});
  props.defineInt(kOfxImageClipPropOptional, 1, {0});
  props.defineString(kOfxImageClipPropFieldExtraction, 1, {kOfxImageFieldDoubled});
  props.defineInt(kOfxImageClipPropIsMask, 1, {0});
  props.defineInt(kOfxImageEffectPropSupportsTiles, 1, {1});
}

void defineClipInstanceProps(PropertySet& props) {
  props.defineString(kOfxImageEffectPropPixelDepth, 1, {kOfxBitDepthNone});
  props.defineString(kOfxImageEffectPropComponents, 1, {kOfxImageComponentNone});
  props.defineString(kOfxImageClipPropUnmappedPixelDepth, 1, {kOfxBitDepthNone});
  props.defineString(kOfxImageClipPropUnmappedComponents, 1, {kOfxImageComponentNone});
  props.defineString(kOfxImageEffectPropPreMultiplication, 1, {kOfxImagePreMultiplied});
  props.defineDouble(kOfxImagePropPixelAspectRatio, 1, {1.0});
  props.defineDouble(kOfxImageEffectPropFrameRate, 1, {24.0});
  props.defineDouble(kOfxImageEffectPropFrameRange, 2, {1.0, 1.0});
  props.defineString(kOfxImageClipPropFieldOrder, 1, {kOfxImageFieldNone});
  props.defineInt(kOfxImageClipPropConnected, 1, {0});
  props.defineDouble(kOfxImageEffectPropUnmappedFrameRange, 2, {1.0, 1.0});
  props.defineDouble(kOfxImageEffectPropUnmappedFrameRate, 1, {24.0});
  props.defineInt(kOfxImageClipPropContinuousSamples, 1, {0});
}

void defineParamDescriptorProps(PropertySet& props, const std::string& type,
                                const std::string& name) {
  ParamTypeInfo info = paramTypeInfo(type);
  int n = info.components;
  props.defineString(kOfxPropType, 1, {kOfxTypeParameter});
  props.defineString(kOfxPropName, 1, {name});
  defineLabels(props, name);
  props.defineString(kOfxParamPropType, 1, {type});
  props.defineInt(kOfxParamPropSecret, 1, {0});
  props.defineString(kOfxParamPropHint, 1, {""});
  props.defineString(kOfxParamPropScriptName, 1, {name});
  props.defineString(kOfxParamPropParent, 1, {""});
  props.defineInt(kOfxParamPropEnabled, 1, {1});
  props.definePointer(kOfxParamPropDataPtr);
  props.defineString(kOfxPropIcon, 2, {"", ""});
  props.definePointer(kOfxParamPropInteractV1);
  props.defineDouble(kOfxParamPropInteractSize, 2, {0.0, 0.0});
  props.defineDouble(kOfxParamPropInteractSizeAspect, 1, {1.0});
  // Double x 2 as OFX 1.5 defines it (1.4 said int; the property suite converts either way).
  props.defineDouble(kOfxParamPropInteractMinimumSize, 2, {10.0, 10.0});
  props.defineInt(kOfxParamPropInteractPreferedSize, 2, {10, 10});
  props.defineInt(kOfxParamPropHasHostOverlayHandle, 1, {0});
  props.defineInt(kOfxParamPropUseHostOverlayHandle, 1, {0});

  if (type == kOfxParamTypeGroup) props.defineInt(kOfxParamPropGroupOpen, 1, {1});
  if (type == kOfxParamTypePage) props.defineString(kOfxParamPropPageChild, 0);
  if (info.kind == ValueKind::None) return;

  // The specification (Parameters, Animation): numbers and colours animate by default; custom,
  // string, boolean and choice parameters may animate when the host can (this one can) and
  // then do not animate by default.
  bool animatesByDefault = type != kOfxParamTypeCustom && type != kOfxParamTypeString &&
                           type != kOfxParamTypeBoolean && type != kOfxParamTypeChoice;
  props.defineInt(kOfxParamPropAnimates, 1, {animatesByDefault ? 1 : 0});
  props.defineInt(kOfxParamPropIsAnimating, 1, {0});
  props.defineInt(kOfxParamPropIsAutoKeying, 1, {0});
  props.defineInt(kOfxParamPropPersistant, 1, {1});
  props.defineInt(kOfxParamPropEvaluateOnChange, 1, {1});
  props.defineInt(kOfxParamPropPluginMayWrite, 1, {0});
  props.defineInt(kOfxParamPropCanUndo, 1, {1});
  props.defineString(kOfxParamPropCacheInvalidation, 1, {kOfxParamInvalidateValueChange});

  if (info.kind == ValueKind::Text) {
    props.defineString(kOfxParamPropDefault, 1, {""});
    if (type == kOfxParamTypeString) {
      props.defineString(kOfxParamPropStringMode, 1, {kOfxParamStringIsSingleLine});
      props.defineInt(kOfxParamPropStringFilePathExists, 1, {1});
    } else {
      props.definePointer(kOfxParamPropCustomInterpCallbackV1);
    }
    return;
  }
  if (info.kind == ValueKind::Int) {
    props.defineInt(kOfxParamPropDefault, n);
    bool ranged = type != kOfxParamTypeBoolean && type != kOfxParamTypeChoice;
    if (ranged) {
      props.defineInt(kOfxParamPropMin, n, std::vector<int>(std::size_t(n), INT_MIN));
      props.defineInt(kOfxParamPropMax, n, std::vector<int>(std::size_t(n), INT_MAX));
      props.defineInt(kOfxParamPropDisplayMin, n, std::vector<int>(std::size_t(n), INT_MIN));
      props.defineInt(kOfxParamPropDisplayMax, n, std::vector<int>(std::size_t(n), INT_MAX));
    }
    if (type == kOfxParamTypeChoice) {
      props.defineString(kOfxParamPropChoiceOption, 0);
      props.defineInt(kPropChoiceOrder, 0);
    }
  } else {
    props.defineDouble(kOfxParamPropDefault, n);
    props.defineDouble(kOfxParamPropMin, n, std::vector<double>(std::size_t(n), -DBL_MAX));
    props.defineDouble(kOfxParamPropMax, n, std::vector<double>(std::size_t(n), DBL_MAX));
    props.defineDouble(kOfxParamPropDisplayMin, n, std::vector<double>(std::size_t(n), -DBL_MAX));
    props.defineDouble(kOfxParamPropDisplayMax, n, std::vector<double>(std::size_t(n), DBL_MAX));
    props.defineDouble(kOfxParamPropIncrement, 1, {1.0});
    props.defineInt(kOfxParamPropDigits, 1, {2});
    bool colour = type == kOfxParamTypeRGB || type == kOfxParamTypeRGBA;
    if (!colour) {
      props.defineString(kOfxParamPropDoubleType, 1, {kOfxParamDoubleTypePlain});
      props.defineString(kOfxParamPropDefaultCoordinateSystem, 1, {kOfxParamCoordinatesCanonical});
    }
    if (type == kOfxParamTypeDouble) props.defineInt(kOfxParamPropShowTimeMarker, 1, {0});
  }
  if (n > 1) {
    bool colour = type == kOfxParamTypeRGB || type == kOfxParamTypeRGBA;
    std::vector<std::string> labels = colour ? std::vector<std::string>{"r", "g", "b", "a"}
                                             : std::vector<std::string>{"x", "y", "z"};
    labels.resize(std::size_t(n));
    props.defineString(kOfxParamPropDimensionLabel, n, labels);
  }
}

}  // namespace crackfx::host
