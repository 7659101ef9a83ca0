#include "io/exr_layers.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <exception>
#include <set>

#include "io/exr_threads.h"

namespace crackfx::io {
namespace {

// One channel's samples in file order (top row first), in the type the file stores.
struct ChannelData {
  std::vector<float> floats;
  std::vector<Imath::half> halves;
};

ChannelData samplesOf(const ExrChannel& channel) {
  const Image& image = *channel.image;
  std::size_t count = std::size_t(image.width) * std::size_t(image.height);
  ChannelData data;
  if (channel.floatPixels) {
    data.floats.resize(count);
  } else {
    data.halves.resize(count);
  }
  std::size_t i = 0;
  for (int fileRow = 0; fileRow < image.height; ++fileRow) {
    const float* row = image.row(image.height - 1 - fileRow);
    for (int x = 0; x < image.width; ++x, ++i) {
      float v = row[std::size_t(x) * 4 + std::size_t(channel.component)];
      if (channel.floatPixels) {
        data.floats[i] = v;
      } else {
        data.halves[i] = Imath::half(v);  // round to nearest even, as OpenImageIO converts
      }
    }
  }
  return data;
}

Status checkChannels(const std::vector<ExrChannel>& channels) {
  if (channels.empty()) return Status::error("no channels to write");
  std::set<std::string> names;
  const Image* first = channels.front().image;
  for (const auto& channel : channels) {
    if (!channel.image || channel.image->channels != 4 || channel.image->empty()) {
      return Status::error("channel " + channel.name + " has no frame");
    }
    if (channel.image->width != first->width || channel.image->height != first->height) {
      return Status::error("channel " + channel.name + " is not the size of the others");
    }
    if (channel.component < 0 || channel.component > 3 || channel.name.empty()) {
      return Status::error("channel '" + channel.name + "' is not one of an RGBA image's");
    }
    if (!names.insert(channel.name).second) {
      return Status::error("channel " + channel.name + " is given twice");
    }
  }
  return Status::success();
}

Status writeTo(const std::string& temp, const std::vector<ExrChannel>& channels,
               const ExrWriteOptions& options) {
  const Image& first = *channels.front().image;
  Imf::Header header(first.width, first.height, float(options.pixelAspectRatio));
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const auto& [name, value] : options.attributes) {
    header.insert(name, Imf::StringAttribute(value));
  }
  header.insert("crackfx:frame", Imf::IntAttribute(options.frame));

  std::vector<ChannelData> data;
  data.reserve(channels.size());
  Imf::FrameBuffer frameBuffer;
  for (const auto& channel : channels) {
    Imf::PixelType type = channel.floatPixels ? Imf::FLOAT : Imf::HALF;
    header.channels().insert(channel.name, Imf::Channel(type));
    data.push_back(samplesOf(channel));
    ChannelData& d = data.back();
    char* base = channel.floatPixels ? reinterpret_cast<char*>(d.floats.data())
                                     : reinterpret_cast<char*>(d.halves.data());
    std::size_t sample = channel.floatPixels ? sizeof(float) : sizeof(Imath::half);
    frameBuffer.insert(channel.name,
                       Imf::Slice(type, base, sample, sample * std::size_t(first.width)));
  }
  useEveryCoreForExr();
  Imf::OutputFile file(temp.c_str(), header);
  file.setFrameBuffer(frameBuffer);
  file.writePixels(first.height);
  return Status::success();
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
