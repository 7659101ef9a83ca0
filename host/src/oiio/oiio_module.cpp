// crackfx_oiio.so: everything crackfx asks of OpenImageIO (io/oiio_module.h), loaded only when
// a file needs it.
#include "io/oiio_module.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "crackfx/memory_limit.h"

namespace crackfx::io {
namespace {

DecodeResult decode(const std::string& path, DecodedImage* out, std::string* error) {
  // Ask for straight colour so that colour conversion happens before premultiplication.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path, &config);
  if (!input) {
    *error = OIIO::geterror();
    return DecodeResult::CannotOpen;
  }
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1) {
    return DecodeResult::NotFlat;
  }
  out->width = spec.width;
  out->height = spec.height;
  out->nchannels = spec.nchannels;
  out->x = spec.x;
  out->y = spec.y;
  out->fullX = spec.full_x;
  out->fullY = spec.full_y;
  out->fullW = spec.full_width > 0 ? spec.full_width : spec.width;
  out->fullH = spec.full_height > 0 ? spec.full_height : spec.height;
  out->alphaChannel = spec.alpha_channel < spec.nchannels ? spec.alpha_channel : -1;
  out->pixelAspectRatio = spec.get_float_attribute("PixelAspectRatio", 1.0f);
  out->floatingPoint = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                       spec.format.basetype == OIIO::TypeDesc::HALF ||
                       spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  out->straight = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
  out->formatName = input->format_name();
  const double pixels = double(spec.width) * double(spec.height);
  if (pixels > double(kMaxImagePixels) ||
      pixels * spec.nchannels * sizeof(float) > out->maxPixelBytes) {
    return DecodeResult::TooBig;  // before allocating: the header may be all there is
  }
  out->pixels.resize(std::size_t(spec.width) * std::size_t(spec.height) *
                     std::size_t(spec.nchannels));
  // A TIFF cut short reads as success with its missing strips left black: only the reader's
  // error text tells, so any error it holds fails the read.
  const bool read =
      input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out->pixels.data());
  *error = input->geterror();
  if (!read || !error->empty()) return DecodeResult::CannotRead;
  return DecodeResult::Ok;
}

bool write(const WriteRequest& request, std::string* error) {
  auto out = OIIO::ImageOutput::create(request.format);
  if (!out) {
    *error = OIIO::geterror();
    return false;
  }
  const OIIO::TypeDesc type = request.floatSamples ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(request.width, request.height, request.channels, type);
  if (!request.names.empty()) spec.channelnames = request.names;
  if (request.zip) spec.attribute("compression", "zip");
  if (!out->open(request.path, spec) ||
      !out->write_image(type, request.firstRow, OIIO::AutoStride, request.rowStride) ||
      !out->close()) {
    *error = out->geterror();
    return false;
  }
  return true;
}

bool readRgb(const std::string& path, int* width, int* height, int* channels,
             std::vector<float>* rgb, std::string* error) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    *error = OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  *width = spec.width;
  *height = spec.height;
  *channels = spec.nchannels;
  if (spec.nchannels < 3) return true;
  rgb->assign(std::size_t(spec.width) * std::size_t(spec.height) * 3, 0.0f);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, rgb->data())) {
    *error = in->geterror();
    return false;
  }
  return true;
}

bool writeGif(const std::string& path, int width, int height,
              const std::vector<const std::uint8_t*>& frames, int framesPerSecond,
              std::string* error) {
  auto out = OIIO::ImageOutput::create("gif");
  if (!out || !out->supports("appendsubimage")) {
    *error = OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  const int fps[2] = {framesPerSecond, 1};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, fps);
  spec.attribute("oiio:LoopCount", 0);  // forever
  spec.attribute("gif:LoopCount", 0);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto mode = i == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage;
    if (!out->open(path, spec, mode) || !out->write_image(OIIO::TypeDesc::UINT8, frames[i])) {
      *error = out->geterror();
      return false;
    }
  }
  if (!out->close()) {
    *error = out->geterror();
    return false;
  }
  return true;
}

// One thread: every output pixel is computed alone, but a fixed thread count keeps the work (and
// any future change in how OpenImageIO splits it) out of the result.
bool resize(const float* src, int srcWidth, int srcHeight, int channels, float* dst, int dstWidth,
            int dstHeight, std::string* error) {
  const OIIO::ImageBuf in(OIIO::ImageSpec(srcWidth, srcHeight, channels, OIIO::TypeDesc::FLOAT),
                          const_cast<float*>(src));
  OIIO::ImageBuf out(OIIO::ImageSpec(dstWidth, dstHeight, channels, OIIO::TypeDesc::FLOAT), dst);
  if (!OIIO::ImageBufAlgo::resize(out, in, "box", 1.0f, OIIO::ROI(), 1)) {
    *error = out.geterror();
    return false;
  }
  return true;
}

int subimages(const std::string& path) {
  auto input = OIIO::ImageInput::open(path);
  if (!input) {
    OIIO::geterror();  // cleared: the read that follows says why
    return 0;
  }
  int count = 1;
  while (count < 1000 && input->seek_subimage(count, 0)) ++count;
  return count;
}

const OiioApi kApi{kOiioApiVersion, decode, write, readRgb, writeGif, resize, subimages};

}  // namespace
}  // namespace crackfx::io

extern "C" __attribute__((visibility("default"))) const crackfx::io::OiioApi* crackfx_oiio_api() {
  return &crackfx::io::kApi;
}
