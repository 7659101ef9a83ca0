#include "job/proxy.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "io/oiio_module.h"

namespace crackfx::job {

namespace {

// Input pixels under `proxyPixels` pixels at `scale`: at least the image's own.
int footprint(int proxyPixels, double scale, int fullPixels) {
  return std::max(fullPixels, int(std::ceil(proxyPixels / scale - 1e-9)));
}

// `full` in the bottom-left corner of a `width` x `height` image, its last row and column
// repeated beyond it (rows bottom first, as Image has them: the padding is above and right of
// the picture), so that a proxy's partly covered last pixels show the picture's edge.
Image padded(const Image& full, int width, int height) {
  Image out(width, height, full.channels, 0.0f);
  const std::size_t pixelFloats = std::size_t(full.channels);
  for (int y = 0; y < height; ++y) {
    const int fromY = std::min(y, full.height - 1);
    for (int x = 0; x < width; ++x) {
      std::copy_n(full.at(std::min(x, full.width - 1), fromY), pixelFloats, out.at(x, y));
    }
  }
  return out;
}

}  // namespace

Status resizeForProxy(const Image& full, double scale, int width, int height, Image* out) {
  std::string error;
  const io::OiioApi* api = io::oiioApi(&error);
  if (api == nullptr) return Status::error("cannot resize the inputs for the proxy: " + error);
  const int sourceWidth = footprint(width, scale, full.width);
  const int sourceHeight = footprint(height, scale, full.height);
  Image source;
  const Image* from = &full;
  if (sourceWidth != full.width || sourceHeight != full.height) {
    source = padded(full, sourceWidth, sourceHeight);
    from = &source;
  }
  Image small(width, height, full.channels);
  if (!api->resize(from->data(), from->width, from->height, from->channels, small.pixels.data(),
                   width, height, &error)) {
    return Status::error("OpenImageIO could not resize an input to " + std::to_string(width) + "x" +
                         std::to_string(height) + " for the proxy: " + error);
  }
  *out = std::move(small);
  return Status::success();
}

Status parseRenderScale(const std::string& text, double* scale) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value) || value <= 0.0 || value > 1.0) {
    return Status::error("--render-scale '" + text +
                         "' must be a number above 0 and at most 1, e.g. 0.5 for a half-size "
                         "proxy (1: full size)");
  }
  *scale = value;
  return Status::success();
}

}  // namespace crackfx::job
