/* crackfx's rendition of the OpenFX C API: parameters (the user's knobs), their properties and
 * the parameter suite. Names, values and layouts follow the OpenFX 1.4 specification; see
 * ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXPARAM_H
#define CRACKFX_OPENFX_OFXPARAM_H

#include "ofxCore.h"
#include "ofxProperty.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxParameterSuite "OfxParameterSuite"

/* kOfxPropType of a parameter descriptor (describe actions) and of a parameter instance. */
#define kOfxTypeParameter "OfxTypeParameter"
#define kOfxTypeParameterInstance "OfxTypeParameterInstance"

typedef struct OfxParamStruct* OfxParamHandle;
typedef struct OfxParamSetStruct* OfxParamSetHandle;

/* ---- Parameter types (paramDefine's paramType; kOfxParamPropType) ------------------------ */
/* Value arguments of paramGetValue & co.: Integer, Boolean, Choice -> int; Double -> double;
 * RGBA -> 4 doubles; RGB, Double3D -> 3 doubles; Double2D -> 2 doubles; Integer2D -> 2 ints;
 * Integer3D -> 3 ints; String, Custom -> char*. Group, Page, PushButton have no value. */

#define kOfxParamTypeInteger "OfxParamTypeInteger"
#define kOfxParamTypeDouble "OfxParamTypeDouble"
#define kOfxParamTypeBoolean "OfxParamTypeBoolean"
#define kOfxParamTypeChoice "OfxParamTypeChoice"
#define kOfxParamTypeRGBA "OfxParamTypeRGBA"
#define kOfxParamTypeRGB "OfxParamTypeRGB"
#define kOfxParamTypeDouble2D "OfxParamTypeDouble2D"
#define kOfxParamTypeInteger2D "OfxParamTypeInteger2D"
#define kOfxParamTypeDouble3D "OfxParamTypeDouble3D"
#define kOfxParamTypeInteger3D "OfxParamTypeInteger3D"
#define kOfxParamTypeString "OfxParamTypeString"
#define kOfxParamTypeCustom "OfxParamTypeCustom"
#define kOfxParamTypeGroup "OfxParamTypeGroup"
#define kOfxParamTypePage "OfxParamTypePage"
#define kOfxParamTypePushButton "OfxParamTypePushButton"

/* ---- Host capabilities (host property set, read only) ------------------------------------ */

/* int x 1, 0 or 1 each: which kinds of parameter may animate, custom widgets allowed. */
#define kOfxParamHostPropSupportsCustomAnimation "OfxParamHostPropSupportsCustomAnimation"
#define kOfxParamHostPropSupportsStringAnimation "OfxParamHostPropSupportsStringAnimation"
#define kOfxParamHostPropSupportsBooleanAnimation "OfxParamHostPropSupportsBooleanAnimation"
#define kOfxParamHostPropSupportsChoiceAnimation "OfxParamHostPropSupportsChoiceAnimation"
#define kOfxParamHostPropSupportsCustomInteract "OfxParamHostPropSupportsCustomInteract"
/* int x 1: most parameters a plug-in may define; -1 means no limit. */
#define kOfxParamHostPropMaxParameters "OfxParamHostPropMaxParameters"
/* int x 1: most pages; -1 no limit, 0 no paged layout. */
#define kOfxParamHostPropMaxPages "OfxParamHostPropMaxPages"
/* int x 2: [0] columns and [1] rows of a page. */
#define kOfxParamHostPropPageRowColumnCount "OfxParamHostPropPageRowColumnCount"

/* Pseudo parameter names usable as kOfxParamPropPageChild values, for layout. */
#define kOfxParamPageSkipRow "OfxParamPageSkipRow"
#define kOfxParamPageSkipColumn "OfxParamPageSkipColumn"

/* ---- Parameter properties ---------------------------------------------------------------- */
/* "descriptor" = the property set returned by paramDefine; "instance" = paramGetHandle's. */

/* pointer x 1: entry point of an interact replacing the parameter's standard widget. */
#define kOfxParamPropInteractV1 "OfxParamPropInteractV1"
/* double x 2: current size of a custom widget, screen pixels. Instance. */
#define kOfxParamPropInteractSize "OfxParamPropInteractSize"
/* double x 1: preferred width / height of a custom widget (default 1). */
#define kOfxParamPropInteractSizeAspect "OfxParamPropInteractSizeAspect"
/* double x 2: smallest custom widget size, screen pixels (default 10, 10). */
#define kOfxParamPropInteractMinimumSize "OfxParamPropInteractMinimumSize"
/* int x 2: preferred custom widget size (default 10, 10). The spelling is the standard's. */
#define kOfxParamPropInteractPreferedSize "OfxParamPropInteractPreferedSize"
/* string x 1: the kOfxParamType* the parameter was defined with. */
#define kOfxParamPropType "OfxParamPropType"
/* int x 1, default 1: the parameter may be animated. */
#define kOfxParamPropAnimates "OfxParamPropAnimates"
/* int x 1, default 1: changes go onto the undo stack. */
#define kOfxParamPropCanUndo "OfxParamPropCanUndo"
/* int x 1 on the parameter set instance: 1 = private data not yet written to parameters. */
#define kOfxPropParamSetNeedsSyncing "OfxPropParamSetNeedsSyncing"
/* int x 1: the value varies (keys, expression). Instance, set by the host. */
#define kOfxParamPropIsAnimating "OfxParamPropIsAnimating"
/* int x 1, default 0: the plug-in may set the value itself. Deprecated in 1.4. */
#define kOfxParamPropPluginMayWrite "OfxParamPropPluginMayWrite"
/* int x 1, default 1: the value is saved with the project. The spelling is the standard's. */
#define kOfxParamPropPersistant "OfxParamPropPersistant"
/* int x 1, default 1: a change of value needs a re-render. */
#define kOfxParamPropEvaluateOnChange "OfxParamPropEvaluateOnChange"
/* int x 1, default 0: hidden from the user interface. */
#define kOfxParamPropSecret "OfxParamPropSecret"
/* ASCII string x 1: name in the host's scripting language (default: the parameter name). */
#define kOfxParamPropScriptName "OfxParamPropScriptName"
/* string x 1: which cached frames a change invalidates (values below). */
#define kOfxParamPropCacheInvalidation "OfxParamPropCacheInvalidation"
#define kOfxParamInvalidateValueChange "OfxParamInvalidateValueChange"
#define kOfxParamInvalidateValueChangeToEnd "OfxParamInvalidateValueChangeToEnd"
#define kOfxParamInvalidateAll "OfxParamInvalidateAll"
/* UTF-8 string x 1: tooltip. */
#define kOfxParamPropHint "OfxParamPropHint"
/* type and dimension of the value: the default value. */
#define kOfxParamPropDefault "OfxParamPropDefault"

/* string x 1: how a host should read a double parameter (default kOfxParamDoubleTypePlain). */
#define kOfxParamPropDoubleType "OfxParamPropDoubleType"
#define kOfxParamDoubleTypePlain "OfxParamDoubleTypePlain"               /* a plain number */
#define kOfxParamDoubleTypeScale "OfxParamDoubleTypeScale"               /* a scale factor */
#define kOfxParamDoubleTypeAngle "OfxParamDoubleTypeAngle"               /* degrees */
#define kOfxParamDoubleTypeTime "OfxParamDoubleTypeTime"                 /* a duration, 1D only */
#define kOfxParamDoubleTypeAbsoluteTime "OfxParamDoubleTypeAbsoluteTime" /* a time, 1D only */
/* Spatial types, canonical coordinates: sizes along X, Y or both, and absolute positions (the
 * XYAbsolute kind gets a draggable point in most hosts' viewers). */
#define kOfxParamDoubleTypeX "OfxParamDoubleTypeX"
#define kOfxParamDoubleTypeY "OfxParamDoubleTypeY"
#define kOfxParamDoubleTypeXAbsolute "OfxParamDoubleTypeXAbsolute"
#define kOfxParamDoubleTypeYAbsolute "OfxParamDoubleTypeYAbsolute"
#define kOfxParamDoubleTypeXY "OfxParamDoubleTypeXY"
#define kOfxParamDoubleTypeXYAbsolute "OfxParamDoubleTypeXYAbsolute"
/* Normalised spatial types of OFX 1.2 and earlier, removed in 1.4 (still met in old plug-ins). */
#define kOfxParamDoubleTypeNormalisedX "OfxParamDoubleTypeNormalisedX"
#define kOfxParamDoubleTypeNormalisedY "OfxParamDoubleTypeNormalisedY"
#define kOfxParamDoubleTypeNormalisedXAbsolute "OfxParamDoubleTypeNormalisedXAbsolute"
#define kOfxParamDoubleTypeNormalisedYAbsolute "OfxParamDoubleTypeNormalisedYAbsolute"
#define kOfxParamDoubleTypeNormalisedXY "OfxParamDoubleTypeNormalisedXY"
#define kOfxParamDoubleTypeNormalisedXYAbsolute "OfxParamDoubleTypeNormalisedXYAbsolute"

/* string x 1, on spatial double parameters: the coordinate system of the default value.
 * Normalised: 0..1 across the project, so (0.5, 0.5) is the middle of any frame size. */
#define kOfxParamPropDefaultCoordinateSystem "OfxParamPropDefaultCoordinateSystem"
#define kOfxParamCoordinatesCanonical "OfxParamCoordinatesCanonical"
#define kOfxParamCoordinatesNormalised "OfxParamCoordinatesNormalised"

/* int x 1: the host has its own on-screen handle for this parameter. Descriptor, read only. */
#define kOfxParamPropHasHostOverlayHandle "OfxParamPropHasHostOverlayHandle"
/* int x 1, default 0: use that host handle. Note the value's leading 'k' (the standard's). */
#define kOfxParamPropUseHostOverlayHandle "kOfxParamPropUseHostOverlayHandle"
/* int x 1: show an absolute-time parameter's value on the host's time line. */
#define kOfxParamPropShowTimeMarker "OfxParamPropShowTimeMarker"
/* string x N on the effect: order of the page parameters. */
#define kOfxPluginPropParamPageOrder "OfxPluginPropParamPageOrder"
/* string x N on a page parameter: the parameters it shows, in order. */
#define kOfxParamPropPageChild "OfxParamPropPageChild"
/* string x 1: the group parameter this parameter sits in ("" = top level). */
#define kOfxParamPropParent "OfxParamPropParent"
/* int x 1 on a group, default 1: initially open. */
#define kOfxParamPropGroupOpen "OfxParamPropGroupOpen"
/* int x 1, default 1: the user may edit the value. */
#define kOfxParamPropEnabled "OfxParamPropEnabled"
/* pointer x 1: the plug-in's private data on a parameter instance. */
#define kOfxParamPropDataPtr "OfxParamPropDataPtr"
/* UTF-8 string x N on a choice: the option labels; the value is the index. */
#define kOfxParamPropChoiceOption "OfxParamPropChoiceOption"
/* int or double x dimension: hard limits (setting them resets the display limits). */
#define kOfxParamPropMin "OfxParamPropMin"
#define kOfxParamPropMax "OfxParamPropMax"
/* int or double x dimension: slider range. */
#define kOfxParamPropDisplayMin "OfxParamPropDisplayMin"
#define kOfxParamPropDisplayMax "OfxParamPropDisplayMax"
/* double x 1, default 1: slider step. */
#define kOfxParamPropIncrement "OfxParamPropIncrement"
/* int x 1, default 2: decimals shown for double parameters. */
#define kOfxParamPropDigits "OfxParamPropDigits"
/* UTF-8 string x 1 per dimension: labels of the components of 2D/3D parameters. */
#define kOfxParamPropDimensionLabel "OfxParamPropDimensionLabel"
/* int x 1: the host is auto-keying. Instance, read only. */
#define kOfxParamPropIsAutoKeying "OfxParamPropIsAutoKeying"
/* pointer x 1: the OfxCustomParamInterpFuncV1 of an animating custom parameter. Note the value. */
#define kOfxParamPropCustomInterpCallbackV1 "OfxParamPropCustomCallbackV1"

/* string x 1 on string parameters: what the string is (default single line). */
#define kOfxParamPropStringMode "OfxParamPropStringMode"
/* int x 1, default 1: a file or folder parameter must name something that exists. */
#define kOfxParamPropStringFilePathExists "OfxParamPropStringFilePathExists"
#define kOfxParamStringIsSingleLine "OfxParamStringIsSingleLine"
#define kOfxParamStringIsMultiLine "OfxParamStringIsMultiLine"
#define kOfxParamStringIsFilePath "OfxParamStringIsFilePath"
#define kOfxParamStringIsDirectoryPath "OfxParamStringIsDirectoryPath"
#define kOfxParamStringIsLabel "OfxParamStringIsLabel"
#define kOfxParamStringIsRichTextFormat "OfxParamStringIsRichTextFormat"

/* Arguments of a custom parameter's interpolation function: string x 2 in (the two keys) and
 * x 1 out; double x 2 key times; double x 1 amount in [0, 1]. */
#define kOfxParamPropCustomValue "OfxParamPropCustomValue"
#define kOfxParamPropInterpolationTime "OfxParamPropInterpolationTime"
#define kOfxParamPropInterpolationAmount "OfxParamPropInterpolationAmount"

/* Interpolates a custom parameter between two keys. inArgs: kOfxPropName, kOfxPropTime,
 * kOfxParamPropCustomValue (2), kOfxParamPropInterpolationTime, kOfxParamPropInterpolationAmount;
 * outArgs: kOfxParamPropCustomValue (1). */
typedef OfxStatus(OfxCustomParamInterpFuncV1)(OfxParamSetHandle instance,
                                              OfxPropertySetHandle inArgs,
                                              OfxPropertySetHandle outArgs);

/* ---- The suite --------------------------------------------------------------------------- */

/* Value getters take pointers, setters take values, as many as the type has components (see the
 * parameter types above); times are frames. Member order is ABI. */
typedef struct OfxParameterSuiteV1 {
  /* Describe actions only: declares a parameter; propertySet (may be NULL) receives its
   * descriptor. kOfxStatErrExists for a duplicate name, kOfxStatErrUnknown /
   * kOfxStatErrUnsupported for a type. */
  OfxStatus (*paramDefine)(OfxParamSetHandle paramSet, const char* paramType, const char* name,
                           OfxPropertySetHandle* propertySet);
  /* Instances only: the named parameter; propertySet may be NULL. */
  OfxStatus (*paramGetHandle)(OfxParamSetHandle paramSet, const char* name, OfxParamHandle* param,
                              OfxPropertySetHandle* propertySet);
  /* The parameter set's properties (the same set as the effect instance's). */
  OfxStatus (*paramSetGetPropertySet)(OfxParamSetHandle paramSet, OfxPropertySetHandle* propHandle);
  OfxStatus (*paramGetPropertySet)(OfxParamHandle param, OfxPropertySetHandle* propHandle);

  /* Current value (interactive actions); renders use paramGetValueAtTime. */
  OfxStatus (*paramGetValue)(OfxParamHandle paramHandle, ...);
  OfxStatus (*paramGetValueAtTime)(OfxParamHandle paramHandle, OfxTime time, ...);
  /* Derivative and integral, for double and colour parameters. */
  OfxStatus (*paramGetDerivative)(OfxParamHandle paramHandle, OfxTime time, ...);
  OfxStatus (*paramGetIntegral)(OfxParamHandle paramHandle, OfxTime time1, OfxTime time2, ...);

  /* Setters, from kOfxActionInstanceChanged or interact actions. AtTime sets a key. */
  OfxStatus (*paramSetValue)(OfxParamHandle paramHandle, ...);
  OfxStatus (*paramSetValueAtTime)(OfxParamHandle paramHandle, OfxTime time, ...);

  /* Keys, indexed in increasing time order (indices change when keys change). */
  OfxStatus (*paramGetNumKeys)(OfxParamHandle paramHandle, unsigned int* numberOfKeys);
  OfxStatus (*paramGetKeyTime)(OfxParamHandle paramHandle, unsigned int nthKey, OfxTime* time);
  /* direction 0: a key at `time`; > 0: the next after; < 0: the last before. index -1 and
   * kOfxStatFailed if none. */
  OfxStatus (*paramGetKeyIndex)(OfxParamHandle paramHandle, OfxTime time, int direction,
                                int* index);
  OfxStatus (*paramDeleteKey)(OfxParamHandle paramHandle, OfxTime time);
  OfxStatus (*paramDeleteAllKeys)(OfxParamHandle paramHandle);

  /* Copies value and animation (keys shifted by dstOffset; only keys in frameRange unless it is
   * NULL). Both parameters must have the same type. */
  OfxStatus (*paramCopy)(OfxParamHandle paramTo, OfxParamHandle paramFrom, OfxTime dstOffset,
                         const OfxRangeD* frameRange);

  /* Brackets a group of changes made by the plug-in into one undo step. */
  OfxStatus (*paramEditBegin)(OfxParamSetHandle paramSet, const char* name);
  OfxStatus (*paramEditEnd)(OfxParamSetHandle paramSet);
} OfxParameterSuiteV1;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXPARAM_H */
