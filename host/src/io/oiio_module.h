// OpenImageIO behind a module loaded on first use (crackfx_oiio.so, built from host/src/oiio/):
// OpenImageIO pulls in some 250 shared libraries, whose loading cost more than a whole EXR
// render, so the program links only OpenEXR and OpenColorIO and opens the module when a file
// needs OpenImageIO (a PNG, TIFF, JPEG... clip, the demo's pictures). The module and the program
// are built together: the interface is plain C++ types, checked by a version number.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace crackfx::io {

// A file's pixels as read: the data window's channels interleaved as float, rows top first,
// with what the conversion to RGBA needs to know (in OpenImageIO's terms).
struct DecodedImage {
  int width = 0, height = 0, nchannels = 0;        // the data window
  int x = 0, y = 0;                                // its origin (y down, as the file's)
  int fullX = 0, fullY = 0, fullW = 0, fullH = 0;  // the display window
  int alphaChannel = -1;
  float pixelAspectRatio = 1.0f;
  bool floatingPoint = false;
  bool straight = false;  // the file's colour is unassociated
  std::string formatName;
  std::vector<float> pixels;
  // In: a file whose pixels (width x height x nchannels floats) need more bytes, or that has
  // more than kMaxImagePixels, is not read (TooBig, the fields above set).
  double maxPixelBytes = 0;
};

enum class DecodeResult { Ok, CannotOpen, NotFlat, CannotRead, TooBig };

// One image to write: rows `rowStride` bytes apart from `firstRow` (negative: bottom to top).
struct WriteRequest {
  std::string path;    // the file written
  std::string format;  // OpenImageIO's format name or extension, e.g. "png", "exr"
  int width = 0, height = 0, channels = 0;
  bool floatSamples = false;       // float data and file; else 8-bit
  std::vector<std::string> names;  // channel names; empty: OpenImageIO's default
  bool zip = false;                // EXR ZIP compression
  const void* firstRow = nullptr;
  std::ptrdiff_t rowStride = 0;
};

struct OiioApi {
  int version;  // kOiioApiVersion
  // Any file OpenImageIO reads, asking for straight colour; `error` says why it failed.
  DecodeResult (*decode)(const std::string& path, DecodedImage* out, std::string* error);
  bool (*write)(const WriteRequest& request, std::string* error);
  // The first three channels as float, top row first; `channels` the file's count.
  bool (*readRgb)(const std::string& path, int* width, int* height, int* channels,
                  std::vector<float>* rgb, std::string* error);
  // An animated GIF of 8-bit RGB frames, looping forever.
  bool (*writeGif)(const std::string& path, int width, int height,
                   const std::vector<const std::uint8_t*>& frames, int framesPerSecond,
                   std::string* error);
  // Resizes `src` (srcWidth x srcHeight pixels of `channels` interleaved floats, rows in any
  // order, kept) to `dst` (dstWidth x dstHeight) with a box filter one destination pixel wide:
  // each pixel the mean of the source area under it. The same bytes on every run.
  bool (*resize)(const float* src, int srcWidth, int srcHeight, int channels, float* dst,
                 int dstWidth, int dstHeight, std::string* error);
  // How many subimages a file holds (a TIFF's pages, a multi-part file's parts), at most 1000;
  // 0 when it cannot be opened. `decode` reads the first.
  int (*subimages)(const std::string& path);
};

constexpr int kOiioApiVersion = 4;

// The module's interface, loaded on the first call; null with `error` saying why and the fix
// (the module is missing or from another build: reinstall; the memory limit leaves too little
// to map its libraries: raise it).
const OiioApi* oiioApi(std::string* error);

}  // namespace crackfx::io

// The module's one entry point.
extern "C" const crackfx::io::OiioApi* crackfx_oiio_api();
