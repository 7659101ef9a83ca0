/* crackfx's rendition of the OpenFX C API: pixel structs for the standard component orders and
 * depths. Names and layouts follow the OpenFX 1.4 specification; see ofxCore.h. */
#ifndef CRACKFX_OPENFX_OFXPIXELS_H
#define CRACKFX_OPENFX_OFXPIXELS_H

#ifdef __cplusplus
extern "C" {
#endif

/* Suffix B: unsigned 8 bit, S: unsigned 16 bit, F: 32 bit float, D: 64 bit float. */

typedef struct OfxRGBAColourB {
  unsigned char r, g, b, a;
} OfxRGBAColourB;

typedef struct OfxRGBAColourS {
  unsigned short r, g, b, a;
} OfxRGBAColourS;

typedef struct OfxRGBAColourF {
  float r, g, b, a;
} OfxRGBAColourF;

typedef struct OfxRGBAColourD {
  double r, g, b, a;
} OfxRGBAColourD;

typedef struct OfxRGBColourB {
  unsigned char r, g, b;
} OfxRGBColourB;

typedef struct OfxRGBColourS {
  unsigned short r, g, b;
} OfxRGBColourS;

typedef struct OfxRGBColourF {
  float r, g, b;
} OfxRGBColourF;

typedef struct OfxRGBColourD {
  double r, g, b;
} OfxRGBColourD;

#ifdef __cplusplus
}
#endif

#endif /* CRACKFX_OPENFX_OFXPIXELS_H */
