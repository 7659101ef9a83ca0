/* crackfx's rendition of the OpenFX C API, core part: the plug-in binary contract, the generic
 * actions, general properties, the basic geometric types and the status codes.
 *
 * Written for crackfx from the published OpenFX 1.4 specification. Every name, string value,
 * numeric value, struct layout and function signature below is the standard's (that is what lets
 * any OFX host load our plug-in and our host load anyone's); the wording and layout are ours.
 * Pure C, usable from C and C++. */
#ifndef CRACKFX_OPENFX_OFXCORE_H
#define CRACKFX_OPENFX_OFXCORE_H

#include <limits.h> /* INT_MIN, INT_MAX for infinite rectangles */
#include <stddef.h> /* size_t */

#ifdef __cplusplus
extern "C" {
#endif

/* Marks the symbols a plug-in binary exports (OfxGetPlugin, OfxGetNumberOfPlugins, OfxSetHost).
 * On GCC/Clang it also forces default visibility, so a plug-in built with -fvisibility=hidden
 * still exports its entry points. */
#if defined(_WIN32) || defined(WIN32) || defined(WIN64)
#define OfxExport extern __declspec(dllexport)
#elif defined(__GNUC__) || defined(__clang__)
#define OfxExport extern __attribute__((visibility("default")))
#else
#define OfxExport extern
#endif

/* ---- Handles and basic types ------------------------------------------------------------- */

/* Opaque handle to any set of properties (host, descriptors, instances, action arguments). */
typedef struct OfxPropertySetStruct* OfxPropertySetHandle;

/* Every API call and action returns one of the kOfxStat* codes below. */
typedef int OfxStatus;

/* Time, in frames of the effect's own time line (may be fractional). */
typedef double OfxTime;

typedef struct OfxRangeI {
  int min, max;
} OfxRangeI;

typedef struct OfxRangeD {
  double min, max;
} OfxRangeD;

typedef struct OfxPointI {
  int x, y;
} OfxPointI;

typedef struct OfxPointD {
  double x, y;
} OfxPointD;

/* Rectangles cover x1 <= x < x2, y1 <= y < y2. An infinite rectangle has x1 = y1 =
 * kOfxFlagInfiniteMin and x2 = y2 = kOfxFlagInfiniteMax. */
typedef struct OfxRectI {
  int x1, y1, x2, y2;
} OfxRectI;

typedef struct OfxRectD {
  double x1, y1, x2, y2;
} OfxRectD;

#define kOfxFlagInfiniteMax INT_MAX
#define kOfxFlagInfiniteMin INT_MIN

/* ---- The host and the plug-in ------------------------------------------------------------ */

/* What a host hands to a plug-in through OfxPlugin::setHost (or OfxSetHost). */
typedef struct OfxHost {
  /* The host's own property set (kOfxPropName, capabilities...). Valid while the binary is
   * loaded. */
  OfxPropertySetHandle host;
  /* Returns the named suite at the given version, or NULL when the host lacks either. Pass
   * OfxHost::host as the first argument. Repeated calls return the same pointer. */
  const void* (*fetchSuite)(OfxPropertySetHandle host, const char* suiteName, int suiteVersion);
} OfxHost;

/* The one function through which a host drives a plug-in: `action` is one of the kOfx*Action*
 * strings; `handle` is the object acted on (cast to the API's handle type); inArgs/outArgs carry
 * the action's arguments and results (either may be NULL). */
typedef OfxStatus(OfxPluginEntryPoint)(const char* action, const void* handle,
                                       OfxPropertySetHandle inArgs, OfxPropertySetHandle outArgs);

/* Describes one plug-in in a binary. Layout is ABI: do not reorder. */
typedef struct OfxPlugin {
  const char* pluginApi;           /* e.g. kOfxImageEffectPluginApi */
  int apiVersion;                  /* version of pluginApi implemented, e.g. 1 */
  const char* pluginIdentifier;    /* unique, reverse domain name, no white space */
  unsigned int pluginVersionMajor; /* bumped when backward compatibility breaks */
  unsigned int pluginVersionMinor; /* bumped for compatible changes */
  /* Called first, before any action; the plug-in only stores the pointer here. */
  void (*setHost)(OfxHost* host);
  OfxPluginEntryPoint* mainEntry;
} OfxPlugin;

/* Entry points of a plug-in binary. A binary must export the first two. OfxSetHost is
 * optional (a host checks for it before calling); when present it is called before
 * OfxGetNumberOfPlugins and may return kOfxStatFailed to say "not for this host". */
OfxExport OfxPlugin* OfxGetPlugin(int nth);
OfxExport int OfxGetNumberOfPlugins(void);
OfxExport OfxStatus OfxSetHost(const OfxHost* host);

/* ---- Actions every plug-in API shares ---------------------------------------------------- */

/* Binary loaded, suites may be fetched; handle and args are NULL. kOfxStatFailed: do not use
 * this plug-in. */
#define kOfxActionLoad "OfxActionLoad"
/* Describe the plug-in on its descriptor handle. Must be handled. */
#define kOfxActionDescribe "OfxActionDescribe"
/* Last action before the binary is unloaded; handle and args are NULL. */
#define kOfxActionUnload "OfxActionUnload"
/* Free what can be rebuilt: the host is short of memory. */
#define kOfxActionPurgeCaches "OfxActionPurgeCaches"
/* Write private state into parameters (before a save or copy). */
#define kOfxActionSyncPrivateData "OfxActionSyncPrivateData"
/* A new instance exists with its parameters and clips. kOfxStatOK and kOfxStatReplyDefault both
 * mean success. */
#define kOfxActionCreateInstance "OfxActionCreateInstance"
/* The instance is about to go. */
#define kOfxActionDestroyInstance "OfxActionDestroyInstance"
/* Something of the instance changed. inArgs: kOfxPropType (kOfxTypeParameter or kOfxTypeClip),
 * kOfxPropName, kOfxPropChangeReason, kOfxPropTime, kOfxImageEffectPropRenderScale. Always
 * bracketed by the Begin/End pair below. */
#define kOfxActionInstanceChanged "OfxActionInstanceChanged"
#define kOfxActionBeginInstanceChanged "OfxActionBeginInstanceChanged"
#define kOfxActionEndInstanceChanged "OfxActionEndInstanceChanged"
/* The first user interface on an instance opened / the last one closed. */
#define kOfxActionBeginInstanceEdit "OfxActionBeginInstanceEdit"
#define kOfxActionEndInstanceEdit "OfxActionEndInstanceEdit"

/* ---- General properties ------------------------------------------------------------------ */
/* Each note gives the value type and dimension, then where the property lives. */

/* int x N: API version(s) a host implements, e.g. 1, 4. Absent means 1.0. Host. */
#define kOfxPropAPIVersion "OfxPropAPIVersion"
/* double x 1: a time (frames); action argument. */
#define kOfxPropTime "OfxPropTime"
/* int x 1, 0 or 1: an interactive editor is open on the effect. Instance. */
#define kOfxPropIsInteractive "OfxPropIsInteractive"
/* string x 1: the folder of the .ofx.bundle the plug-in came from. Descriptor. */
#define kOfxPluginPropFilePath "OfxPluginPropFilePath"
/* pointer x 1: the plug-in's private data on an instance. */
#define kOfxPropInstanceData "OfxPropInstanceData"
/* string x 1: what kind of object a handle is (kOfxType* values). Every object. */
#define kOfxPropType "OfxPropType"
/* string x 1: the unique name of an object (host name, clip name, parameter name...). */
#define kOfxPropName "OfxPropName"
/* int x N: version as numbers (1, 2, 3 is "1.2.3"). Host and plug-in descriptor. */
#define kOfxPropVersion "OfxPropVersion"
/* string x 1: version for people to read. Host and plug-in descriptor. */
#define kOfxPropVersionLabel "OfxPropVersionLabel"
/* UTF-8 string x 1: a longer description of the plug-in. */
#define kOfxPropPluginDescription "OfxPropPluginDescription"
/* UTF-8 string x 1: the name users see; setting it resets the short and long labels. */
#define kOfxPropLabel "OfxPropLabel"
/* string x 2: icon files relative to Contents/Resources: [0] SVG, [1] PNG. */
#define kOfxPropIcon "OfxPropIcon"
/* UTF-8 string x 1: a label of about 13 characters or fewer. */
#define kOfxPropShortLabel "OfxPropShortLabel"
/* UTF-8 string x 1: a label of about 32 characters. */
#define kOfxPropLongLabel "OfxPropLongLabel"
/* string x 1: why an instance changed (kOfxChange* values); kOfxActionInstanceChanged. */
#define kOfxPropChangeReason "OfxPropChangeReason"
/* pointer x 1: the effect instance an interact belongs to. */
#define kOfxPropEffectInstance "OfxPropEffectInstance"
/* pointer x 1: the host's native application window handle. Host. */
#define kOfxPropHostOSHandle "OfxPropHostOSHandle"

/* Values of kOfxPropChangeReason. */
#define kOfxChangeUserEdited "OfxChangeUserEdited"
#define kOfxChangePluginEdited "OfxChangePluginEdited"
#define kOfxChangeTime "OfxChangeTime"

/* ---- Pixel depths (values of kOfxImageEffectPropPixelDepth and friends) ------------------ */

#define kOfxBitDepthNone "OfxBitDepthNone"   /* unconnected clip */
#define kOfxBitDepthByte "OfxBitDepthByte"   /* unsigned 8 bit */
#define kOfxBitDepthShort "OfxBitDepthShort" /* unsigned 16 bit */
#define kOfxBitDepthHalf "OfxBitDepthHalf"   /* 16 bit float (since 1.4 in this header) */
#define kOfxBitDepthFloat "OfxBitDepthFloat" /* 32 bit float */

/* ---- Status codes ------------------------------------------------------------------------ */
/* General codes are 0..999; image effect codes start at 1000 (see ofxImageEffect.h). */

#define kOfxStatOK 0
#define kOfxStatFailed ((int)1)                /* failed; during Load: "not for this host" */
#define kOfxStatErrFatal ((int)2)              /* cannot go on; host should restart */
#define kOfxStatErrUnknown ((int)3)            /* unknown object or name */
#define kOfxStatErrMissingHostFeature ((int)4) /* host lacks a suite or capability */
#define kOfxStatErrUnsupported ((int)5)        /* known but unsupported */
#define kOfxStatErrExists ((int)6)             /* already exists */
#define kOfxStatErrFormat ((int)7)             /* wrong format */
#define kOfxStatErrMemory ((int)8)             /* out of memory */
#define kOfxStatErrBadHandle ((int)9)          /* bad handle */
#define kOfxStatErrBadIndex ((int)10)          /* index out of range */
#define kOfxStatErrValue ((int)11)             /* illegal value */
#define kOfxStatReplyYes ((int)12)             /* answer: yes */
#define kOfxStatReplyNo ((int)13)              /* answer: no */
#define kOfxStatReplyDefault ((int)14)         /* not handled: do the default */

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXCORE_H */
