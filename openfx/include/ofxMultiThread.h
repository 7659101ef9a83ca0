/* crackfx's rendition of the OpenFX C API: the host's threads and mutexes. Names and layouts
 * follow the OpenFX 1.4 specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXMULTITHREAD_H
#define CRACKFX_OPENFX_OFXMULTITHREAD_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxMultiThreadSuite "OfxMultiThreadSuite"

typedef struct OfxMutex* OfxMutexHandle;

/* Body of a thread started by multiThread: its index in [0, threadMax) and the total count. */
typedef void(OfxThreadFunctionV1)(unsigned int threadIndex, unsigned int threadMax,
                                  void* customArg);

/* Symmetric multi-processing on the host's threads. Member order is ABI. */
typedef struct OfxMultiThreadSuiteV1 {
  /* Runs func on nThreads threads and returns when all are done. Not re-entrant: a nested call
   * fails with kOfxStatErrExists; kOfxStatFailed if threads could not start. */
  OfxStatus (*multiThread)(OfxThreadFunctionV1 func, unsigned int nThreads, void* customArg);
  /* How many CPUs the host lets the plug-in use (may be fewer than the machine has). */
  OfxStatus (*multiThreadNumCPUs)(unsigned int* nCPUs);
  /* Index of the calling thread within multiThread; 0 outside it. */
  OfxStatus (*multiThreadIndex)(unsigned int* threadIndex);
  /* 1 when called on a thread started by multiThread, else 0. */
  int (*multiThreadIsSpawnedThread)(void);
  /* A new mutex holding lockCount locks already (may be negative). */
  OfxStatus (*mutexCreate)(OfxMutexHandle* mutex, int lockCount);
  OfxStatus (*mutexDestroy)(const OfxMutexHandle mutex);
  /* Blocks until the lock is taken. Locks nest (a count). */
  OfxStatus (*mutexLock)(const OfxMutexHandle mutex);
  OfxStatus (*mutexUnLock)(const OfxMutexHandle mutex);
  /* Takes the lock if it is free: kOfxStatOK, else kOfxStatFailed at once. */
  OfxStatus (*mutexTryLock)(const OfxMutexHandle mutex);
} OfxMultiThreadSuiteV1;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXMULTITHREAD_H */
