// The effect's one entry point: validate, fetch the cached scene, compute the frame's crack state
// and hand over to the phase or view that draws it.
#include "crackfx/effect.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <string>

#include "fracture_phase.h"
#include "scene.h"
#include "views.h"

namespace crackfx {
namespace {

Status finite(double v, const char* name) {
  if (std::isfinite(v)) return Status::success();
  return Status::error(std::string(name) + " is not a number: set it to a value");
}

// "Cell Count is 0: ..." becomes "Front Cell Count is 0: ...", matching the parameter labels.
Status forLayer(Status s, int layer) {
  if (s) return s;
  return Status::error(std::string(layer == kFrontLayer ? "Front " : "Back ") + s.message());
}

Status validateImpacts(const std::vector<ImpactPoint>& impacts) {
  if (impacts.size() > std::size_t(kMaxImpacts)) {
    return Status::error("at most " + std::to_string(kMaxImpacts) + " impact points are supported");
  }
  bool any = false;
  for (std::size_t i = 0; i < impacts.size(); ++i) {
    if (!impacts[i].enabled) continue;
    any = true;
    const std::string name = "Impact " + std::to_string(i + 1);
    const Vec2 p = impacts[i].position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      return Status::error(name + " Position is not a number: place the impact on the object");
    }
    if (Status s = finite(impacts[i].startTime, (name + " Start Time").c_str()); !s) return s;
  }
  if (!any) return Status::error("no impact point is enabled: enable at least one impact point");
  return Status::success();
}

void copyPlate(const Image& plate, const PixelRect& window, const ImageView& out) {
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) {
      float* dst = out.at(x, y);
      if (x < 0 || y < 0 || x >= plate.width || y >= plate.height) {
        std::fill(dst, dst + 4, 0.0f);
      } else {
        std::memcpy(dst, plate.at(x, y), 4 * sizeof(float));
      }
    }
  }
}

Status checkSource(const EffectInputs& inputs) {
  if (inputs.source == nullptr || inputs.source->empty()) {
    return Status::error("Source has no image: connect the plate to the Source input");
  }
  if (inputs.source->channels != 4) {
    return Status::error("Source has " + std::to_string(inputs.source->channels) +
                         " channels: give the effect an RGBA plate");
  }
  if (!(inputs.renderScale > 0) || !std::isfinite(inputs.renderScale)) {
    return Status::error("the host asked for a render scale that is not a positive number");
  }
  return Status::success();
}

Status groundView(const scene::Scene& sc, const EffectParams& p, const Image& plate,
                  const PixelRect& window, const ImageView& out) {
  Camera camera;
  if (Status s = buildCamera(p.camera, sc.frameWidth, sc.frameHeight, sc.objectBounds, camera);
      !s) {
    return s;
  }
  drawGroundView(camera, plate, sc.scale, window, out);
  return Status::success();
}

Status render(const EffectInputs& inputs, const EffectParams& params, const FrameRequest& request,
              const ImageView& out, Diagnostics* diagnostics) {
  if (Status s = checkSource(inputs); !s) return s;
  if (Status s = validate(params); !s) return s;
  if (Status s = finite(request.time, "the frame time"); !s) return s;
  if (out.data == nullptr || out.channels != 4) {
    return Status::error("the output image is missing or not RGBA");
  }
  const int threads = std::max(1, request.threads);
  const PixelRect window = request.window.intersect(out.bounds);
  std::shared_ptr<const scene::Scene> sc;
  if (Status s = scene::acquireScene(inputs, params, threads, sc); !s) return s;
  scene::Cracks cracks;
  if (Status s = scene::computeCracks(*sc, params, cracks, diagnostics); !s) return s;
  const Image& plate = *inputs.source;
  const double t = request.time;
  const views::ViewInputs view{sc.get(), &cracks, &params, &plate, t};
  switch (params.view) {
    case ViewMode::Cells:
      views::renderCells(view, window, threads, out);
      break;
    case ViewMode::CrackGraph:
      views::renderCrackGraph(view, window, threads, out);
      break;
    case ViewMode::Mattes:
      views::renderMattes(view, window, threads, out);
      break;
    case ViewMode::Ground:
      return groundView(*sc, params, plate, window, out);
    case ViewMode::Final: {
      // Before the first crack the frame is the plate, bit for bit; while nothing has been
      // released it is the 2D crack frame; from the first release on, the 3D fracture.
      if (t < cracks.start) {
        copyPlate(plate, window, out);
        break;
      }
      bool fractured = false;
      if (Status s = fracture::renderFinal(*sc, cracks, inputs, params, t, window, threads, out,
                                           diagnostics, &fractured);
          !s) {
        return s;
      }
      if (!fractured) {
        scene::renderCrackFrame(*sc, cracks, params.style, plate, t, window, threads, out);
      }
      break;
    }
  }
  return Status::success();
}

}  // namespace

EffectParams defaultEffectParams(int frameWidth, int frameHeight) {
  EffectParams p;
  // Lengths are tuned on a 1080-line frame and follow the frame height.
  const double k = frameHeight > 0 ? frameHeight / 1080.0 : 1.0;
  p.contours = defaultContourParams();
  for (int l = 0; l < kLayerCount; ++l) {
    p.sites[l] = defaultSiteParams();
    p.sites[l].falloff = 150.0 * k;
  }
  p.sites[kBackLayer].count = 30;
  ImpactPoint impact;
  impact.enabled = true;
  impact.position = {0.5 * frameWidth, 0.55 * frameHeight};
  impact.startTime = 1.0 / 48;  // half a frame at 24 fps: frame 0 is the untouched plate
  p.impacts.push_back(impact);
  // A 1080p object of ~800 pixels cracks through in ~0.35 s, the back half by ~0.8 s.
  p.timing = defaultCrackTimingParams();
  p.timing.initialLength = 20.0 * k;
  p.timing.speed = 2400.0 * k;
  p.timing.backDelay = 0.08;
  p.style = defaultCrackStyle();
  // Bold cartoon ink (paper Figs. 5-6): a clear line at once, twice as thick when old.
  p.style.width0 = 2.5 * k;
  p.style.widthSpeed = 10.0 * k;
  p.style.widthMax = 6.0 * k;
  p.style.zigAmplitude = 2.5 * k;
  p.style.zigWavelength = 18.0 * k;
  p.style.tipTaper = 14.0 * k;
  p.camera = defaultCameraParams();
  p.camera.horizonY = 0.6 * frameHeight;
  p.fragments = defaultFragmentParams();
  p.release = defaultReleaseParams();
  p.sim = defaultSimParams();
  p.render = defaultRenderSettings();
  return p;
}

Status validate(const EffectParams& p) {
  if (Status s = validate(p.contours); !s) return s;
  for (int l = 0; l < kLayerCount; ++l) {
    if (Status s = forLayer(validate(p.sites[l]), l); !s) return s;
  }
  if (Status s = validateImpacts(p.impacts); !s) return s;
  if (Status s = validate(p.timing); !s) return s;
  if (Status s = validate(p.style); !s) return s;
  if (Status s = validate(p.camera); !s) return s;
  if (Status s = validate(p.fragments); !s) return s;
  if (Status s = validate(p.release); !s) return s;
  if (Status s = validate(p.sim); !s) return s;
  if (Status s = validate(p.render); !s) return s;
  return Status::success();
}

Status renderFrame(const EffectInputs& inputs, const EffectParams& params,
                   const FrameRequest& request, const ImageView& out, Diagnostics* diagnostics) {
  // No exception may cross into the OFX plugin: anything thrown becomes an error message.
  try {
    return render(inputs, params, request, out, diagnostics);
  } catch (const std::bad_alloc&) {
    return Status::error("out of memory while rendering: lower the resolution or Cell Count");
  } catch (const std::exception& e) {
    return Status::error(std::string("internal error while rendering: ") + e.what());
  }
}

void purgeCaches() {
  fracture::purge();
  purgeSimulationCache();
  scene::purge();
}

}  // namespace crackfx
