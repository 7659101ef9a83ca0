#include "io/exr_layers.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <exception>
#include <iterator>
#include <set>

#include "io/exr_file_stream.h"
#include "io/exr_threads.h"

namespace crackfx::io {
namespace {

Status checkChannels(const std::vector<ExrChannel>& channels) {
  if (channels.empty()) return Status::error("no channels to write");
  std::set<std::string> names;
  const Image* first = channels.front().image;
  for (const auto& channel : channels) {
    if (!channel.image || channel.image->empty() ||
        (channel.image->channels != 4 && channel.image->channels != 1)) {
      return Status::error("channel " + channel.name + " has no frame");
    }
    if (channel.image->width != first->width || channel.image->height != first->height) {
      return Status::error("channel " + channel.name + " is not the size of the others");
    }
    if (channel.component < 0 || channel.component >= channel.image->channels ||
        channel.name.empty()) {
      return Status::error("channel '" + channel.name + "' is not one of its image's");
    }
    if (!names.insert(channel.name).second) {
      return Status::error("channel " + channel.name + " is given twice");
    }
  }
  return Status::success();
}

// In ExrCompression's order.
constexpr Imf::Compression kOpenExrCompressions[] = {
    Imf::NO_COMPRESSION,  Imf::RLE_COMPRESSION,  Imf::ZIPS_COMPRESSION, Imf::ZIP_COMPRESSION,
    Imf::PIZ_COMPRESSION, Imf::DWAA_COMPRESSION, Imf::DWAB_COMPRESSION};
static_assert(std::size(kOpenExrCompressions) == std::size_t(ExrCompression::Dwab) + 1,
              "one OpenEXR compression per ExrCompression");

// Rows per call to OpenEXR: a few of its blocks (16 lines for ZIP, 32 for PIZ), compressed on its
// worker threads.
constexpr int kStripRows = 64;

// The frame's rows through OpenEXR into `stream`: failures come out as exceptions, except those
// of the line offset table, written when `file` is destroyed (the stream keeps them). Float
// channels are written straight from their images; half channels go through a strip of rows
// converted here (round to nearest even, as OpenImageIO converts), since OpenEXR's writer does
// not convert sample types. Rows are bottom to top in the images, top first in the file.
void writePixels(ExrFileStream& stream, const Imf::Header& header,
                 const std::vector<ExrChannel>& channels,
                 const std::vector<const ExrChannel*>& halves) {
  const Image& first = *channels.front().image;
  const int width = first.width, height = first.height;
  Imf::OutputFile file(stream, header);

  const std::ptrdiff_t halfPixel =
      std::ptrdiff_t(halves.size()) * std::ptrdiff_t(sizeof(Imath::half));
  const std::ptrdiff_t halfRow = halfPixel * width;
  std::vector<Imath::half> strip(std::size_t(halves.size()) * std::size_t(width) * kStripRows);
  for (int y0 = 0; y0 < height; y0 += kStripRows) {
    const int rows = std::min(kStripRows, height - y0);
    // Slices address file row y as base + y * yStride: the strip holds rows y0 ... y0 + rows.
    char* stripBase = reinterpret_cast<char*>(strip.data()) - std::ptrdiff_t(y0) * halfRow;
    for (int r = 0; r < rows; ++r) {
      Imath::half* out = strip.data() + std::size_t(r) * std::size_t(width) * halves.size();
      for (std::size_t h = 0; h < halves.size(); ++h) {
        const Image& image = *halves[h]->image;
        const float* in = image.row(height - 1 - (y0 + r)) + halves[h]->component;
        const std::size_t step = std::size_t(image.channels);
        for (int x = 0; x < width; ++x) {
          out[std::size_t(x) * halves.size() + h] = Imath::half(in[step * std::size_t(x)]);
        }
      }
    }
    Imf::FrameBuffer frameBuffer;
    std::size_t h = 0;
    for (const auto& channel : channels) {
      if (channel.floatPixels) {
        const Image& image = *channel.image;
        const char* top = reinterpret_cast<const char*>(image.row(height - 1) + channel.component);
        const std::ptrdiff_t pixel = image.channels * std::ptrdiff_t(sizeof(float));
        frameBuffer.insert(channel.name, Imf::Slice(Imf::FLOAT, const_cast<char*>(top),
                                                    std::size_t(pixel), -pixel * width));
      } else {
        frameBuffer.insert(channel.name, Imf::Slice(Imf::HALF, stripBase + h * sizeof(Imath::half),
                                                    std::size_t(halfPixel), std::size_t(halfRow)));
        ++h;
      }
    }
    file.setFrameBuffer(frameBuffer);
    file.writePixels(rows);
  }
}

// The header, then the rows into a stream that reports every failure, closed and checked.
Status writeTo(const std::string& temp, const std::vector<ExrChannel>& channels,
               const ExrWriteOptions& options) {
  const Image& first = *channels.front().image;
  const int width = first.width, height = first.height;
  Imf::Header header(width, height, float(options.pixelAspectRatio));
  header.compression() = kOpenExrCompressions[int(options.compression)];
  for (const auto& [name, value] : options.attributes) {
    header.insert(name, Imf::StringAttribute(value));
  }
  if (options.frame) header.insert("crackfx:frame", Imf::IntAttribute(*options.frame));
  std::vector<const ExrChannel*> halves;
  for (const auto& channel : channels) {
    header.channels().insert(channel.name,
                             Imf::Channel(channel.floatPixels ? Imf::FLOAT : Imf::HALF));
    if (!channel.floatPixels) halves.push_back(&channel);
  }
  useEveryCoreForExr();
  ExrFileStream stream(temp);
  writePixels(stream, header, channels, halves);
  return stream.close();
}

}  // namespace

Status writeChannelsExrAtomic(const std::string& path, const std::vector<ExrChannel>& channels,
                              const ExrWriteOptions& options) {
  Status status = checkChannels(channels);
  if (!status.ok()) return Status::error("cannot write '" + path + "': " + status.message());
  return writeFileAtomically(path, [&](const std::string& temp) {
    try {
      return writeTo(temp, channels, options);
    } catch (const std::exception& e) {
      return Status::error(e.what());
    }
  });
}

}  // namespace crackfx::io
