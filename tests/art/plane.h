// Images of the art tools: float samples, rows bottom to top (y up, as the effect's canonical
// pixels), channels interleaved; RGB is scene-linear.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace crackfx::art {

struct Plane {
  int width = 0, height = 0, channels = 0;
  std::vector<float> samples;

  Plane() = default;
  Plane(int w, int h, int c, float fill = 0.0f)
      : width(w), height(h), channels(c), samples(std::size_t(w) * std::size_t(h) * c, fill) {}

  bool empty() const { return samples.empty(); }
  std::size_t pixelCount() const { return std::size_t(width) * std::size_t(height); }
  float* at(int x, int y) {
    return samples.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * channels;
  }
  const float* at(int x, int y) const {
    return samples.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * channels;
  }
  bool sameSize(const Plane& o) const { return width == o.width && height == o.height; }
};

// Writes `plane` as an EXR (ZIP, half floats): 4 channels as R, G, B, A; 1 channel as Y.
// Returns false with a message naming the file on failure.
bool writeExr(const std::string& path, const Plane& plane, std::string* error);

// Reads the named channels of an EXR into a plane of that many channels, in that order
// (the file's top row becomes the plane's last row). A missing channel, an unreadable file or
// a data window that is not the display window is an error naming the file.
bool readExr(const std::string& path, const std::vector<std::string>& channels, Plane* out,
             std::string* error);

// The channel names of an EXR file, sorted as the file keeps them (empty on failure).
std::vector<std::string> exrChannels(const std::string& path, std::string* error);

}  // namespace crackfx::art
