#include "demo/picture_files.h"

#include <OpenImageIO/imageio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>

#include "io/temp_files.h"

namespace crackfx::demo {
namespace {

std::string extensionOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot + 1);
}

// "dir/.name.tmp-PID.ext": hidden, beside the final file (so the rename is atomic), same
// extension (so tools that look at it see the right format).
std::string temporaryPathFor(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string ext = extensionOf(name);
  return dir + "." + name + ".tmp-" + std::to_string(::getpid()) + (ext.empty() ? "" : "." + ext);
}

// Runs `write` on a temporary path and renames it to `path` when it succeeded.
Status writeAtomically(const std::string& path,
                       const std::function<Status(const std::string&)>& write) {
  io::installTempFileCleanup();
  const std::string temporary = temporaryPathFor(path);
  const int slot = io::registerTempFile(temporary);
  Status status = write(temporary);
  if (status.ok() && std::rename(temporary.c_str(), path.c_str()) != 0) {
    status = Status::error("could not rename '" + temporary + "' to '" + path +
                           "': " + std::strerror(errno) + "; check the folder's permissions");
  }
  if (!status.ok()) std::remove(temporary.c_str());
  io::unregisterTempFile(slot);
  return status;
}

Status oiioError(const std::string& path, const std::string& what, const std::string& detail) {
  std::string text = detail;
  const std::size_t newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  return Status::error("could not " + what + " '" + path + "'" + (text.empty() ? "" : ": " + text) +
                       "; check the folder exists, is writable and has space");
}

// Writes one image whose first row in memory is `firstRow` and rows are `rowStride` bytes apart
// (negative: bottom-to-top storage).
Status writeImage(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc format,
                  const void* firstRow, std::ptrdiff_t rowStride) {
  return writeAtomically(path, [&](const std::string& temporary) {
    auto out = OIIO::ImageOutput::create(extensionOf(path));
    if (!out) return oiioError(path, "write", OIIO::geterror());
    if (!out->open(temporary, spec) ||
        !out->write_image(format, firstRow, OIIO::AutoStride, rowStride) || !out->close()) {
      return oiioError(path, "write", out->geterror());
    }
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
  const int channels = matte ? 1 : exr ? 4 : 3;
  OIIO::ImageSpec spec(image.width, image.height, channels,
                       exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (matte) spec.channelnames = {"Y"};
  if (exr) spec.attribute("compression", "zip");
  if (exr) {
    // Float data as it is; the last row in memory is the top of the picture.
    const std::ptrdiff_t row = std::ptrdiff_t(image.width) * image.channels * sizeof(float);
    return writeImage(path, spec, OIIO::TypeDesc::FLOAT, image.at(0, image.height - 1), -row);
  }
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
  return writeImage(path, spec, OIIO::TypeDesc::UINT8, bytes.data(),
                    std::ptrdiff_t(image.width) * channels);
}

Status readFrameRgb(const std::string& path, LinearRgb* out) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    return Status::error("could not read the rendered frame '" + path + "': " + OIIO::geterror() +
                         "; render it again");
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.nchannels < 3) {
    return Status::error("rendered frame '" + path + "' has " + std::to_string(spec.nchannels) +
                         " channels, not RGBA; render it again");
  }
  *out = LinearRgb(spec.width, spec.height);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, out->rgb.data())) {
    return Status::error("could not read the rendered frame '" + path + "': " + in->geterror() +
                         "; render it again");
  }
  return Status::success();
}

Status writePicture(const std::string& path, const Picture& picture) {
  OIIO::ImageSpec spec(picture.width, picture.height, 3, OIIO::TypeDesc::UINT8);
  return writeImage(path, spec, OIIO::TypeDesc::UINT8, picture.bytes.data(),
                    std::ptrdiff_t(picture.width) * 3);
}

Status writeAnimatedGif(const std::string& path, const std::vector<Picture>& pictures,
                        int framesPerSecond) {
  if (pictures.empty()) return Status::error("no frames for the animated GIF '" + path + "'");
  return writeAtomically(path, [&](const std::string& temporary) {
    auto out = OIIO::ImageOutput::create("gif");
    if (!out || !out->supports("appendsubimage")) {
      return oiioError(path, "write the animated GIF", OIIO::geterror());
    }
    OIIO::ImageSpec spec(pictures[0].width, pictures[0].height, 3, OIIO::TypeDesc::UINT8);
    const int fps[2] = {framesPerSecond, 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, fps);
    spec.attribute("oiio:LoopCount", 0);  // forever
    spec.attribute("gif:LoopCount", 0);
    for (std::size_t i = 0; i < pictures.size(); ++i) {
      const auto mode = i == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage;
      if (!out->open(temporary, spec, mode) ||
          !out->write_image(OIIO::TypeDesc::UINT8, pictures[i].bytes.data())) {
        return oiioError(path, "write the animated GIF", out->geterror());
      }
    }
    if (!out->close()) return oiioError(path, "write the animated GIF", out->geterror());
    return Status::success();
  });
}

Status writeTextFile(const std::string& path, const std::string& text, bool executable) {
  return writeAtomically(path, [&](const std::string& temporary) {
    std::ofstream file(temporary, std::ios::binary);
    file << text;
    file.close();
    if (!file) return oiioError(path, "write", std::strerror(errno));
    if (executable && ::chmod(temporary.c_str(), 0755) != 0) {
      return oiioError(path, "make executable", std::strerror(errno));
    }
    return Status::success();
  });
}

}  // namespace crackfx::demo
