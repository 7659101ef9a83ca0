#include "io/image_read.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfTestFile.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <iterator>
#include <memory>
#include <new>
#include <optional>

#include "crackfx/memory_limit.h"
#include "io/colour.h"
#include "io/exr_header_check.h"
#include "io/exr_scanline_read.h"
#include "io/exr_threads.h"
#include "io/file_problem.h"
#include "io/oiio_module.h"
#include "job/profile.h"

namespace crackfx::io {
namespace {

// OIIO errors can span lines; a one-line message keeps the first, without the full stop a
// library may end it with (the message goes on after it).
std::string firstLine(std::string text) {
  auto newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.pop_back();
  return text.empty() ? std::string("unknown reason") : text;
}

// Expands the file's channels to straight (unassociated) RGBA. Colour comes from the channels
// that are not alpha: the first three of them, or one as grey. A file with no colour channel
// (alpha only, e.g. `oiiotool in.exr --ch A`) is black with that alpha, as a compositor reads
// it: a premultiplied holdout (Nuke shows it so; OpenEXR's RGBA reader fills missing colour
// with 0). Alpha comes from the alpha channel; without one (or with `matteFromColour`, see
// opaqueMatte), a matte is its first colour channel and anything else is opaque.
void toRgba(const std::vector<float>& src, int nchannels, int alphaChannel, bool matte,
            bool matteFromColour, std::size_t pixels, std::vector<float>* rgba) {
  rgba->assign(pixels * 4, 0.0f);
  int colour[3] = {-1, -1, -1};  // the file channel of R, G, B (-1: none, stays 0)
  int found = 0;
  for (int k = 0; k < nchannels && found < 3; ++k) {
    if (k != alphaChannel) colour[found++] = k;
  }
  if (found > 0 && found < 3) colour[1] = colour[2] = colour[0];  // grey
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* s = src.data() + i * std::size_t(nchannels);
    float* d = rgba->data() + i * 4;
    for (int c = 0; c < 3; ++c) d[c] = colour[c] >= 0 ? s[colour[c]] : 0.0f;
    if (alphaChannel >= 0 && !matteFromColour) {
      d[3] = s[alphaChannel];
    } else {
      d[3] = matte ? d[0] : 1.0f;
    }
  }
}

// Whether channel `channel` of interleaved `pixels` (`nchannels` a pixel) is 1 at every pixel.
bool allOne(const std::vector<float>& pixels, int nchannels, int channel) {
  for (std::size_t i = std::size_t(channel); i < pixels.size(); i += std::size_t(nchannels)) {
    if (!(pixels[i] >= 1.0f)) return false;
  }
  return true;
}

// True when a matte file's alpha is 1 at every pixel while it has colour channels: a matte
// painted white on black and saved as RGBA (or grey and alpha) with its alpha left opaque, as
// paint programs do. Its alpha says nothing (the matte would be the whole frame): the matte is
// its colour, as a file without alpha.
bool opaqueMatte(const std::vector<float>& src, int nchannels, int alphaChannel) {
  return alphaChannel >= 0 && nchannels >= 2 && allOne(src, nchannels, alphaChannel);
}

// The message for a non-finite sample at file pixel (x, y), rows from the top. `after` says what
// made it: nothing (the file holds it), or the conversion to scene-linear, which can overflow a
// finite but huge value (an RGBE exponent near 255 through the sRGB curve) or a colour
// unpremultiplied by an alpha near zero.
std::string nonFiniteMessage(const ReadRequest& request, int x, int y, const std::string& after) {
  const std::string where =
      " (pixel x " + std::to_string(x) + ", y " + std::to_string(y) + " from the top)";
  if (after.empty()) {
    return request.what + " image '" + request.path + "' has a NaN or infinite value" + where +
           "; clean the file, e.g. oiiotool --fixnan black";
  }
  return request.what + " image '" + request.path + "' has a value too large to convert" + where +
         ": " + after + " makes it infinite; clamp the file (e.g. oiiotool --clamp:max=65504) or " +
         "read it in another colour space";
}

// nonFiniteMessage for the first non-finite sample of `pixels` (rows top first, `channels` a
// pixel, `width` pixels a row, the first at file position (x0, y0)); empty when all are finite.
std::string nonFiniteSample(const ReadRequest& request, const std::vector<float>& pixels,
                            int channels, int width, int x0, int y0, const std::string& after) {
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    if (std::isfinite(pixels[i])) continue;
    const std::size_t pixel = i / std::size_t(channels);
    return nonFiniteMessage(request, x0 + int(pixel % std::size_t(width)),
                            y0 + int(pixel / std::size_t(width)), after);
  }
  return {};
}

Status notAnImage(const ReadRequest& request, const std::string& why) {
  return Status::error("cannot read " + request.what + " image '" + request.path +
                       "': " + firstLine(why) + "; the file is corrupt or not an image");
}

Status truncated(const ReadRequest& request, const std::string& why) {
  return Status::error("cannot read " + request.what + " image '" + request.path +
                       "': " + firstLine(why) + "; the file is corrupt or truncated");
}

// The memory ran out while the file was read: said as that, not as a damaged file.
Status outOfMemory(const ReadRequest& request) {
  return Status::error("cannot read " + request.what + " image '" + request.path +
                       "': out of memory; give the render more memory (ulimit -v, the cgroup's "
                       "limit) or run fewer renders at once on this machine");
}

// The image a read makes must fit: `bytesPerPixel` over width x height (file pixels), checked
// before any of it is allocated.
Status checkSize(const ReadRequest& request, std::int64_t width, std::int64_t height,
                 double bytesPerPixel) {
  return checkImageSize(request.what + " image '" + request.path + "'", width, height,
                        bytesPerPixel);
}

// The general path holds the file's channels and their RGBA expansion over the data window,
// then the frame over the display window.
Status checkDecodedSize(const ReadRequest& request, const DecodedImage& file) {
  if (Status s = checkSize(request, file.fullW, file.fullH, 16.0); !s) return s;
  const double dataPixels = double(file.width) * double(file.height);
  const double framePixels = double(file.fullW) * double(file.fullH);
  return checkSize(request, file.width, file.height,
                   4.0 * file.nchannels + 16.0 + 16.0 * framePixels / dataPixels);
}

Status notFlat(const ReadRequest& request) {
  return Status::error(request.what + " image '" + request.path +
                       "' is not a 2D image; give a flat image file");
}

// An EXR's data window, and its display window of fullW x fullH, into `out` (every side
// checked by checkSize first, so that it fits an int).
void setExrWindows(const Imath::Box2i& data, const Imath::Box2i& display, std::int64_t fullW,
                   std::int64_t fullH, DecodedImage* out) {
  out->width = int(std::int64_t(data.max.x) - data.min.x + 1);
  out->height = int(std::int64_t(data.max.y) - data.min.y + 1);
  out->x = data.min.x;
  out->y = data.min.y;
  out->fullX = display.min.x;
  out->fullY = display.min.y;
  out->fullW = int(fullW);
  out->fullH = int(fullH);
}

// Any format OpenImageIO reads, through its module.
Status decodeWithOiio(const ReadRequest& request, DecodedImage* out) {
  std::string error;
  const OiioApi* oiio = oiioApi(&error);
  if (oiio == nullptr) {
    return Status::error("cannot read " + request.what + " image '" + request.path + "': " + error);
  }
  out->maxPixelBytes = double(usableMemoryBytes());
  switch (oiio->decode(request.path, out, &error)) {
    case DecodeResult::Ok:
      return Status::success();
    case DecodeResult::TooBig: {
      Status size = checkSize(request, out->width, out->height, 4.0 * out->nchannels);
      return size ? Status::error(request.what + " image '" + request.path + "' is too big") : size;
    }
    case DecodeResult::CannotOpen:
      return notAnImage(request, error);
    case DecodeResult::NotFlat:
      return notFlat(request);
    case DecodeResult::CannotRead:
      break;
  }
  return truncated(request, error);
}

// The channels of an ordinary EXR in the order OpenImageIO gives them (R, G, B, A; Y, A), or
// false for any other set (layers, other names, integer samples), which OpenImageIO reads.
bool plainExrChannels(const Imf::ChannelList& list, std::vector<std::string>* names) {
  bool seen[5] = {false, false, false, false, false};
  const char* order[5] = {"R", "G", "B", "Y", "A"};
  for (auto c = list.begin(); c != list.end(); ++c) {
    if (c.channel().type != Imf::HALF && c.channel().type != Imf::FLOAT) return false;
    if (c.channel().xSampling != 1 || c.channel().ySampling != 1) return false;
    int k = 0;
    while (k < 5 && std::strcmp(c.name(), order[k]) != 0) ++k;
    if (k == 5) return false;
    seen[k] = true;
  }
  if (seen[3] && (seen[0] || seen[1] || seen[2])) return false;  // Y with colour: unusual
  for (int k = 0; k < 5; ++k) {
    if (seen[k]) names->push_back(order[k]);
  }
  return !names->empty();
}

// An ordinary EXR (single part, not deep, plain channels) opened in `file`, its channels in
// `names`; false for any other file, which the general path reads. Throws what OpenEXR throws.
bool openPlainExr(const std::string& path, std::optional<Imf::InputFile>& file,
                  std::vector<std::string>& names) {
  bool tiled = false, deep = false, multiPart = false;
  if (!Imf::isOpenExrFile(path.c_str(), tiled, deep, multiPart) || deep || multiPart) return false;
  useEveryCoreForExr();
  file.emplace(path.c_str());
  return plainExrChannels(file->header().channels(), &names);
}

// Whether an EXR stores its colour as luminance and chroma (Y, RY, BY, the chroma at half
// resolution: OpenEXR's RgbaOutputFile with WRITE_YC, some cameras' and players' files).
bool luminanceChroma(const Imf::ChannelList& list) {
  return list.findChannel("RY") != nullptr && list.findChannel("BY") != nullptr;
}

// A luminance-chroma EXR through OpenEXR's RGBA interface, which rebuilds R, G, B (at full
// resolution, by the file's chromaticities) and keeps A.
Status decodeLuminanceChroma(const ReadRequest& request, DecodedImage* out) {
  Imf::RgbaInputFile file(request.path.c_str());
  const Imath::Box2i& data = file.dataWindow();
  const Imath::Box2i& display = file.displayWindow();
  const std::int64_t width = std::int64_t(data.max.x) - data.min.x + 1;
  const std::int64_t height = std::int64_t(data.max.y) - data.min.y + 1;
  const std::int64_t fullW = std::int64_t(display.max.x) - display.min.x + 1;
  const std::int64_t fullH = std::int64_t(display.max.y) - display.min.y + 1;
  if (width <= 0 || height <= 0 || fullW <= 0 || fullH <= 0) return notFlat(request);
  if (Status s = checkSize(request, fullW, fullH, 16.0); !s) return s;
  if (Status s = checkSize(request, width, height, 24.0); !s) return s;
  setExrWindows(data, display, fullW, fullH, out);
  const bool alpha = (file.channels() & Imf::WRITE_A) != 0;
  out->nchannels = alpha ? 4 : 3;
  out->alphaChannel = alpha ? 3 : -1;
  if (Status s = checkDecodedSize(request, *out); !s) return s;
  if (!file.isComplete()) return truncated(request, "some pixels are missing");
  out->pixelAspectRatio = file.pixelAspectRatio();
  out->floatingPoint = true;
  out->formatName = "openexr";
  std::vector<Imf::Rgba> rgba(std::size_t(width) * std::size_t(height));
  file.setFrameBuffer(rgba.data() - data.min.x - std::ptrdiff_t(data.min.y) * width, 1,
                      std::size_t(width));
  file.readPixels(data.min.y, data.max.y);
  out->pixels.resize(rgba.size() * std::size_t(out->nchannels));
  float* d = out->pixels.data();
  for (const Imf::Rgba& p : rgba) {
    *d++ = float(p.r);
    *d++ = float(p.g);
    *d++ = float(p.b);
    if (alpha) *d++ = float(p.a);
  }
  return Status::success();
}

// An ordinary single-part EXR with OpenEXR's own reader (the same samples as OpenImageIO's:
// half and float to float are exact); `*handled` false leaves the file to OpenImageIO.
Status decodeExr(const ReadRequest& request, DecodedImage* out, bool* handled) {
  *handled = false;
  try {
    std::optional<Imf::InputFile> file;
    std::vector<std::string> names;
    if (!openPlainExr(request.path, file, names)) {
      if (!file || !luminanceChroma(file->header().channels())) return Status::success();
      *handled = true;
      return decodeLuminanceChroma(request, out);
    }
    *handled = true;
    const Imf::Header& header = file->header();
    const Imath::Box2i& data = header.dataWindow();
    const Imath::Box2i& display = header.displayWindow();
    // Windows in 64 bits: a header may declare any ints, and their spans overflow an int.
    const std::int64_t width = std::int64_t(data.max.x) - data.min.x + 1;
    const std::int64_t height = std::int64_t(data.max.y) - data.min.y + 1;
    if (width <= 0 || height <= 0) return notFlat(request);
    std::int64_t fullW = std::int64_t(display.max.x) - display.min.x + 1;
    std::int64_t fullH = std::int64_t(display.max.y) - display.min.y + 1;
    if (fullW <= 0) fullW = width;
    if (fullH <= 0) fullH = height;
    // Each within kMaxImagePixels, so every side fits an int.
    if (Status s = checkSize(request, fullW, fullH, 16.0); !s) return s;
    if (Status s = checkSize(request, width, height, 16.0); !s) return s;
    setExrWindows(data, display, fullW, fullH, out);
    out->nchannels = int(names.size());
    if (Status s = checkDecodedSize(request, *out); !s) return s;
    if (!file->isComplete()) return truncated(request, "some pixels are missing");
    out->alphaChannel = names.back() == "A" ? out->nchannels - 1 : -1;
    out->pixelAspectRatio = header.pixelAspectRatio();
    out->floatingPoint = true;
    out->formatName = "openexr";
    const std::size_t xStride = sizeof(float) * std::size_t(out->nchannels);
    const std::size_t yStride = xStride * std::size_t(out->width);
    out->pixels.resize(std::size_t(out->height) * yStride / sizeof(float));
    // Slices address pixel (0, 0) of the file's coordinates: the data window's origin offsets.
    char* origin = reinterpret_cast<char*>(out->pixels.data()) -
                   std::ptrdiff_t(data.min.x) * std::ptrdiff_t(xStride) -
                   std::ptrdiff_t(data.min.y) * std::ptrdiff_t(yStride);
    Imf::FrameBuffer frameBuffer;
    std::vector<ExrFloatSlice> slices;
    for (std::size_t c = 0; c < names.size(); ++c) {
      frameBuffer.insert(names[c],
                         Imf::Slice(Imf::FLOAT, origin + c * sizeof(float), xStride, yStride));
      slices.push_back({names[c], out->pixels.data() + c, std::ptrdiff_t(out->nchannels),
                        std::ptrdiff_t(yStride / sizeof(float))});
    }
    if (!readScanlineExr(request.path, header, slices)) {
      file->setFrameBuffer(frameBuffer);
      file->readPixels(data.min.y, data.max.y);
    }
  } catch (const std::bad_alloc&) {
    *handled = true;
    return outOfMemory(request);
  } catch (const std::exception& e) {
    *handled = true;
    return truncated(request, e.what());
  }
  return Status::success();
}

// The common case in one buffer: a single-part EXR of R,G,B[,A], Y[,A] or A whose data window
// is its display window, in a colour space that needs no conversion. The samples go straight
// into the result, rows flipped by the slices' negative row stride; every step after is the
// general path's, pixel by pixel, so the values are the same bits. With `request.alphaOnly` only
// the channel that becomes alpha is read. `*handled` false leaves the file to the general path.
Status readPlainExr(const ColourConfig& colour, const ReadRequest& request, ReadResult* result,
                    bool* handled) {
  *handled = false;
  const std::string space = request.colourSpace.empty()
                                ? defaultColourSpace("openexr", true, request.matte)
                                : request.colourSpace;
  if (!colour.isNoOp(space)) return Status::success();
  Image image;
  bool alpha = false, grey = false, rgb = false;
  int width = 0, height = 0, left = 0, top = 0;
  try {
    std::optional<Imf::InputFile> file;
    std::vector<std::string> names;
    if (!openPlainExr(request.path, file, names)) return Status::success();
    const Imf::Header& header = file->header();
    const Imath::Box2i& data = header.dataWindow();
    if (!(data == header.displayWindow())) return Status::success();
    rgb = names.size() >= 3;
    grey = names.front() == "Y";
    alpha = names.back() == "A";
    if (!(rgb || grey || names == std::vector<std::string>{"A"})) return Status::success();
    const std::int64_t width64 = std::int64_t(data.max.x) - data.min.x + 1;
    const std::int64_t height64 = std::int64_t(data.max.y) - data.min.y + 1;
    if (width64 <= 0 || height64 <= 0) return Status::success();
    *handled = true;
    if (Status s = checkSize(request, width64, height64, request.alphaOnly ? 4.0 : 16.0); !s) {
      return s;
    }
    if (!file->isComplete()) return truncated(request, "some pixels are missing");
    width = int(width64);
    height = int(height64);
    left = data.min.x;
    top = data.min.y;
    const float par = header.pixelAspectRatio();
    if (!std::isfinite(par) || par < 0.01f || par > 100.0f) {
      return Status::error(request.what + " image '" + request.path +
                           "' has an unusable pixel aspect ratio (" + std::to_string(par) +
                           "); fix the file or give the project's with --par");
    }
    result->pixelAspectRatio = double(par);
    const int channels = request.alphaOnly ? 1 : 4;
    image = Image(width, height, channels, 0.0f);
    // File row data.min.y (the top) goes to image row height - 1, and down from there.
    const std::ptrdiff_t xStride = channels * std::ptrdiff_t(sizeof(float));
    const std::ptrdiff_t yStride = -xStride * width;
    char* origin = reinterpret_cast<char*>(image.row(height - 1)) -
                   std::ptrdiff_t(data.min.x) * xStride - std::ptrdiff_t(data.min.y) * yStride;
    Imf::FrameBuffer frameBuffer;
    std::vector<ExrFloatSlice> slices;
    // Alpha alone: the alpha channel, else (a luma matte, as toRgba) the first one.
    const std::string alphaSource = alpha ? "A" : names.front();
    for (const std::string& name : names) {
      int slot = name == "G" ? 1 : name == "B" ? 2 : name == "A" ? 3 : 0;
      if (request.alphaOnly) {
        if (name != alphaSource) continue;
        slot = 0;
      }
      frameBuffer.insert(name, Imf::Slice(Imf::FLOAT, origin + slot * sizeof(float),
                                          std::size_t(xStride), std::size_t(yStride)));
      slices.push_back(
          {name, image.row(height - 1) + slot, channels, -std::ptrdiff_t(channels) * width});
    }
    if (!readScanlineExr(request.path, header, slices)) {
      file->setFrameBuffer(frameBuffer);
      file->readPixels(data.min.y, data.max.y);
    }
  } catch (const std::bad_alloc&) {
    *handled = true;
    return outOfMemory(request);
  } catch (const std::exception& e) {
    *handled = true;
    return truncated(request, e.what());
  }
  // One pass in file order (rows top first): the first non-finite sample is named as the
  // general path names it; then, as toRgba, grey to R, G, B and without alpha a luma matte or
  // opaque; then, as the general path does for an associated (EXR) file, unpremultiply and
  // premultiply (the conversion itself changes nothing).
  // A matte whose alpha is opaque everywhere is read from its colour (opaqueMatte): by the
  // general path, which has every channel.
  if (request.matte && alpha && (rgb || grey) &&
      allOne(image.pixels, image.channels, request.alphaOnly ? 0 : 3)) {
    *handled = false;
    return Status::success();
  }
  const int colourSlots = request.alphaOnly ? 0 : rgb ? 3 : grey ? 1 : 0;
  const bool checkAlpha = request.alphaOnly || alpha;
  const bool convert = !request.alphaOnly && !colour.isData(space);
  for (int fy = 0; fy < height; ++fy) {
    float* p = image.row(height - 1 - fy);
    for (int fx = 0; fx < width; ++fx, p += image.channels) {
      bool finite = !checkAlpha || std::isfinite(p[request.alphaOnly ? 0 : 3]);
      for (int c = 0; c < colourSlots; ++c) finite = finite && std::isfinite(p[c]);
      if (!finite) return Status::error(nonFiniteMessage(request, left + fx, top + fy, ""));
      if (request.alphaOnly) continue;
      if (grey) p[1] = p[2] = p[0];
      if (!alpha) p[3] = request.matte ? p[0] : 1.0f;
      if (convert) {
        if (p[3] > 0.0f) {
          for (int c = 0; c < 3; ++c) p[c] /= p[3];
        }
        for (int c = 0; c < 3; ++c) p[c] *= p[3];
        // Unpremultiplying by an alpha near zero can overflow.
        if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) {
          return Status::error(
              nonFiniteMessage(request, left + fx, top + fy, "unpremultiplying by its alpha"));
        }
      }
    }
  }
  result->image = std::move(image);
  result->colourSpace = space;
  return Status::success();
}

}  // namespace

std::string defaultColourSpace(const std::string& formatName, bool floatingPoint, bool matte) {
  if (matte) return "raw";
  if (formatName == "openexr" || formatName == "hdr" || floatingPoint) return "linear";
  return "sRGB";
}

Status readImage(const ColourConfig& colour, const ReadRequest& request, ReadResult* result) {
  Status status = fileProblem(request.what + " image", request.path, "an image file");
  if (!status.ok()) return status;

  std::unique_ptr<job::profile::Scope> timer =
      std::make_unique<job::profile::Scope>("decode " + request.what);
  status = checkExrHeaders(request.path, request.what + " image '" + request.path + "'");
  if (!status.ok()) return status;
  bool plain = false;
  status = readPlainExr(colour, request, result, &plain);
  if (plain) return status;
  DecodedImage file;
  bool exr = false;
  status = decodeExr(request, &file, &exr);
  if (!status.ok()) return status;
  if (!exr) status = decodeWithOiio(request, &file);
  if (status.ok() && !exr) status = checkDecodedSize(request, file);
  if (!status.ok()) return status;
  float par = file.pixelAspectRatio;
  if (!std::isfinite(par) || par < 0.01f || par > 100.0f) {
    return Status::error(request.what + " image '" + request.path +
                         "' has an unusable pixel aspect ratio (" + std::to_string(par) +
                         "); fix the file or give the project's with --par");
  }
  result->pixelAspectRatio = double(par);
  bool straight = file.straight;
  std::string space = request.colourSpace.empty()
                          ? defaultColourSpace(file.formatName, file.floatingPoint, request.matte)
                          : request.colourSpace;
  std::size_t pixels = std::size_t(file.width) * std::size_t(file.height);

  timer = std::make_unique<job::profile::Scope>("convert " + request.what);
  std::vector<float> rgba;
  const bool matteFromColour =
      request.matte && opaqueMatte(file.pixels, file.nchannels, file.alphaChannel);
  toRgba(file.pixels, file.nchannels, file.alphaChannel, request.matte, matteFromColour, pixels,
         &rgba);
  std::vector<float>().swap(file.pixels);
  // Only the channels read are checked: a renderer's depth (Z) is infinite where no surface is,
  // and the other layers of a file are not the image.
  std::string problem = nonFiniteSample(request, rgba, 4, file.width, file.x, file.y, "");
  if (!problem.empty()) return Status::error(problem);

  bool convert = !colour.isData(space);
  if (convert && !straight) {  // associated file data: unpremultiply, convert, premultiply
    for (std::size_t i = 0; i < pixels; ++i) {
      float* p = rgba.data() + i * 4;
      if (p[3] > 0.0f) {
        for (int c = 0; c < 3; ++c) p[c] /= p[3];
      }
    }
  }
  status = colour.toSceneLinear(space, rgba.data(), pixels);
  if (!status.ok()) {
    return Status::error(request.what + " image '" + request.path + "': " + status.message());
  }
  if (convert || straight) {
    for (std::size_t i = 0; i < pixels; ++i) {
      float* p = rgba.data() + i * 4;
      for (int c = 0; c < 3; ++c) p[c] *= p[3];
    }
  }
  problem = nonFiniteSample(request, rgba, 4, file.width, file.x, file.y,
                            "the conversion from '" + space + "' to scene-linear");
  if (!problem.empty()) return Status::error(problem);

  // Place the data window in the display window, flipping to rows bottom to top: in place when
  // they are one (every PNG, TIFF...), sparing a second frame of fresh memory.
  const int fullW = file.fullW, fullH = file.fullH;
  result->colourSpace = space;
  if (file.x == file.fullX && file.y == file.fullY && file.width == fullW && file.height == fullH) {
    Image& image = result->image;
    image = Image();
    image.width = fullW;
    image.height = fullH;
    image.channels = 4;
    image.pixels = std::move(rgba);
    for (int y = 0; y < fullH / 2; ++y) {
      std::swap_ranges(image.row(y), image.row(y) + std::size_t(fullW) * 4,
                       image.row(fullH - 1 - y));
    }
    if (request.alphaOnly) result->image = matteFrom(result->image);
    return Status::success();
  }
  result->image = Image(fullW, fullH, 4, 0.0f);
  for (int fy = 0; fy < file.height; ++fy) {
    int yFromTop = file.y + fy - file.fullY;
    int y = fullH - 1 - yFromTop;
    if (y < 0 || y >= fullH) continue;
    for (int fx = 0; fx < file.width; ++fx) {
      int x = file.x + fx - file.fullX;
      if (x < 0 || x >= fullW) continue;
      const float* s = rgba.data() + (std::size_t(fy) * std::size_t(file.width) + fx) * 4;
      std::copy(s, s + 4, result->image.at(x, y));
    }
  }
  if (request.alphaOnly) result->image = matteFrom(result->image);
  return Status::success();
}

std::string lowerExtension(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  std::string extension = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

bool imagesBeyondTheFirst(const std::string& path, std::string* note) {
  if (exrPartsNote(path, note)) return true;
  if (!fileProblem("image", path, "an image file").ok() || Imf::isOpenExrFile(path.c_str())) {
    return false;
  }
  // Only formats that hold several images are opened to count them (the open costs ~10 ms).
  const std::string extension = lowerExtension(path);
  const char* several[] = {"tif", "tiff", "tx", "psd", "gif", "ico", "dds", "heic", "heif"};
  if (std::find(std::begin(several), std::end(several), extension) == std::end(several)) {
    return false;
  }
  const OiioApi* oiio = oiioApi(nullptr);
  const int count = oiio != nullptr ? oiio->subimages(path) : 0;
  if (count < 2) return false;
  *note = "has " + std::to_string(count) + (count == 1000 ? " or more" : "") +
          " subimages (pages): only the first is read";
  return true;
}

}  // namespace crackfx::io
