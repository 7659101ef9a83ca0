#include "render/render_shade.h"

#include <algorithm>
#include <cmath>

namespace crackfx::render {

Vec3 towardLight(const LightParams& light) {
  constexpr double kRadians = 3.14159265358979323846 / 180.0;
  const double az = light.azimuthDegrees * kRadians;
  const double el = light.elevationDegrees * kRadians;
  return normalize({std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)});
}

double bandFactor(double cosine, const LightParams& light) {
  if (light.bands <= 1) return 1.0;
  const int top = light.bands - 1;
  const int band = std::clamp(int(std::floor(std::max(cosine, 0.0) * light.bands)), 0, top);
  return 1.0 - light.bandContrast * double(top - band) / double(top);
}

namespace {

const float* texel(const Image& image, int i, int j) {
  static const float kClear[4] = {0, 0, 0, 0};
  if (i < 0 || j < 0 || i >= image.width || j >= image.height) return kClear;
  return image.at(i, j);
}

}  // namespace

void sampleBilinear(const Image& image, double u, double v, float rgba[4]) {
  const double x = u - 0.5, y = v - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  if (!(std::fabs(fx) < 1e9 && std::fabs(fy) < 1e9)) {  // far outside, or not a number
    std::fill(rgba, rgba + 4, 0.0f);
    return;
  }
  const int i = int(fx), j = int(fy);
  const float wx = float(x - fx), wy = float(y - fy);
  const float* p00 = texel(image, i, j);
  const float* p10 = texel(image, i + 1, j);
  const float* p01 = texel(image, i, j + 1);
  const float* p11 = texel(image, i + 1, j + 1);
  for (int c = 0; c < 4; ++c) {
    const float bottom = p00[c] + (p10[c] - p00[c]) * wx;
    const float top = p01[c] + (p11[c] - p01[c]) * wx;
    rgba[c] = bottom + (top - bottom) * wy;
  }
}

}  // namespace crackfx::render
