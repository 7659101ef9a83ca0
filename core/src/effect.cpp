#include "crackfx/effect.h"

#include <algorithm>
#include <cstring>

namespace crackfx {

EffectParams defaultEffectParams(int frameWidth, int frameHeight) {
  EffectParams p;
  ImpactPoint impact;
  impact.enabled = true;
  impact.position = {0.5 * frameWidth, 0.6 * frameHeight};
  p.impacts.push_back(impact);
  p.camera.horizonY = 0.6 * frameHeight;
  return p;
}

Status validate(const EffectParams& params) {
  if (params.impacts.size() > std::size_t(kMaxImpacts)) {
    return Status::error("at most 4 impact points are supported");
  }
  return Status::success();
}

Status renderFrame(const EffectInputs& inputs, const EffectParams& params,
                   const FrameRequest& request, const ImageView& out, Diagnostics* diagnostics) {
  if (inputs.source == nullptr || inputs.source->empty()) {
    return Status::error("Source: no image; connect the plate to the Source input");
  }
  if (Status s = validate(params); !s) return s;
  const Image& src = *inputs.source;
  const PixelRect window = request.window.intersect(out.bounds);
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) {
      float* dst = out.at(x, y);
      if (x < 0 || y < 0 || x >= src.width || y >= src.height) {
        std::fill(dst, dst + 4, 0.0f);
      } else {
        std::memcpy(dst, src.at(x, y), 4 * sizeof(float));
      }
    }
  }
  return Status::success();
}

void purgeCaches() {}

}  // namespace crackfx
