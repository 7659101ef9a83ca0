#include "io/exr_layers.h"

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
#include "io/exr_repeat.h"
#include "io/exr_threads.h"
#include "io/half_convert.h"

namespace crackfx::io {
namespace {

// The size of a channel's frame; false when it has none.
bool channelSize(const ExrChannel& channel, int* width, int* height) {
  if (channel.half != nullptr) {
    const HalfSamples& h = *channel.half;
    *width = h.width;
    *height = h.height;
    return h.width > 0 && h.height > 0 && !channel.floatPixels &&
           h.bits.size() == std::size_t(h.width) * std::size_t(h.height);
  }
  if (!channel.image || channel.image->empty() ||
      (channel.image->channels != 4 && channel.image->channels != 1)) {
    return false;
  }
  *width = channel.image->width;
  *height = channel.image->height;
  return true;
}

Status checkChannels(const std::vector<ExrChannel>& channels) {
  if (channels.empty()) return Status::error("no channels to write");
  std::set<std::string> names;
  int width = 0, height = 0;
  for (const auto& channel : channels) {
    int w = 0, h = 0;
    if (!channelSize(channel, &w, &h)) {
      return Status::error("channel " + channel.name + " has no frame");
    }
    if (&channel == &channels.front()) width = w, height = h;
    if (w != width || h != height) {
      return Status::error("channel " + channel.name + " is not the size of the others");
    }
    if (channel.name.empty() ||
        (channel.half == nullptr &&
         (channel.component < 0 || channel.component >= channel.image->channels))) {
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

// Row `imageRow` of the half channels, pixel by pixel in the order of `halves`: an image's row
// is converted whole, then its channels are picked from it. True when a sample of a row
// converted was over the half range (maybe one of a component not written as half).
bool convertHalfRow(const std::vector<const ExrChannel*>& halves, int imageRow, int width,
                    std::vector<std::uint16_t>& scratch, std::uint16_t* out) {
  const std::size_t n = halves.size();
  const Image* converted = nullptr;
  bool clamped = false;
  for (std::size_t h = 0; h < n; ++h) {
    const Image& image = *halves[h]->image;
    const std::size_t step = std::size_t(image.channels);
    if (&image != converted) {
      scratch.resize(std::size_t(width) * step);
      clamped = floatsToHalves(image.row(imageRow), scratch.size(), scratch.data()) || clamped;
      converted = &image;
    }
    const std::uint16_t* in = scratch.data() + halves[h]->component;
    for (int x = 0; x < width; ++x) out[std::size_t(x) * n + h] = in[step * std::size_t(x)];
  }
  return clamped;
}

// The frame's rows through OpenEXR into `file`: failures come out as exceptions, except those
// of the line offset table, written when `file` is destroyed (its stream keeps them). Float
// channels are written straight from their images; half channels go through a strip of rows
// converted here (round to nearest even, as OpenImageIO converts), since OpenEXR's writer does
// not convert sample types. Rows are bottom to top in the images, top first in the file. True
// when a sample rounded to half was over the half range (convertHalfRow).
bool writePixels(Imf::OutputFile& file, const Imf::Header& header,
                 const std::vector<ExrChannel>& channels,
                 const std::vector<const ExrChannel*>& halves) {
  bool clamped = false;
  const Imath::Box2i& box = header.dataWindow();
  const int width = box.max.x - box.min.x + 1, height = box.max.y - box.min.y + 1;

  const std::ptrdiff_t halfPixel =
      std::ptrdiff_t(halves.size()) * std::ptrdiff_t(sizeof(std::uint16_t));
  const std::ptrdiff_t halfRow = halfPixel * width;
  std::vector<std::uint16_t> strip(std::size_t(halves.size()) * std::size_t(width) * kStripRows);
  std::vector<std::uint16_t> scratch;
  for (int y0 = 0; y0 < height; y0 += kStripRows) {
    const int rows = std::min(kStripRows, height - y0);
    // Slices address file row y as base + y * yStride: the strip holds rows y0 ... y0 + rows.
    char* stripBase = reinterpret_cast<char*>(strip.data()) - std::ptrdiff_t(y0) * halfRow;
    for (int r = 0; r < rows; ++r) {
      std::uint16_t* out = strip.data() + std::size_t(r) * std::size_t(width) * halves.size();
      clamped = convertHalfRow(halves, height - 1 - (y0 + r), width, scratch, out) || clamped;
    }
    Imf::FrameBuffer frameBuffer;
    std::size_t h = 0;
    for (const auto& channel : channels) {
      if (channel.half != nullptr) {
        const std::uint16_t* top = channel.half->bits.data() + std::size_t(height - 1) * width;
        const std::ptrdiff_t pixel = sizeof(std::uint16_t);
        frameBuffer.insert(
            channel.name,
            Imf::Slice(Imf::HALF, reinterpret_cast<char*>(const_cast<std::uint16_t*>(top)),
                       std::size_t(pixel), -pixel * width));
      } else if (channel.floatPixels) {
        const Image& image = *channel.image;
        const char* top = reinterpret_cast<const char*>(image.row(height - 1) + channel.component);
        const std::ptrdiff_t pixel = image.channels * std::ptrdiff_t(sizeof(float));
        frameBuffer.insert(channel.name, Imf::Slice(Imf::FLOAT, const_cast<char*>(top),
                                                    std::size_t(pixel), -pixel * width));
      } else {
        frameBuffer.insert(channel.name,
                           Imf::Slice(Imf::HALF, stripBase + h * sizeof(std::uint16_t),
                                      std::size_t(halfPixel), std::size_t(halfRow)));
        ++h;
      }
    }
    file.setFrameBuffer(frameBuffer);
    file.writePixels(rows);
  }
  return clamped;
}

// The header, then the rows into a stream that reports every failure, closed and checked.
Status writeTo(const std::string& temp, const std::vector<ExrChannel>& channels,
               const ExrWriteOptions& options) {
  int width = 0, height = 0;
  channelSize(channels.front(), &width, &height);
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
    if (!channel.floatPixels && channel.half == nullptr) halves.push_back(&channel);
  }
  useEveryCoreForExr();
  ExrRepeats* repeats = options.repeats.get();
  if (repeats != nullptr && chunkedZip(options.compression)) {
    ExrFileStream stream(temp);
    const bool clamped = repeats->writeZipFile(stream, header, channels);
    if (options.overHalfRange != nullptr) *options.overHalfRange = clamped;
    return stream.close();
  }
  const std::uint64_t key =
      repeats != nullptr ? exrPixelsKey(channels, width, height, options.compression) : 0;
  std::vector<char> written;
  ExrFileStream stream(temp, repeats != nullptr ? &written : nullptr);
  {
    Imf::OutputFile file(stream, header);
    if (repeats == nullptr || !repeats->copyPixels(key, file)) {
      const bool clamped = writePixels(file, header, channels, halves);
      if (options.overHalfRange != nullptr) *options.overHalfRange = clamped;
    }
  }
  Status status = stream.close();
  if (status.ok() && repeats != nullptr) repeats->keep(key, std::move(written));
  return status;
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
