#include "picture_files.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "crackfx/image.h"
#include "io/exr_layers.h"
#include "io/exr_write.h"
#include "io/oiio_module.h"

namespace crackfx::demo {
namespace {

std::string extensionOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot + 1);
}

// What a failed write says after "cannot write 'PATH': " (the first line of `detail`).
Status failure(const std::string& what, const std::string& detail) {
  std::string text = detail;
  const std::size_t newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  return Status::error(what + (text.empty() ? "" : ": " + text) +
                       "; check the folder exists, is writable and has space");
}

// The OpenImageIO module, or why it is missing.
Status moduleFor(const std::string& path, const io::OiioApi** oiio) {
  std::string error;
  *oiio = io::oiioApi(&error);
  if (*oiio != nullptr) return Status::success();
  return Status::error("could not write '" + path + "': " + error);
}

// Writes one image whose first row in memory is `firstRow` and rows are `rowStride` bytes apart
// (negative: bottom-to-top storage).
Status writeImage(const std::string& path, io::WriteRequest request) {
  const io::OiioApi* oiio = nullptr;
  if (Status s = moduleFor(path, &oiio); !s.ok()) return s;
  request.format = extensionOf(path);
  return io::writeFileAtomically(path, [&](const std::string& temporary) {
    request.path = temporary;
    std::string error;
    if (!oiio->write(request, &error)) return failure("the image", error);
    return Status::success();
  });
}

}  // namespace

Status writeDemoImage(const std::string& path, const DemoImage& image) {
  const std::string ext = extensionOf(path);
  const bool exr = ext == "exr";
  if (!exr && ext != "png") {
    return Status::error("demo inputs are .png or .exr files, not '" + path + "'");
  }
  const bool matte = image.channels == 1;
  if (exr) {
    // Float data as it is, through OpenEXR's own writer: no time stamp, so a demo's inputs are
    // the same bytes on every run. Rows bottom to top, as an Image's.
    const Image samples =
        Image::borrow(image.pixels.data(), image.width, image.height, image.channels);
    io::ExrWriteOptions options;
    options.floatPixels = true;
    options.frame.reset();
    if (!matte) return io::writeExrAtomic(path, samples, options);
    return io::writeChannelsExrAtomic(path, {{"Y", &samples, 0, true}}, options);
  }
  // An 8-bit PNG: a matte's one channel, or RGB.
  const int channels = matte ? 1 : 3;
  io::WriteRequest request;
  request.width = image.width;
  request.height = image.height;
  request.channels = channels;
  if (matte) request.names = {"Y"};
  std::vector<std::uint8_t> bytes(std::size_t(image.width) * image.height * channels);
  for (int y = 0; y < image.height; ++y) {
    const float* s = image.at(0, image.height - 1 - y);
    std::uint8_t* d = bytes.data() + std::size_t(y) * image.width * channels;
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < channels; ++c) {
        const float v = s[std::size_t(x) * image.channels + c];
        // Mattes are data (straight 0..1 levels); colour is sRGB-encoded.
        d[std::size_t(x) * channels + c] =
            matte ? std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)) : encodeSrgb(v);
      }
    }
  }
  request.firstRow = bytes.data();
  request.rowStride = std::ptrdiff_t(image.width) * channels;
  return writeImage(path, request);
}

Status readFrameRgb(const std::string& path, LinearRgb* out) {
  std::string error;
  const io::OiioApi* oiio = io::oiioApi(&error);
  int width = 0, height = 0, channels = 0;
  std::vector<float> rgb;
  if (oiio == nullptr || !oiio->readRgb(path, &width, &height, &channels, &rgb, &error)) {
    return Status::error("could not read the rendered frame '" + path + "': " + error +
                         "; render it again");
  }
  if (channels < 3) {
    return Status::error("rendered frame '" + path + "' has " + std::to_string(channels) +
                         " channels, not RGBA; render it again");
  }
  *out = LinearRgb(width, height);
  out->rgb = std::move(rgb);
  return Status::success();
}

Status writePicture(const std::string& path, const Picture& picture) {
  io::WriteRequest request;
  request.width = picture.width;
  request.height = picture.height;
  request.channels = 3;
  request.firstRow = picture.bytes.data();
  request.rowStride = std::ptrdiff_t(picture.width) * 3;
  return writeImage(path, request);
}

Status writeAnimatedGif(const std::string& path, const std::vector<Picture>& pictures,
                        int framesPerSecond) {
  if (pictures.empty()) return Status::error("no frames for the animated GIF '" + path + "'");
  const io::OiioApi* oiio = nullptr;
  if (Status s = moduleFor(path, &oiio); !s.ok()) return s;
  std::vector<const std::uint8_t*> frames;
  for (const Picture& p : pictures) frames.push_back(p.bytes.data());
  return io::writeFileAtomically(path, [&](const std::string& temporary) {
    std::string error;
    if (!oiio->writeGif(temporary, pictures[0].width, pictures[0].height, frames, framesPerSecond,
                        &error)) {
      return failure("the animated GIF", error);
    }
    return Status::success();
  });
}

Status writeTextFile(const std::string& path, const std::string& text, bool executable) {
  return io::writeFileAtomically(path, [&](const std::string& temporary) {
    std::ofstream file(temporary, std::ios::binary);
    file << text;
    file.close();
    if (!file) return failure("the file", std::strerror(errno));
    if (executable && ::chmod(temporary.c_str(), 0755) != 0) {
      return failure("making it executable", std::strerror(errno));
    }
    return Status::success();
  });
}

}  // namespace crackfx::demo
