#include "effect/fracture_phase.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "crackfx/profile.h"
#include "crackfx/render.h"
#include "effect/cracked_texture_cache.h"
#include "effect/fracture_model.h"
#include "effect/frame_poses.h"
#include "effect/output_packing.h"
#include "effect/still_frame.h"

namespace crackfx::fracture {
namespace {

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

bool requested(const FrameOutputs& o, OutputPass pass) {
  return o[pass].data != nullptr;
}

// Motion blur, when it is on, blurs every output but Depth and Motion.
bool blurredOutputs(const EffectParams& p, const FrameOutputs& o) {
  return p.motionBlur.shutterDegrees > 0 &&
         (requested(o, OutputPass::Beauty) || requested(o, OutputPass::Fragments) ||
          requested(o, OutputPass::Shadow) || requested(o, OutputPass::FragmentId) ||
          requested(o, OutputPass::CrackMatte));
}

// Only Beauty and Fragments show the textures' colours (and so their cracks); the other outputs
// see their alpha, which the ink leaves as it is.
bool showsColours(const FrameOutputs& o) {
  return requested(o, OutputPass::Beauty) || requested(o, OutputPass::Fragments);
}

// How far the painted shadow has faded out (and the computed one in), 0..1.
float fadeAt(double sinceRelease, double fadeSeconds) {
  if (!(fadeSeconds > 0)) return 1.0f;
  return float(std::clamp(sinceRelease / fadeSeconds, 0.0, 1.0));
}

// The frame's render parameters: the light from the painted shadow when asked and possible, the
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

// Everything one fracture frame renders from, besides its targets.
struct FrameSetup {
  const FractureModel* model = nullptr;
  const Image* plate = nullptr;       // the Source the model's layers were built from
  const Image* background = nullptr;  // their Background clip, or null
  FramePoses poses;
  RenderParams render;
  float fade = 1.0f;
  const Image* sideTexture[kLayerCount] = {nullptr, nullptr};  // per layer, or null
};

// The side texture of each half whose sides take it: Texture, or Auto with one connected.
void setSideTextures(const EffectInputs& inputs, const EffectParams& p, FrameSetup& setup) {
  for (int l = 0; l < kLayerCount; ++l) {
    const SideTone tone = p.fragments.sides[l].tone;
    const bool textured = tone == SideTone::Texture || tone == SideTone::Auto;
    setup.sideTexture[l] = textured ? inputs.sideTexture : nullptr;
  }
}

// The content hash of a side texture a layer takes (0 for none): the hash the host gave with
// the inputs, else hashed here (only frames whose sides take a texture pay for it).
std::uint64_t sideTextureHash(const EffectInputs& inputs, const Image* texture, int threads) {
  if (texture == nullptr) return 0;
  if (inputs.hashes != nullptr && inputs.hashes->image[InputHashes::kSideTexture] != 0) {
    return inputs.hashes->image[InputHashes::kSideTexture];
  }
  return scene::hashInput(texture, threads);
}

// The layers' clean background (and with `painted`, their painted one): a fill over a rectangle
// of the plate is the plate with that fill as its patch; no clean fill, the Background clip or
// the plate as they are (backgroundBase).
void setBackgrounds(const Layers& l, const FrameSetup& f, bool painted, FractureScene& frame) {
  auto place = [&](const Image& fill, const Image& under, const Image*& base, const Image*& patch) {
    base = &under;
    if (fill.empty()) return;
    if (fill.rect() == PixelRect{0, 0, l.width, l.height}) {
      base = &fill;  // the whole frame
      return;
    }
    patch = &fill;
  };
  place(l.background, backgroundBase(*f.plate, f.background), frame.background,
        frame.backgroundPatch);
  if (painted && !l.paintedBackground.empty()) {
    place(l.paintedBackground, *f.plate, frame.paintedBackground, frame.paintedPatch);
  }
}

// The Crack Matte's textures: each layer's ink coverage at time t.
void setCoverageTextures(const scene::Scene& sc, const scene::Cracks& cracks, const EffectParams& p,
                         const FractureModel& model, double t, int threads, FractureScene& frame) {
  for (int l = 0; l < sc.layerCount; ++l) {
    frame.coverageTexture[l] = &crackCoverageAt(sc, cracks, p, model, l, t, threads);
  }
}

// Every output of `outputs` in one render. The Crack Matte is the renderer's Coverage output:
// the pieces with the ink's coverage as their textures, black sides, no ink outline and no
// shadows, shaded from the same camera rays as the others.
Status renderOutputs(const scene::Scene& sc, const scene::Cracks& cracks, const EffectParams& p,
                     const FrameSetup& f, double t, const PixelRect& window, int threads,
                     const FrameOutputs& outputs) {
  const FractureModel& model = *f.model;
  const bool depth = requested(outputs, OutputPass::Depth);
  const bool motion = requested(outputs, OutputPass::Motion);
  RenderTargets targets;
  targets.beauty = outputs[OutputPass::Beauty];
  targets.fragments = outputs[OutputPass::Fragments];
  targets.shadow = outputs[OutputPass::Shadow];
  targets.idColour = outputs[OutputPass::FragmentId];
  targets.coverage = outputs[OutputPass::CrackMatte];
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
      !targets.idColour.data && !targets.coverage.data && !depth && !motion) {
    return Status::success();
  }
  FractureScene frame;
  frame.camera = &model.camera;
  frame.fragments = &model.fragments;
  setBackgrounds(*model.textures, f, true, frame);
  if (frame.paintedBackground != nullptr) frame.backgroundFade = f.fade;
  const bool colours = showsColours(outputs);
  std::copy(f.sideTexture, f.sideTexture + kLayerCount, frame.sideTexture);
  for (int l = 0; l < sc.layerCount; ++l) {
    // The texture, or the same rectangle of it with its cracks.
    frame.texture[l] = &model.textures->texture[l];
    if (!colours) continue;
    const profile::Scope timer("cracked texture");
    frame.texture[l] = &crackedTextureAt(sc, cracks, p, model, l, t, threads);
  }
  if (targets.coverage.data != nullptr) {
    const profile::Scope timer("crack coverage texture");
    setCoverageTextures(sc, cracks, p, model, t, threads, frame);
  }
  {
    const profile::Scope timer("render fracture");
    if (Status s = renderFracture(frame, f.poses, f.render, window, sc.scale, threads, targets);
        !s) {
      return s;
    }
  }
  if (targets.shadow.data != nullptr) {
    fadeShadow(sc.layers->shadowMatte, f.fade, window, targets.shadow);
  }
  if (targets.coverage.data != nullptr) copyRedToAllChannels(window, targets.coverage);
  if (depth) packDepth(depthImage, idImage, window, outputs[OutputPass::Depth]);
  if (motion) packMotion(motionImage, sc.scale, window, outputs[OutputPass::Motion]);
  return Status::success();
}

}  // namespace

Status renderFinal(const scene::Scene& sc, const scene::Cracks& cracks, const EffectInputs& inputs,
                   const EffectParams& params, const FrameTime& time, const PixelRect& window,
                   int threads, const FrameOutputs& outputs, Diagnostics* diagnostics,
                   bool* rendered) {
  *rendered = false;
  const double t = time.t;
  const bool motion = requested(outputs, OutputPass::Motion);
  const bool blurred = blurredOutputs(params, outputs);
  // How far the sequence's poses go, if it goes on after this frame.
  FrameTime last = time;
  last.t = time.sequenceEnd;
  const double until = time.sequenceEnd > t ? latestPoseTime(params, last, motion, blurred)
                                            : std::numeric_limits<double>::quiet_NaN();
  const double lower = releaseLowerBound(sc, cracks, params);
  if (!(t >= lower)) {
    if (until >= lower)
      runSimulationAhead(sc, cracks, params, until, threads, time.simulationStore, time.sequence);
    return Status::success();
  }
  // Ahead as far as the frame's poses go (a Motion output or a shutter past t need more steps).
  const SimulationAhead ahead(sc, cracks, params, latestPoseTime(params, time, motion, blurred),
                              threads, time.simulationStore, time.cancelled);
  const int beside = ahead.besideThreads(threads);
  std::shared_ptr<const FractureModel> model;
  if (Status s = acquireFractureModel(sc, inputs, params, beside, model); !s) return s;
  if (isCancelled(time.cancelled)) return cancelledStatus();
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
  if (showsColours(outputs)) {
    // Drawn now, beside the simulation, and kept by this thread for the render below.
    const profile::Scope timer("cracked textures");
    for (int l = 0; l < sc.layerCount; ++l)
      crackedTextureAt(sc, cracks, params, *model, l, t, beside);
  }

  std::unique_ptr<profile::Scope> simTimer =
      std::make_unique<profile::Scope>("simulation or cache");
  std::shared_ptr<SimTimeline> timeline =
      timelineOf(*model, schedule, params, time.simulationStore);
  if (threads > 1 && until > t) timeline->runAheadTo(until, time.sequence);
  FrameSetup setup;
  setup.model = model.get();
  setup.plate = inputs.source;
  setup.background = inputs.background;
  setup.fade = fadeAt(t - first, params.shadows.fadeSeconds);
  setup.render = frameRenderParams(*model, params, setup.fade, diagnostics);
  setSideTextures(inputs, params, setup);
  if (Status s =
          framePoses(*timeline, params, time, motion, blurred, threads, setup.poses, diagnostics);
      !s) {
    return s;
  }
  simTimer.reset();
  if (isCancelled(time.cancelled)) return cancelledStatus();
  StillFrameInputs still;
  still.scene = &sc;
  still.params = &params;
  still.poses = &setup.poses;
  still.render = &setup.render;
  still.fade = setup.fade;
  still.window = window;
  still.outputs = &outputs;
  for (int l = 0; l < sc.layerCount; ++l) {
    still.inkTime[l] = std::min(t, inkSettledAt(cracks.timing[l], params.drawing));
    still.sideTexture[l] = sideTextureHash(inputs, setup.sideTexture[l], threads);
  }
  const std::uint64_t key = stillFrameKey(still);
  if (!serveStillFrame(key, model, window, outputs, threads)) {
    if (Status s = renderOutputs(sc, cracks, params, setup, t, window, threads, outputs); !s) {
      return s;
    }
    rememberRenderedFrame(key, model, window, outputs, threads);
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
  setup.background = inputs.background;
  setup.poses.poses = restPoses(model->fragments);
  setup.render = params.render;
  setup.render.light.shadowDarkness = 0.0;  // geometric outputs trace no shadows
  FrameOutputs geometry;
  geometry[OutputPass::FragmentId] = outputs[OutputPass::FragmentId];
  geometry[OutputPass::Depth] = outputs[OutputPass::Depth];
  return renderOutputs(sc, scene::Cracks(), params, setup, 0.0, window, threads, geometry);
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
  purgeFractureModels();
}

}  // namespace crackfx::fracture
