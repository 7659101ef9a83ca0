/* crackfx's rendition of the OpenFX C API: general purpose memory from the host. Names and
 * layouts follow the OpenFX 1.4 specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXMEMORY_H
#define CRACKFX_OPENFX_OFXMEMORY_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxMemorySuite "OfxMemorySuite"

/* Ordinary allocations from the host's pool (images have their own calls in the image effect
 * suite). Member order is ABI. */
typedef struct OfxMemorySuiteV1 {
  /* `handle`: the effect instance to charge the memory to, or NULL. The block is aligned for any
   * use. kOfxStatOK or kOfxStatErrMemory. */
  OfxStatus (*memoryAlloc)(void* handle, size_t nBytes, void** allocatedData);
  /* Frees a block from memoryAlloc. kOfxStatOK or kOfxStatErrBadHandle. */
  OfxStatus (*memoryFree)(void* allocatedData);
} OfxMemorySuiteV1;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXMEMORY_H */
