// Reading clip images: any file OpenImageIO reads, converted to premultiplied scene-linear RGBA
// float (or its alpha alone), rows bottom to top (OFX canonical, y up). EXR files are read with
// OpenEXR; other formats through the OpenImageIO module (io/oiio_module.h), loaded when one is
// read.
#pragma once

#include <string>

#include "crackfx/image.h"
#include "crackfx/status.h"

namespace crackfx::io {

class ColourConfig;

struct ReadRequest {
  std::string path;
  std::string what;         // how errors name the image, e.g. "clip FrontMatte"
  std::string colourSpace;  // empty: by file (see defaultColourSpace)
  bool matte = false;       // a matte: raw data; alpha = first channel without alpha or when opaque
  bool alphaOnly = false;   // the result is the alpha alone (1 channel): for a matte clip
};

struct ReadResult {
  Image image;              // RGBA premultiplied scene-linear, or the alpha alone; row 0 = bottom
  std::string colourSpace;  // the colour space the file was read as
  double pixelAspectRatio = 1.0;  // the file's (OIIO "PixelAspectRatio"): pixel width / height
};

// The colour space a file is read as when none is given: mattes are data; floating-point
// files (EXR, HDR, float TIFF) are linear; 8- and 16-bit integer files are sRGB.
std::string defaultColourSpace(const std::string& formatName, bool floatingPoint, bool matte);

Status readImage(const ColourConfig& colour, const ReadRequest& request, ReadResult* result);

// The part of `path` after its last '.', in lower case ("exr", "tif"); empty without a '.'.
std::string lowerExtension(const std::string& path);

// True when the file at `path` holds more images than the one readImage reads (the first): an
// EXR's other parts, the other pages of a TIFF, PSD, GIF... (formats that cannot hold several,
// PNG, JPEG, DPX..., are not opened). `note` says so in words that follow the file's name,
// e.g. "has 2 parts: only the first, 'beauty', is read (not 'depth')".
bool imagesBeyondTheFirst(const std::string& path, std::string* note);

}  // namespace crackfx::io
