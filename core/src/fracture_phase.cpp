#include "fracture_phase.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "build_cache.h"
#include "crackfx/key.h"
#include "crackfx/profile.h"
#include "crackfx/render.h"
#include "painted_shadow.h"

namespace crackfx::fracture {
namespace {

// The camera, textures and fragments of one scene and set-up, and the light of its painted
// shadow: built once, shared by every frame.
struct FractureModel {
  Camera camera;
  std::shared_ptr<const Layers> textures;
  std::vector<Fragment> fragments;
  std::vector<Fragment> inkCoverageFragments;  // the same with black sides: the Crack Matte's
  shadow::PaintedLight paintedLight;           // estimated when there is a ShadowMatte
};

// What a model depends on: the cells (scene key), the textures (side colours, and the painted
// light with the plate and clean background), the camera set-up and the thickness parameters.
std::uint64_t fractureModelKey(const scene::Scene& sc, std::uint64_t texturesKey,
                               const EffectParams& p) {
  return KeyBuilder(0x66726163747572)
      .add(sc.key)
      .add(texturesKey)
      .add(p.camera)
      .add(p.fragments)
      .value();
}

Status buildFractureModel(const scene::Scene& sc, const Image& plate, const EffectParams& p,
                          int threads, FractureModel& model) {
  if (Status s =
          buildCamera(p.camera, sc.frameWidth, sc.frameHeight, sc.objectBounds, model.camera);
      !s) {
    return s;
  }
  const Image* textures[2] = {&model.textures->texture[kFrontLayer],
                              sc.layerCount > 1 ? &model.textures->texture[kBackLayer] : nullptr};
  if (Status s = buildFragments(sc.allCells(), model.camera, p.fragments, textures, sc.scale,
                                model.fragments, threads);
      !s) {
    return s;
  }
  model.inkCoverageFragments = model.fragments;
  for (Fragment& f : model.inkCoverageFragments) std::fill(f.sideColour, f.sideColour + 3, 0.0f);
  if (!model.textures->shadowMatte.empty()) {
    model.paintedLight = shadow::estimateLight(model.camera, *model.textures, plate);
  }
  return Status::success();
}

detail::BuildCache<const FractureModel>& fractureModels() {
  static detail::BuildCache<const FractureModel> cache("the fragments", 4);
  return cache;
}

Status acquireFractureModel(const scene::Scene& sc, const EffectInputs& inputs,
                            const EffectParams& p, int threads,
                            std::shared_ptr<const FractureModel>& out) {
  std::shared_ptr<const Layers> textures;
  std::uint64_t texturesKey = 0;
  if (Status s = scene::acquireTextures(sc, inputs, threads, textures, &texturesKey); !s) return s;
  return fractureModels().get(
      fractureModelKey(sc, texturesKey, p),
      [&](std::shared_ptr<const FractureModel>& built) {
        const profile::Scope timer("camera, fragments");
        auto model = std::make_shared<FractureModel>();
        model->textures = textures;
        Status s = buildFractureModel(sc, *inputs.source, p, threads, *model);
        built = std::move(model);
        return s;
      },
      out);
}

Status releaseSchedule(const scene::Scene& sc, const scene::Cracks& cracks, const Camera& camera,
                       const std::vector<Fragment>& fragments, const EffectParams& p,
                       ReleaseSchedule& schedule) {
  LayerCracks layerCracks[2];
  for (int l = 0; l < sc.layerCount; ++l) {
    layerCracks[l] = {&sc.layer[l].cells.graph, &cracks.timing[l]};
  }
  return computeReleaseSchedule(fragments, layerCracks, camera, p.impacts, p.release, schedule);
}

// Runs the simulation of a scene up to time t, from fragments built without textures: their
// bodies are the fracture model's (only the side colours, which the simulation does not see,
// differ), so the run is the one the frame then asks for (the same key, timeline and cache file). A
// failure is left for the frame's own path to report.
void simulateAhead(const scene::Scene& sc, const scene::Cracks& cracks, const EffectParams& p,
                   double t, const std::shared_ptr<SimulationStore>& store) {
  const profile::Scope timer("simulation ahead");
  Camera camera;
  std::vector<Fragment> bodies;
  ReleaseSchedule schedule;
  if (!buildCamera(p.camera, sc.frameWidth, sc.frameHeight, sc.objectBounds, camera) ||
      !buildFragments(sc.allCells(), camera, p.fragments, nullptr, sc.scale, bodies) ||
      !releaseSchedule(sc, cracks, camera, bodies, p, schedule)) {
    return;
  }
  std::vector<Pose> poses;
  acquireTimeline(bodies, schedule, p.sim, store)->posesAt(t, poses);
}

// On the cold first fracture frame of a scene the simulation, one core's work and most of the
// frame, runs on a thread of its own while the caller builds the textures and the fracture model
// (which the simulation does not depend on); the frame waits for both. Nothing else changes: the
// run and every pose are the same, whoever runs them. Joined when it goes out of scope.
class SimulationAhead {
 public:
  SimulationAhead(const scene::Scene& sc, const scene::Cracks& cracks, const EffectParams& p,
                  double t, int threads, const std::shared_ptr<SimulationStore>& store) {
    if (threads > 1 && firstAskFor(sc, p)) {
      thread_ =
          std::thread([&sc, &cracks, &p, t, store] { simulateAhead(sc, cracks, p, t, store); });
    }
  }
  ~SimulationAhead() {
    if (thread_.joinable()) thread_.join();
  }

  // True the first time a scene and set-up ask (later frames find their model and timeline
  // built): what the simulation depends on, kept for the process's life.
  static bool firstAskFor(const scene::Scene& sc, const EffectParams& p) {
    static std::mutex mutex;
    static std::set<std::uint64_t> asked;
    const std::uint64_t key = KeyBuilder(0x61686561640a)
                                  .add(sc.key)
                                  .add(p.camera)
                                  .add(p.fragments)
                                  .add(p.timing)
                                  .add(p.impacts)
                                  .add(p.release)
                                  .add(p.sim)
                                  .value();
    std::lock_guard<std::mutex> lock(mutex);
    return asked.insert(key).second;
  }
  SimulationAhead(const SimulationAhead&) = delete;
  SimulationAhead& operator=(const SimulationAhead&) = delete;

 private:
  std::thread thread_;
};

// No fragment lets go before the first crack edge has run end to end (plus the delay): until
// then the frame is 2D and needs neither textures nor fragments.
double releaseLowerBound(const scene::Scene& sc, const scene::Cracks& cracks,
                         const EffectParams& p) {
  double first = kNever;
  for (int l = 0; l < sc.layerCount; ++l) {
    const CrackGraph& graph = sc.layer[l].cells.graph;
    for (std::size_t e = 0; e < graph.edges.size(); ++e) {
      first = std::min(first, cracks.timing[l].edgeComplete(graph, int(e)));
    }
  }
  return first + p.release.delay;
}

double earliest(const ReleaseSchedule& schedule) {
  double first = kNever;
  for (double t : schedule.time) first = std::min(first, t);
  return first;
}

std::shared_ptr<SimTimeline> timelineOf(const FractureModel& model, const ReleaseSchedule& schedule,
                                        const EffectParams& params,
                                        std::shared_ptr<SimulationStore> store) {
  return acquireTimeline(model.fragments, schedule, params.sim, std::move(store));
}

// Per-thread buffers for the ink coverage textures: a fresh full-frame buffer costs more in
// page faults than drawing the cracks into it.
Image& coverageBuffer(int layer) {
  thread_local Image buffers[kLayerCount];
  return buffers[layer];
}

// What a cracked texture is drawn from besides the textures (compared by identity): the cells
// (scene key), the crack parameters, the render scale and the ink's time.
std::uint64_t crackedTextureKey(const scene::Scene& sc, const EffectParams& p, int layer,
                                double inkTime) {
  KeyBuilder k(0x637261636b6564);
  k.add(sc.key).add(layer).add(p.drawing).add(p.timing).add(p.impacts).add(sc.scale).add(inkTime);
  return k.value();
}

// A cracked texture kept by the thread that drew it. From inkSettledAt on, a layer's ink is
// the same at every time, so a later frame with the same key and textures is served as is.
struct CrackedTexture {
  Image image;  // over the layer's texture's rectangle
  std::uint64_t key = 0;
  std::weak_ptr<const Layers> textures;  // identity only: an expired one never matches
};

const CrackedTexture& crackedTextureAt(const scene::Scene& sc, const scene::Cracks& cracks,
                                       const EffectParams& p, const FractureModel& model, int layer,
                                       double t, int threads) {
  thread_local CrackedTexture kept[kLayerCount];
  CrackedTexture& c = kept[layer];
  // The ink at any time past the settling time is the ink at that time, bit for bit.
  const double inkTime = std::min(t, inkSettledAt(cracks.timing[layer], p.drawing));
  const std::uint64_t key = crackedTextureKey(sc, p, layer, inkTime);
  if (c.key == key && !c.image.empty() && c.textures.lock() == model.textures) return c;
  c.key = 0;
  scene::crackedTexture(sc, cracks, *model.textures, p.drawing, layer, inkTime, threads, c.image);
  c.textures = model.textures;
  c.key = key;
  return c;
}

bool requested(const FrameOutputs& o, OutputPass pass) {
  return o[pass].data != nullptr;
}

// How far the painted shadow has faded out (and the computed one in), 0..1.
float fadeAt(double sinceRelease, double fadeSeconds) {
  if (!(fadeSeconds > 0)) return 1.0f;
  return float(std::clamp(sinceRelease / fadeSeconds, 0.0, 1.0));
}

// The frame's render settings: the light from the painted shadow when asked and possible, the
// shadows faded in by `fade`.
RenderParams frameRenderParams(const FractureModel& model, const EffectParams& p, float fade,
                               Diagnostics* diagnostics) {
  RenderParams s = p.render;
  if (p.shadows.lightFromPaintedShadow && !model.textures->shadowMatte.empty()) {
    const shadow::PaintedLight& painted = model.paintedLight;
    if (painted.hasDirection) {
      if (std::isfinite(painted.azimuthDegrees)) s.light.azimuthDegrees = painted.azimuthDegrees;
      s.light.elevationDegrees = painted.elevationDegrees;
    }
    if (painted.hasDarkness) s.light.shadowDarkness = painted.darkness;
    if (!painted.warning.empty() && diagnostics != nullptr) diagnostics->warn(painted.warning);
  }
  s.light.shadowDarkness *= fade;
  return s;
}

// An image over `window` (at least one pixel), for a render target of its own.
Image imageOver(const PixelRect& window, int channels) {
  return Image(PixelRect{window.x1, window.y1, window.x1 + std::max(1, window.width()),
                         window.y1 + std::max(1, window.height())},
               channels);
}

template <class Fn>
void forPixels(const PixelRect& window, Fn fn) {
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) fn(x, y);
  }
}

// Depth output: R depth, G fragment id, B 0, A 1.
void packDepth(const Image& depth, const Image& id, const PixelRect& window, const ImageView& out) {
  forPixels(window, [&](int x, int y) {
    float* o = out.at(x, y);
    o[0] = *depth.atFrame(x, y);
    o[1] = *id.atFrame(x, y);
    o[2] = 0.0f;
    o[3] = 1.0f;
  });
}

// Motion output: R, G canonical pixels per frame, B 0, A 1.
void packMotion(const Image& motion, const PixelRect& window, const ImageView& out) {
  forPixels(window, [&](int x, int y) {
    const float* m = motion.atFrame(x, y);
    float* o = out.at(x, y);
    o[0] = m[0];
    o[1] = m[1];
    o[2] = 0.0f;
    o[3] = 1.0f;
  });
}

// Shadow output: the painted matte faded out, the computed one (already in `out`) faded in.
void fadeShadow(const Image& painted, float fade, const PixelRect& window, const ImageView& out) {
  if (fade >= 1.0f) return;
  forPixels(window, [&](int x, int y) {
    float* o = out.at(x, y);
    const bool inside = x >= 0 && y >= 0 && x < painted.width && y < painted.height;
    const float p = inside ? painted.at(x, y)[0] : 0.0f;
    const float v = p * (1.0f - fade) + o[0] * fade;
    std::fill(o, o + 4, v);
  });
}

// Crack Matte output: the coverage render's R in every channel.
void copyRedToAllChannels(const PixelRect& window, const ImageView& out) {
  forPixels(window, [&](int x, int y) {
    float* o = out.at(x, y);
    std::fill(o + 1, o + 4, o[0]);
  });
}

// The poses a frame renders: its own, a frame on (Motion), and the shutter's (motion blur).
Status framePoses(SimTimeline& timeline, const EffectParams& p, const FrameTime& time, bool motion,
                  bool blurred, FramePoses& out, Diagnostics* diagnostics) {
  if (Status s = timeline.posesAt(time.t, out.poses, diagnostics); !s) return s;
  if (motion) {
    if (Status s = timeline.posesAt(time.t + time.frameDuration, out.motionEndPoses, nullptr); !s)
      return s;
    out.motionFrames = 1.0;
  }
  if (!blurred) return Status::success();
  // Sample i at the centre of the i-th of `samples` equal parts of a shutter centred on t: one
  // sample is the frame's own time exactly.
  const int n = p.motionBlur.samples;
  const double open = p.motionBlur.shutterDegrees / 360.0 * time.frameDuration;
  out.shutter.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const double ti = time.t + ((i + 0.5) / n - 0.5) * open;
    if (Status s = timeline.posesAt(ti, out.shutter[std::size_t(i)], nullptr); !s) return s;
  }
  return Status::success();
}

// Everything one fracture frame renders from, besides its targets.
struct FrameSetup {
  const FractureModel* model = nullptr;
  const Image* plate = nullptr;  // the Source the model's layers were built from
  FramePoses poses;
  RenderParams settings;
  float fade = 1.0f;
};

// The layers' clean background (and with `painted`, their painted one): a fill over a rectangle
// of the plate is the plate with that fill as its patch.
void setBackgrounds(const Layers& l, const Image& plate, bool painted, FractureScene& frame) {
  auto place = [&](const Image& fill, const Image*& base, const Image*& patch) {
    if (fill.rect() == PixelRect{0, 0, l.width, l.height}) {
      base = &fill;  // the whole frame
      return;
    }
    base = &plate;
    patch = &fill;
  };
  place(l.background, frame.background, frame.backgroundPatch);
  if (painted && !l.paintedBackground.empty()) {
    place(l.paintedBackground, frame.paintedBackground, frame.paintedPatch);
  }
}

Status renderAllButCrackMatte(const scene::Scene& sc, const scene::Cracks& cracks,
                              const EffectParams& p, const FrameSetup& f, double t,
                              const PixelRect& window, int threads, const FrameOutputs& outputs) {
  const FractureModel& model = *f.model;
  const bool depth = requested(outputs, OutputPass::Depth);
  const bool motion = requested(outputs, OutputPass::Motion);
  RenderTargets targets;
  targets.beauty = outputs[OutputPass::Beauty];
  targets.fragments = outputs[OutputPass::Fragments];
  targets.shadow = outputs[OutputPass::Shadow];
  targets.idColour = outputs[OutputPass::FragmentId];
  Image depthImage, idImage, motionImage;
  if (depth) {
    depthImage = imageOver(window, 1);
    idImage = imageOver(window, 1);
    targets.depth = ImageView::of(depthImage);
    targets.id = ImageView::of(idImage);
  }
  if (motion) {
    motionImage = imageOver(window, 2);
    targets.motion = ImageView::of(motionImage);
  }
  if (!targets.beauty.data && !targets.fragments.data && !targets.shadow.data &&
      !targets.idColour.data && !depth && !motion) {
    return Status::success();
  }
  FractureScene frame;
  frame.camera = &model.camera;
  frame.fragments = &model.fragments;
  setBackgrounds(*model.textures, *f.plate, true, frame);
  if (frame.paintedBackground != nullptr) frame.backgroundFade = f.fade;
  // Only Beauty and Fragments show the textures' colours; the other outputs see their alpha,
  // which the ink leaves as it is.
  const bool colours = targets.beauty.data != nullptr || targets.fragments.data != nullptr;
  for (int l = 0; l < sc.layerCount; ++l) {
    // The texture, or the same rectangle of it with its cracks.
    frame.texture[l] = &model.textures->texture[l];
    if (!colours) continue;
    const profile::Scope timer("cracked texture");
    frame.texture[l] = &crackedTextureAt(sc, cracks, p, model, l, t, threads).image;
  }
  {
    const profile::Scope timer("render fracture");
    if (Status s = renderFracture(frame, f.poses, f.settings, window, sc.scale, threads, targets);
        !s) {
      return s;
    }
  }
  if (targets.shadow.data != nullptr) {
    fadeShadow(sc.layers->shadowMatte, f.fade, window, targets.shadow);
  }
  if (depth) packDepth(depthImage, idImage, window, outputs[OutputPass::Depth]);
  if (motion) packMotion(motionImage, window, outputs[OutputPass::Motion]);
  return Status::success();
}

// The Crack Matte: the pieces again, with the ink's coverage as their textures, black sides, no
// ink outline and no shadows, so that the Fragments target holds the coverage they carry.
Status renderCrackMatte(const scene::Scene& sc, const scene::Cracks& cracks, const EffectParams& p,
                        const FrameSetup& f, double t, const PixelRect& window, int threads,
                        const ImageView& out) {
  const FractureModel& model = *f.model;
  FractureScene frame;
  frame.camera = &model.camera;
  frame.fragments = &model.inkCoverageFragments;
  setBackgrounds(*model.textures, *f.plate, false, frame);
  for (int l = 0; l < sc.layerCount; ++l) {
    Image& texture = coverageBuffer(l);
    scene::crackCoverageTexture(sc, cracks, *model.textures, p.drawing, l, t, threads, texture);
    frame.texture[l] = &texture;
  }
  RenderParams settings = f.settings;
  settings.outline.enabled = false;
  settings.light.shadowDarkness = 0.0;
  FramePoses poses;
  poses.poses = f.poses.poses;
  poses.shutter = f.poses.shutter;
  RenderTargets targets;
  targets.fragments = out;
  if (Status s = renderFracture(frame, poses, settings, window, sc.scale, threads, targets); !s) {
    return s;
  }
  copyRedToAllChannels(window, out);
  return Status::success();
}

}  // namespace

Status renderFinal(const scene::Scene& sc, const scene::Cracks& cracks, const EffectInputs& inputs,
                   const EffectParams& params, const FrameTime& time, const PixelRect& window,
                   int threads, const FrameOutputs& outputs, Diagnostics* diagnostics,
                   bool* rendered) {
  *rendered = false;
  const double t = time.t;
  if (!(t >= releaseLowerBound(sc, cracks, params))) return Status::success();
  const SimulationAhead ahead(sc, cracks, params, t, threads, time.simulationStore);
  std::shared_ptr<const FractureModel> model;
  if (Status s = acquireFractureModel(sc, inputs, params, threads, model); !s) return s;
  ReleaseSchedule schedule;
  {
    const profile::Scope timer("release schedule");
    if (Status s = releaseSchedule(sc, cracks, model->camera, model->fragments, params, schedule);
        !s) {
      return s;
    }
  }
  const double first = earliest(schedule);
  if (!(t >= first)) return Status::success();

  std::unique_ptr<profile::Scope> simTimer =
      std::make_unique<profile::Scope>("simulation or cache");
  std::shared_ptr<SimTimeline> timeline =
      timelineOf(*model, schedule, params, time.simulationStore);
  FrameSetup setup;
  setup.model = model.get();
  setup.plate = inputs.source;
  setup.fade = fadeAt(t - first, params.shadows.fadeSeconds);
  setup.settings = frameRenderParams(*model, params, setup.fade, diagnostics);
  const bool blurred =
      params.motionBlur.shutterDegrees > 0 &&
      (requested(outputs, OutputPass::Beauty) || requested(outputs, OutputPass::Fragments) ||
       requested(outputs, OutputPass::Shadow) || requested(outputs, OutputPass::FragmentId) ||
       requested(outputs, OutputPass::CrackMatte));
  if (Status s = framePoses(*timeline, params, time, requested(outputs, OutputPass::Motion),
                            blurred, setup.poses, diagnostics);
      !s) {
    return s;
  }
  simTimer.reset();
  if (Status s = renderAllButCrackMatte(sc, cracks, params, setup, t, window, threads, outputs); !s)
    return s;
  if (requested(outputs, OutputPass::CrackMatte)) {
    if (Status s = renderCrackMatte(sc, cracks, params, setup, t, window, threads,
                                    outputs[OutputPass::CrackMatte]);
        !s) {
      return s;
    }
  }
  *rendered = true;
  return Status::success();
}

Status renderRestGeometry(const scene::Scene& sc, const EffectInputs& inputs,
                          const EffectParams& params, const PixelRect& window, int threads,
                          const FrameOutputs& outputs) {
  if (!requested(outputs, OutputPass::FragmentId) && !requested(outputs, OutputPass::Depth)) {
    return Status::success();
  }
  std::shared_ptr<const FractureModel> model;
  if (Status s = acquireFractureModel(sc, inputs, params, threads, model); !s) return s;
  FrameSetup setup;
  setup.model = model.get();
  setup.plate = inputs.source;
  setup.poses.poses = restPoses(model->fragments);
  setup.settings = params.render;
  setup.settings.light.shadowDarkness = 0.0;  // geometric outputs trace no shadows
  FrameOutputs geometry;
  geometry[OutputPass::FragmentId] = outputs[OutputPass::FragmentId];
  geometry[OutputPass::Depth] = outputs[OutputPass::Depth];
  return renderAllButCrackMatte(sc, scene::Cracks(), params, setup, 0.0, window, threads, geometry);
}

Status simulationOf(const scene::Scene& sc, const scene::Cracks& cracks, const EffectInputs& inputs,
                    const EffectParams& params, int threads,
                    const std::shared_ptr<SimulationStore>& store,
                    std::shared_ptr<SimTimeline>* timeline, int* pieces) {
  timeline->reset();
  std::shared_ptr<const FractureModel> model;
  if (Status s = acquireFractureModel(sc, inputs, params, threads, model); !s) return s;
  ReleaseSchedule schedule;
  if (Status s = releaseSchedule(sc, cracks, model->camera, model->fragments, params, schedule); !s)
    return s;
  *pieces = int(model->fragments.size());
  if (std::isfinite(earliest(schedule))) *timeline = timelineOf(*model, schedule, params, store);
  return Status::success();
}

void purge() {
  fractureModels().clear();
}

}  // namespace crackfx::fracture
