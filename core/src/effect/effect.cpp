// The effect's one entry point: validate, fetch the cached scene, compute the frame's crack state
// and hand over to the phase or view that draws it.
#include "crackfx/effect.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <string>

#include "common/number_text.h"
#include "crackfx/key.h"
#include "crackfx/profile.h"
#include "effect/fracture_model.h"
#include "effect/fracture_phase.h"
#include "effect/inverted_matte.h"
#include "effect/plate_horizon.h"
#include "effect/see_through.h"
#include "effect/small_pieces.h"
#include "effect/swapped_halves.h"
#include "scene/scene.h"
#include "views/views.h"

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

// Front or Back Sides set to Texture needs the SideTexture input, and that input must be an
// RGBA image of the plate's size with numbers in it.
Status checkSideTexture(const EffectInputs& inputs, const EffectParams& p) {
  const Image* texture = inputs.sideTexture;
  for (int l = 0; l < kLayerCount; ++l) {
    if (p.fragments.sides[l].tone != SideTone::Texture || texture != nullptr) continue;
    const std::string half = l == kFrontLayer ? "Front Sides" : "Back Sides";
    return Status::error(half + " is Texture but the SideTexture input is not connected: " +
                         "connect the sides' texture or set " + half + " to Auto or Colour");
  }
  if (texture == nullptr) return Status::success();
  const Image& plate = *inputs.source;
  if (texture->width != plate.width || texture->height != plate.height) {
    return Status::error("SideTexture is " + std::to_string(texture->width) + "x" +
                         std::to_string(texture->height) + " but Source is " +
                         std::to_string(plate.width) + "x" + std::to_string(plate.height) +
                         ": reformat SideTexture to the plate");
  }
  if (texture->channels != 4) {
    return Status::error("SideTexture has " + std::to_string(texture->channels) +
                         " channels: connect an RGBA image");
  }
  const auto isFinite = [](float v) { return std::isfinite(v); };
  if (!std::all_of(texture->data(), texture->data() + texture->sampleCount(), isFinite)) {
    return Status::error("SideTexture has NaN or infinite values: clamp or fix it upstream");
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

// Everything one frame is drawn from.
struct FrameContext {
  const scene::Scene* scene = nullptr;
  const scene::Cracks* cracks = nullptr;
  const EffectInputs* inputs = nullptr;
  const EffectParams* params = nullptr;
  double t = 0;
  PixelRect window;
  int threads = 1;
};

void fillWindow(const PixelRect& window, const ImageView& out, const float value[4]) {
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) std::copy(value, value + 4, out.at(x, y));
  }
}

// The painted shadow matte in every channel (0 without a ShadowMatte or outside it).
void copyPaintedShadow(const Image& matte, const PixelRect& window, const ImageView& out) {
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) {
      const bool inside = x >= 0 && y >= 0 && x < matte.width && y < matte.height;
      const float v = inside ? matte.at(x, y)[0] : 0.0f;
      std::fill(out.at(x, y), out.at(x, y) + 4, v);
    }
  }
}

// The crack phase (everything before the first release): 2D, except the geometric outputs,
// which come from the intact object so that they continue into the fracture phase.
Status crackPhase(const FrameContext& f, const FrameOutputs& o) {
  const scene::Scene& sc = *f.scene;
  const EffectParams& p = *f.params;
  const Image& plate = *f.inputs->source;
  const ImageView& beauty = o[OutputPass::Beauty];
  // Before the first crack Beauty is the plate, bit for bit.
  const bool plateOnly = f.t < f.cracks->start;
  if (beauty.data != nullptr && plateOnly) copyPlate(plate, f.window, beauty);
  if ((beauty.data != nullptr && !plateOnly) || o[OutputPass::CrackMatte].data != nullptr) {
    scene::renderCrackFrame(sc, *f.cracks, p.drawing, plate, f.t, f.window, f.threads,
                            plateOnly ? ImageView() : beauty, o[OutputPass::CrackMatte]);
  }
  if (o[OutputPass::Fragments].data != nullptr) {
    std::shared_ptr<const Layers> textures;
    if (Status s = scene::acquireTextures(sc, *f.inputs, f.threads, textures); !s) return s;
    scene::renderLayerStack(sc, *f.cracks, *textures, p.drawing, f.t, f.window, f.threads,
                            o[OutputPass::Fragments]);
  }
  if (o[OutputPass::Shadow].data != nullptr) {
    copyPaintedShadow(sc.layers->shadowMatte, f.window, o[OutputPass::Shadow]);
  }
  if (o[OutputPass::Motion].data != nullptr) {
    const float still[4] = {0, 0, 0, 1};
    fillWindow(f.window, o[OutputPass::Motion], still);
  }
  return fracture::renderRestGeometry(sc, *f.inputs, p, f.window, f.threads, o);
}

Status finalFrame(const FrameContext& f, const FrameRequest& request, const FrameOutputs& o,
                  Diagnostics* diagnostics) {
  bool fractured = false;
  const fracture::FrameTime time{f.t,
                                 request.frameDuration,
                                 request.simulationStore,
                                 request.sequenceEnd,
                                 request.sequence,
                                 request.cancelled};
  if (Status s = fracture::renderFinal(*f.scene, *f.cracks, *f.inputs, *f.params, time, f.window,
                                       f.threads, o, diagnostics, &fractured);
      !s) {
    return s;
  }
  return fractured ? Status::success() : crackPhase(f, o);
}

// The views other than Final are one image: drawn into the first view given, copied to the rest.
Status artView(const FrameContext& f, const FrameOutputs& o) {
  const ImageView* first = nullptr;
  for (const ImageView& v : o.pass) {
    if (v.data != nullptr && first == nullptr) first = &v;
  }
  if (first == nullptr) return Status::success();
  const views::ViewInputs view{f.scene, f.cracks, f.params, f.inputs->source, f.t};
  switch (f.params->view) {
    case ViewMode::Cells:
      views::renderCells(view, f.window, f.threads, *first);
      break;
    case ViewMode::CrackGraph:
      views::renderCrackGraph(view, f.window, f.threads, *first);
      break;
    case ViewMode::Mattes:
      views::renderMattes(view, f.window, f.threads, *first);
      break;
    case ViewMode::Ground:
      if (Status s = groundView(*f.scene, *f.params, *f.inputs->source, f.window, *first); !s) {
        return s;
      }
      break;
    case ViewMode::Final:
      break;
  }
  for (const ImageView& v : o.pass) {
    if (v.data == nullptr || &v == first) continue;
    for (int y = f.window.y1; y < f.window.y2; ++y) {
      for (int x = f.window.x1; x < f.window.x2; ++x) {
        std::memcpy(v.at(x, y), first->at(x, y), 4 * sizeof(float));
      }
    }
  }
  return Status::success();
}

Status checkRequest(const FrameRequest& request) {
  if (Status s = finite(request.time, "the frame time"); !s) return s;
  if (!(request.frameDuration > 0) || !std::isfinite(request.frameDuration)) {
    return Status::error(
        "the frame duration is not a positive number of seconds: the host's frame rate must be "
        "above 0");
  }
  return Status::success();
}

Status checkOutputs(const FrameOutputs& o, const PixelRect& window) {
  for (int i = 0; i < kOutputPassCount; ++i) {
    const ImageView& v = o.pass[i];
    if (v.data == nullptr) continue;
    if (v.channels != 4) {
      return Status::error(std::string("the ") + outputPassName(OutputPass(i)) +
                           " output image is not RGBA");
    }
    if (!(v.bounds.intersect(window) == window)) {
      return Status::error(std::string("the ") + outputPassName(OutputPass(i)) +
                           " output image does not cover the render window");
    }
  }
  return Status::success();
}

Status render(const EffectInputs& inputs, const EffectParams& params, const FrameRequest& request,
              const FrameOutputs& outputs, Diagnostics* diagnostics) {
  if (Status s = checkSource(inputs); !s) return s;
  if (Status s = validate(params); !s) return s;
  if (Status s = checkSideTexture(inputs, params); !s) return s;
  if (Status s = checkRequest(request); !s) return s;
  const int threads = std::max(1, request.threads);
  PixelRect window = request.window;
  for (const ImageView& v : outputs.pass) {
    if (v.data != nullptr) window = window.intersect(v.bounds);
  }
  if (Status s = checkOutputs(outputs, window); !s) return s;
  std::shared_ptr<const scene::Scene> sc;
  if (Status s = scene::acquireScene(inputs, params, threads, sc); !s) return s;
  if (isCancelled(request.cancelled)) return cancelledStatus();
  // The Filter context's front matte is the plate's own alpha.
  warnInvertedMattes(*sc, diagnostics,
                     inputs.frontMatte == inputs.source ? "Source's alpha" : "FrontMatte");
  warnSeeThroughMattes(*sc, diagnostics,
                       inputs.frontMatte == inputs.source ? "Source's alpha" : "FrontMatte");
  warnSwappedHalves(*sc, diagnostics);
  warnSmallPieces(*sc, params, diagnostics);
  std::shared_ptr<const scene::Cracks> cracks;
  {
    const profile::Scope timer("crack timing");
    if (Status s = scene::acquireCracks(*sc, params, cracks, diagnostics); !s) return s;
  }
  const EffectParams set = ground::withPlateHorizon(*sc, inputs, params, threads, diagnostics);
  if (isCancelled(request.cancelled)) return cancelledStatus();
  const FrameContext frame{sc.get(), cracks.get(), &inputs, &set, request.time, window, threads};
  if (params.view != ViewMode::Final) return artView(frame, outputs);
  return finalFrame(frame, request, outputs, diagnostics);
}

}  // namespace

EffectParams defaultEffectParams(int frameWidth, int frameHeight) {
  EffectParams p;
  // Lengths are tuned on a 1080-line frame and follow the frame height (the plug-in's rule:
  // lengths are given in pixels at 1080 lines).
  const double k = frameHeight > 0 ? frameHeight / 1080.0 : 1.0;
  p.contours = defaultContourParams();
  p.contours.minArea *= k * k;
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
  // Auto speed: each half cracks through in 0.35 s whatever its size or the impact's place, so
  // the first impact to the release takes about 0.85 s (20 frames at 24 fps) on any plate.
  p.timing = defaultCrackTimingParams();
  p.timing.initialLength = 20.0 * k;
  p.timing.speed = 0.0;
  p.timing.crackTime = 0.35;
  p.timing.backDelay = 0.08;
  p.drawing = defaultCrackDrawParams();
  // Bold cartoon ink (paper Figs. 5-6): a clear line at once, twice as thick when old.
  p.drawing.width0 = 2.5 * k;
  p.drawing.widthSpeed = 10.0 * k;
  p.drawing.widthMax = 6.0 * k;
  p.drawing.zigAmplitude = 2.5 * k;
  p.drawing.zigWavelength = 18.0 * k;
  p.drawing.tipTaper = 14.0 * k;
  p.camera = defaultCameraParams();
  p.camera.horizonY = 0.6 * frameHeight;
  p.fragments = defaultFragmentParams();
  p.release = defaultReleaseParams();
  p.sim = defaultSimParams();
  p.render = defaultRenderParams();
  p.render.light.shadowDarkness = 0.5;  // faded in from the first release
  p.render.outline.width *= k;
  p.outline.width *= k;
  return p;
}

namespace {

Status checkOutput(OutputPass output) {
  if (int(output) >= 0 && int(output) < kOutputPassCount) return Status::success();
  return Status::error("Output is not one of the effect's outputs: pick one from the list");
}

}  // namespace

Status validate(const EffectParams& p) {
  if (Status s = validate(p.outline); !s) return s;
  if (Status s = validate(p.contours); !s) return s;
  for (int l = 0; l < kLayerCount; ++l) {
    if (Status s = forLayer(validate(p.sites[l]), l); !s) return s;
  }
  if (Status s = validateImpacts(p.impacts); !s) return s;
  if (Status s = validate(p.timing); !s) return s;
  if (Status s = validate(p.drawing); !s) return s;
  if (Status s = validate(p.camera); !s) return s;
  if (Status s = validate(p.fragments); !s) return s;
  if (Status s = validate(p.release); !s) return s;
  if (Status s = validate(p.sim); !s) return s;
  if (Status s = validate(p.render); !s) return s;
  if (Status s = validate(p.shadows); !s) return s;
  if (Status s = validate(p.motionBlur); !s) return s;
  if (Status s = checkOutput(p.output); !s) return s;
  return Status::success();
}

Status renderFrameOutputs(const EffectInputs& inputs, const EffectParams& params,
                          const FrameRequest& request, const FrameOutputs& outputs,
                          Diagnostics* diagnostics) {
  const profile::Scope timer("effect render (total)");
  // No exception may cross into the OFX plugin: anything thrown becomes an error message.
  try {
    return render(inputs, params, request, outputs, diagnostics);
  } catch (const std::bad_alloc&) {
    return Status::error("out of memory while rendering: lower the resolution or Cell Count");
  } catch (const std::exception& e) {
    return Status::error(std::string("internal error while rendering: ") + e.what());
  }
}

Status renderFrame(const EffectInputs& inputs, const EffectParams& params,
                   const FrameRequest& request, const ImageView& out, Diagnostics* diagnostics) {
  if (out.data == nullptr || out.channels != 4) {
    return Status::error("the output image is missing or not RGBA");
  }
  if (Status s = checkOutput(params.output); !s) return s;
  FrameOutputs outputs;
  outputs[params.output] = out;
  return renderFrameOutputs(inputs, params, request, outputs, diagnostics);
}

std::uint64_t hashInputs(const EffectInputs& in, int threads, InputHashes* each,
                         const InputHashes* known) {
  const profile::Scope timer("hash inputs");
  KeyBuilder key(0x696e70757473ull);
  int i = 0;  // InputHashes::Index order
  for (const Image* image : {in.source, in.frontMatte, in.backMatte, in.backTexture, in.background,
                             in.shadowMatte, in.sideTexture}) {
    const std::uint64_t given = known != nullptr ? known->image[i] : 0;
    const std::uint64_t one = given != 0 ? given : scene::hashInput(image, threads);
    if (each != nullptr) each->image[i] = one;
    key.add(one);
    ++i;
  }
  return key.add(in.renderScale).value();
}

const char* outputPassName(OutputPass pass) {
  switch (pass) {
    case OutputPass::Beauty:
      return "Beauty";
    case OutputPass::Fragments:
      return "Fragments";
    case OutputPass::Shadow:
      return "Shadow";
    case OutputPass::CrackMatte:
      return "Crack Matte";
    case OutputPass::FragmentId:
      return "Fragment ID";
    case OutputPass::Depth:
      return "Depth";
    case OutputPass::Motion:
      return "Motion";
  }
  return "unknown";
}

Status validate(const ShadowParams& p) {
  if (!(p.fadeSeconds >= 0 && p.fadeSeconds <= 3600)) {
    return Status::error("Shadow Fade is " + numberText(p.fadeSeconds) +
                         " seconds: set it between 0 (at once) and 3600");
  }
  return Status::success();
}

Status validate(const MotionBlurParams& p) {
  if (!(p.shutterDegrees >= 0 && p.shutterDegrees <= 360)) {
    return Status::error("Shutter Angle is " + numberText(p.shutterDegrees) +
                         " degrees: set it between 0 (no motion blur) and 360");
  }
  if (p.samples < 1 || p.samples > 16) {
    return Status::error("Motion Blur Samples is " + std::to_string(p.samples) +
                         ": set it between 1 and 16");
  }
  return Status::success();
}

void endSequence(std::uint64_t sequence) {
  fracture::forgetSimulationsAhead(sequence);
  stopRunsAhead(sequence);
}

void purgeCaches() {
  ground::purge();
  fracture::purge();
  purgeSimulationCache();
  scene::purge();
}

}  // namespace crackfx
