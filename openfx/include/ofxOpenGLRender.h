/* crackfx's rendition of the OpenFX C API: OpenGL-accelerated rendering (optional suite).
 * crackfx renders on the CPU only; these are the names a host needs to say "not supported"
 * (kOfxImageEffectPropOpenGLRenderSupported = "false") and to recognise the actions, plus the
 * suite layout for completeness. Names, values and layouts follow the OpenFX 1.4
 * specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXOPENGLRENDER_H
#define CRACKFX_OPENFX_OFXOPENGLRENDER_H

#include "ofxImageEffect.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxOpenGLRenderSuite "OfxImageEffectOpenGLRenderSuite"

/* string x 1: "false" (plug-in default), "true", or for plug-ins "needed". Host and plug-in. */
#define kOfxImageEffectPropOpenGLRenderSupported "OfxImageEffectPropOpenGLRenderSupported"
/* string x N: kOfxBitDepth* the plug-in accepts as textures. Plug-in. */
#define kOfxOpenGLPropPixelDepth "OfxOpenGLPropPixelDepth"
/* int x 1: this render must use OpenGL. Render and sequence render arguments. */
#define kOfxImageEffectPropOpenGLEnabled "OfxImageEffectPropOpenGLEnabled"
/* int x 1: GLuint texture name / GLenum target of a texture handle. */
#define kOfxImageEffectPropOpenGLTextureIndex "OfxImageEffectPropOpenGLTextureIndex"
#define kOfxImageEffectPropOpenGLTextureTarget "OfxImageEffectPropOpenGLTextureTarget"

/* The instance was attached to / is about to be detached from an OpenGL context. Note the
 * second value's leading 'k' (the standard's). */
#define kOfxActionOpenGLContextAttached "OfxActionOpenGLContextAttached"
#define kOfxActionOpenGLContextDetached "kOfxActionOpenGLContextDetached"

/* Render failures: out of GPU memory (host may free and retry), other (retry on the CPU). */
#define kOfxStatGLOutOfMemory ((int)1001)
#define kOfxStatGLRenderFailed ((int)1002)

/* Member order is ABI. */
typedef struct OfxImageEffectOpenGLRenderSuiteV1 {
  /* Like clipGetImage, as a texture; format NULL lets the host choose. */
  OfxStatus (*clipLoadTexture)(OfxImageClipHandle clip, OfxTime time, const char* format,
                               const OfxRectD* region, OfxPropertySetHandle* textureHandle);
  OfxStatus (*clipFreeTexture)(OfxPropertySetHandle textureHandle);
  /* Asks the host to free GPU resources; kOfxStatReplyDefault if it could not. */
  OfxStatus (*flushResources)(void);
} OfxImageEffectOpenGLRenderSuiteV1;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXOPENGLRENDER_H */
