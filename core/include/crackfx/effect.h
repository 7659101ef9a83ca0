// The one entry point of crackfx::core: a frame of the Cartoon Crack & Shatter effect as a pure
// function of its inputs, parameters and time.
//
//   plate -> layers -> contours -> cells -> cracks -> fragments -> simulation -> render
//
// Scene building (everything that does not depend on time) is cached, keyed by a hash of exactly
// what it depends on; a cache can make a frame faster, never different.
#pragma once

#include <string>
#include <vector>

#include "crackfx/camera.h"
#include "crackfx/cells.h"
#include "crackfx/contours.h"
#include "crackfx/crack_draw.h"
#include "crackfx/crack_timing.h"
#include "crackfx/fragments.h"
#include "crackfx/image.h"
#include "crackfx/render.h"
#include "crackfx/simulation.h"
#include "crackfx/status.h"

namespace crackfx {

// What the render shows: the effect, or a view for art direction.
enum class ViewMode {
  Final,       // the effect
  Cells,       // flat-coloured cells over the plate
  CrackGraph,  // crack arrival time as a colour ramp, activating seeds marked
  Mattes,      // the layers' mattes with their contours
  Ground,      // the ground grid and camera handles over the plate
};

constexpr int kMaxImpacts = 4;

struct EffectParams {
  ContourParams contours;
  SiteParams sites[2];  // [kFrontLayer], [kBackLayer]
  std::vector<ImpactPoint> impacts;  // at most kMaxImpacts
  CrackTimingParams timing;
  CrackStyle style;
  CameraParams camera;
  FragmentParams fragments;
  ReleaseParams release;
  SimParams sim;
  RenderSettings render;
  ViewMode view = ViewMode::Final;
  std::string cacheDirectory;  // simulation cache files; empty: memory only
};

// Defaults that work on any reasonable plate of this size (canonical pixels).
EffectParams defaultEffectParams(int frameWidth, int frameHeight);
Status validate(const EffectParams& params);

struct EffectInputs {
  const Image* source = nullptr;       // the plate, RGBA premultiplied scene-linear
  const Image* frontMatte = nullptr;   // required
  const Image* backMatte = nullptr;    // optional
  const Image* backTexture = nullptr;  // optional
  const Image* background = nullptr;   // optional
  const Image* shadowMatte = nullptr;  // optional
  double renderScale = 1.0;            // image pixels per canonical pixel
};

struct FrameRequest {
  double time = 0.0;   // seconds of effect time (may be fractional)
  PixelRect window;    // image pixels to render
  int threads = 1;     // worker threads this render may use; the result never depends on it
};

// Renders `request.window` into `out` (4 channels, bounds covering the window).
// Thread safety: may be called concurrently from several threads (caches are locked).
Status renderFrame(const EffectInputs& inputs, const EffectParams& params,
                   const FrameRequest& request, const ImageView& out, Diagnostics* diagnostics);

// Drops every in-memory cache (scene and simulation). For tests and for hosts under memory
// pressure (OFX kOfxActionPurgeCaches).
void purgeCaches();

}  // namespace crackfx
