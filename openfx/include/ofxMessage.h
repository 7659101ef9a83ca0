/* crackfx's rendition of the OpenFX C API: messages from a plug-in to its user, transient (v1)
 * and persistent (v2). Names and layouts follow the OpenFX 1.4 specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXMESSAGE_H
#define CRACKFX_OPENFX_OFXMESSAGE_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxMessageSuite "OfxMessageSuite"

/* Kinds of message (the messageType argument). */
#define kOfxMessageFatal "OfxMessageFatal"     /* the plug-in cannot go on at all */
#define kOfxMessageError "OfxMessageError"     /* an error the user can fix */
#define kOfxMessageWarning "OfxMessageWarning" /* work goes on, but not as it should */
#define kOfxMessageMessage "OfxMessageMessage" /* plain information */
#define kOfxMessageLog "OfxMessageLog"         /* for a log, not for the user's eyes */
/* A modal yes/no question (interactive sessions only): the call returns kOfxStatReplyYes or
 * kOfxStatReplyNo. */
#define kOfxMessageQuestion "OfxMessageQuestion"

/* In both versions: `handle` is the effect (descriptor or instance) or NULL; `messageId` may name
 * the message for translation overrides, or be NULL or ""; `format` and the variadic arguments
 * are printf-style. Member order is ABI. */
typedef struct OfxMessageSuiteV1 {
  OfxStatus (*message)(void* handle, const char* messageType, const char* messageId,
                       const char* format, ...);
} OfxMessageSuiteV1;

/* Version 2 starts with the same member as version 1 (a host may serve one struct for both) and
 * adds messages that stay on an instance until cleared, flagging it (e.g. a red node). */
typedef struct OfxMessageSuiteV2 {
  OfxStatus (*message)(void* handle, const char* messageType, const char* messageId,
                       const char* format, ...);
  /* messageType: kOfxMessageError, kOfxMessageWarning or kOfxMessageMessage; `handle` must be
   * an instance. */
  OfxStatus (*setPersistentMessage)(void* handle, const char* messageType, const char* messageId,
                                    const char* format, ...);
  OfxStatus (*clearPersistentMessage)(void* handle);
} OfxMessageSuiteV2;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXMESSAGE_H */
