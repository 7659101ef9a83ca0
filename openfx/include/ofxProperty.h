/* crackfx's rendition of the OpenFX C API: the property suite, through which every OFX object's
 * attributes are read and written. Names, values and layouts follow the OpenFX 1.4
 * specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXPROPERTY_H
#define CRACKFX_OPENFX_OFXPROPERTY_H

#include "ofxCore.h"

#ifdef __cplusplus
extern "C" {
#endif

#define kOfxPropertySuite "OfxPropertySuite"

/* A property is a named array of values of one type: pointer, string, double or int.
 * `index` picks one element of a multi-dimensional property; the N variants move `count`
 * elements (indices 0..count-1) at once. Typical results: kOfxStatOK, kOfxStatErrBadHandle,
 * kOfxStatErrUnknown (no such property), kOfxStatErrBadIndex, kOfxStatErrValue (setters).
 * Strings returned by getters belong to the host and stay valid at least until the property
 * changes. The member order is ABI. */
typedef struct OfxPropertySuiteV1 {
  /* Setters of one element. */
  OfxStatus (*propSetPointer)(OfxPropertySetHandle properties, const char* property, int index,
                              void* value);
  OfxStatus (*propSetString)(OfxPropertySetHandle properties, const char* property, int index,
                             const char* value);
  OfxStatus (*propSetDouble)(OfxPropertySetHandle properties, const char* property, int index,
                             double value);
  OfxStatus (*propSetInt)(OfxPropertySetHandle properties, const char* property, int index,
                          int value);

  /* Setters of elements 0..count-1. */
  OfxStatus (*propSetPointerN)(OfxPropertySetHandle properties, const char* property, int count,
                               void* const* value);
  OfxStatus (*propSetStringN)(OfxPropertySetHandle properties, const char* property, int count,
                              const char* const* value);
  OfxStatus (*propSetDoubleN)(OfxPropertySetHandle properties, const char* property, int count,
                              const double* value);
  OfxStatus (*propSetIntN)(OfxPropertySetHandle properties, const char* property, int count,
                           const int* value);

  /* Getters of one element. */
  OfxStatus (*propGetPointer)(OfxPropertySetHandle properties, const char* property, int index,
                              void** value);
  OfxStatus (*propGetString)(OfxPropertySetHandle properties, const char* property, int index,
                             char** value);
  OfxStatus (*propGetDouble)(OfxPropertySetHandle properties, const char* property, int index,
                             double* value);
  OfxStatus (*propGetInt)(OfxPropertySetHandle properties, const char* property, int index,
                          int* value);

  /* Getters of elements 0..count-1. */
  OfxStatus (*propGetPointerN)(OfxPropertySetHandle properties, const char* property, int count,
                               void** value);
  OfxStatus (*propGetStringN)(OfxPropertySetHandle properties, const char* property, int count,
                              char** value);
  OfxStatus (*propGetDoubleN)(OfxPropertySetHandle properties, const char* property, int count,
                              double* value);
  OfxStatus (*propGetIntN)(OfxPropertySetHandle properties, const char* property, int count,
                           int* value);

  /* Puts every element of a property back to its default. */
  OfxStatus (*propReset)(OfxPropertySetHandle properties, const char* property);

  /* Number of elements a property holds now (0 for an unset multi-valued property). */
  OfxStatus (*propGetDimension)(OfxPropertySetHandle properties, const char* property, int* count);
} OfxPropertySuiteV1;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXPROPERTY_H */
