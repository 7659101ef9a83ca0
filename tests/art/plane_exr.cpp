// EXR files of the art tools, through OpenEXR's own API. Rows are flipped with a negative
// y stride: the file's first row (the top) is the plane's last.
#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <unistd.h>

#include <cstdio>
#include <exception>

#include "plane.h"

namespace crackfx::art {
namespace {

const char* const kRgbaNames[] = {"R", "G", "B", "A"};

// The slice of channel c of an interleaved bottom-first buffer, seen as top-first rows.
template <typename T>
Imf::Slice flippedSlice(Imf::PixelType type, T* data, int width, int height, int channels, int c) {
  const std::size_t xStride = sizeof(T) * std::size_t(channels);
  const std::size_t rowStride = xStride * std::size_t(width);
  char* top = reinterpret_cast<char*>(data + std::size_t(height - 1) * width * channels + c);
  return Imf::Slice(type, top, xStride, -static_cast<std::ptrdiff_t>(rowStride));
}

}  // namespace

bool writeAtomically(const std::string& path,
                     const std::function<bool(const std::string& temp, std::string* error)>& write,
                     std::string* error) {
  const std::string temp = path + ".tmp" + std::to_string(::getpid());
  error->clear();
  if (!write(temp, error)) {
    std::remove(temp.c_str());
    if (error->empty()) *error = "cannot write '" + path + "'";
    return false;
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    *error = "cannot write '" + path + "': the folder refused the file";
    return false;
  }
  return true;
}

bool writeExr(const std::string& path, const Plane& plane, std::string* error) {
  if (plane.channels != 1 && plane.channels != 4) {
    *error = "cannot write '" + path + "': only 1 or 4 channels";
    return false;
  }
  std::vector<Imath::half> halves(plane.samples.begin(), plane.samples.end());
  return writeAtomically(
      path,
      [&](const std::string& temp, std::string* message) {
        try {
          Imf::Header header(plane.width, plane.height);
          header.compression() = Imf::ZIP_COMPRESSION;
          Imf::FrameBuffer frame;
          for (int c = 0; c < plane.channels; ++c) {
            const char* name = plane.channels == 1 ? "Y" : kRgbaNames[c];
            header.channels().insert(name, Imf::Channel(Imf::HALF));
            frame.insert(name, flippedSlice(Imf::HALF, halves.data(), plane.width, plane.height,
                                            plane.channels, c));
          }
          Imf::OutputFile file(temp.c_str(), header, 1);
          file.setFrameBuffer(frame);
          file.writePixels(plane.height);
          return true;
        } catch (const std::exception& e) {
          *message = "cannot write '" + path + "': " + e.what();
          return false;
        }
      },
      error);
}

bool readExr(const std::string& path, const std::vector<std::string>& channels, Plane* out,
             std::string* error) {
  try {
    Imf::InputFile file(path.c_str(), 1);
    const Imf::Header& header = file.header();
    const Imath::Box2i data = header.dataWindow();
    if (data != header.displayWindow()) {
      *error = "'" + path + "': its data window is not its display window; crop it to the frame";
      return false;
    }
    const int w = data.max.x - data.min.x + 1, h = data.max.y - data.min.y + 1;
    Plane plane(w, h, int(channels.size()));
    Imf::FrameBuffer frame;
    for (std::size_t c = 0; c < channels.size(); ++c) {
      if (header.channels().findChannel(channels[c]) == nullptr) {
        *error = "'" + path + "' has no channel '" + channels[c] +
                 "': render it with the outputs that write it (crackfx render --passes)";
        return false;
      }
      Imf::Slice slice =
          flippedSlice(Imf::FLOAT, plane.samples.data(), w, h, plane.channels, int(c));
      // The slice addresses the data window's origin.
      slice.base -= (data.min.x * std::ptrdiff_t(slice.xStride) + data.min.y * slice.yStride);
      frame.insert(channels[c], slice);
    }
    file.setFrameBuffer(frame);
    file.readPixels(data.min.y, data.max.y);
    *out = std::move(plane);
    return true;
  } catch (const std::exception& e) {
    *error = "cannot read '" + path + "': " + e.what();
    return false;
  }
}

std::vector<std::string> exrChannels(const std::string& path, std::string* error) {
  std::vector<std::string> names;
  try {
    Imf::InputFile file(path.c_str(), 1);
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      names.emplace_back(it.name());
    }
  } catch (const std::exception& e) {
    *error = "cannot read '" + path + "': " + e.what();
  }
  return names;
}

}  // namespace crackfx::art
