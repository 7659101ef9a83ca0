#include "io/image_read.h"

#include <OpenImageIO/imageio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "io/colour.h"

namespace crackfx::io {
namespace {

// OIIO errors can span lines; a one-line message keeps the first.
std::string firstLine(std::string text) {
  auto newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  return text.empty() ? std::string("unknown reason") : text;
}

Status fileProblem(const ReadRequest& request) {
  struct stat st;
  if (::stat(request.path.c_str(), &st) != 0) {
    return Status::error("cannot read " + request.what + " image '" + request.path +
                         "': " + std::strerror(errno) + "; check the path");
  }
  if (S_ISDIR(st.st_mode)) {
    return Status::error(request.what + " image '" + request.path +
                         "' is a folder; give an image file");
  }
  if (::access(request.path.c_str(), R_OK) != 0) {
    return Status::error("cannot read " + request.what + " image '" + request.path +
                         "': " + std::strerror(errno) + "; check its permissions");
  }
  return Status::success();
}

// Expands the file's channels to straight (unassociated) RGBA. Colour comes from the channels
// that are not alpha: the first three of them, or one as grey. A file with no colour channel
// (alpha only, e.g. `oiiotool in.exr --ch A`) is black with that alpha, as a compositor reads
// it: a premultiplied holdout (Nuke shows it so; OpenEXR's RGBA reader fills missing colour
// with 0). Alpha comes from the alpha channel; without one, a matte is a luma matte and
// anything else is opaque.
void toRgba(const std::vector<float>& src, int nchannels, int alphaChannel, bool matte,
            std::size_t pixels, std::vector<float>* rgba) {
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
    if (alphaChannel >= 0) {
      d[3] = s[alphaChannel];
    } else {
      d[3] = matte ? d[0] : 1.0f;
    }
  }
}

}  // namespace

std::string defaultColourSpace(const std::string& formatName, bool floatingPoint, bool matte) {
  if (matte) return "raw";
  if (formatName == "openexr" || formatName == "hdr" || floatingPoint) return "linear";
  return "sRGB";
}

Status readImage(const ColourConfig& colour, const ReadRequest& request, ReadResult* result) {
  Status status = fileProblem(request);
  if (!status.ok()) return status;

  // Ask for straight colour so that colour conversion happens before premultiplication.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(request.path, &config);
  if (!input) {
    return Status::error("cannot read " + request.what + " image '" + request.path + "': " +
                         firstLine(OIIO::geterror()) + "; the file is corrupt or not an image");
  }
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1) {
    return Status::error(request.what + " image '" + request.path +
                         "' is not a 2D image; give a flat image file");
  }
  std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height);
  std::vector<float> file(pixels * std::size_t(spec.nchannels));
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, file.data())) {
    return Status::error("cannot read " + request.what + " image '" + request.path + "': " +
                         firstLine(input->geterror()) + "; the file is corrupt or truncated");
  }
  for (std::size_t i = 0; i < file.size(); ++i) {
    if (!std::isfinite(file[i])) {
      std::size_t pixel = i / std::size_t(spec.nchannels);
      return Status::error(request.what + " image '" + request.path +
                           "' has a NaN or infinite value (pixel x " +
                           std::to_string(spec.x + int(pixel % std::size_t(spec.width))) + ", y " +
                           std::to_string(spec.y + int(pixel / std::size_t(spec.width))) +
                           " from the top); clean the file, e.g. oiiotool --fixnan black");
    }
  }
  float par = spec.get_float_attribute("PixelAspectRatio", 1.0f);
  if (!std::isfinite(par) || par < 0.01f || par > 100.0f) {
    return Status::error(request.what + " image '" + request.path +
                         "' has an unusable pixel aspect ratio (" + std::to_string(par) +
                         "); fix the file or give the project's with --par");
  }
  result->pixelAspectRatio = double(par);
  bool floatingPoint = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                       spec.format.basetype == OIIO::TypeDesc::HALF ||
                       spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  bool straight = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
  std::string space = request.colourSpace.empty()
                          ? defaultColourSpace(input->format_name(), floatingPoint, request.matte)
                          : request.colourSpace;

  std::vector<float> rgba;
  int alphaChannel = spec.alpha_channel < spec.nchannels ? spec.alpha_channel : -1;
  toRgba(file, spec.nchannels, alphaChannel, request.matte, pixels, &rgba);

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

  // Place the data window in the display window, flipping to rows bottom to top.
  int fullW = spec.full_width > 0 ? spec.full_width : spec.width;
  int fullH = spec.full_height > 0 ? spec.full_height : spec.height;
  result->rgba = Image(fullW, fullH, 4, 0.0f);
  result->colourSpace = space;
  for (int fy = 0; fy < spec.height; ++fy) {
    int yFromTop = spec.y + fy - spec.full_y;
    int y = fullH - 1 - yFromTop;
    if (y < 0 || y >= fullH) continue;
    for (int fx = 0; fx < spec.width; ++fx) {
      int x = spec.x + fx - spec.full_x;
      if (x < 0 || x >= fullW) continue;
      const float* s = rgba.data() + (std::size_t(fy) * std::size_t(spec.width) + fx) * 4;
      std::copy(s, s + 4, result->rgba.at(x, y));
    }
  }
  return Status::success();
}

}  // namespace crackfx::io
