// The one entry point of crackfx::core: a frame of the Cartoon Crack & Shatter effect as a pure
// function of its inputs, parameters and time.
//
//   plate -> layers -> contours -> cells -> cracks -> fragments -> simulation -> render
//
// Scene building (everything that does not depend on time) is cached, keyed by a hash of exactly
// what it depends on; a cache can make a frame faster, never different.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "crackfx/camera.h"
#include "crackfx/cells.h"
#include "crackfx/contours.h"
#include "crackfx/crack_draw.h"
#include "crackfx/crack_timing.h"
#include "crackfx/fragments.h"
#include "crackfx/image.h"
#include "crackfx/key.h"
#include "crackfx/layers.h"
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

// Which image a Final frame outputs. Every one is defined in both phases (the crack phase, 2D,
// and the fracture phase, 3D, from the first release on) and fills the output's four channels:
enum class OutputPass {
  // Premultiplied RGBA: the effect. Crack phase: the crack frame (before the first crack the
  // plate, bit for bit). Fracture phase: Fragments over the background darkened by the shadows.
  Beauty,
  // Premultiplied RGBA, the object alone over transparent (no background, no ground shadow).
  // Crack phase: each layer's texture with its cracks, the front half over the back half.
  // Fracture phase: the pieces, their shadows on each other included.
  Fragments,
  // The shadow matte in R, G, B and A alike, 0..1, darkness not applied: the painted ShadowMatte
  // x (1 - fade) + the computed ground shadow x fade, the fade going from 0 at the first release
  // to 1 ShadowParams::fadeSeconds later (so the crack phase gives the painted matte, 0 without
  // a ShadowMatte). The computed part is the ground's shadow behind the pieces, not reduced by
  // their cover, and 0 where opaque pieces hide all the ground.
  Shadow,
  // The crack ink's coverage of the pixel in R, G, B and A alike, 0..1. Crack phase: as inked
  // in Beauty. Fracture phase: as carried by the moving pieces (a second render of the pieces
  // with textures holding the ink's coverage, black sides, no ink outline and no shadows: about
  // the cost of a Fragments render without shadows, paid only when this output is wanted).
  CrackMatte,
  // RGB: fragmentIdColour of each piece seen, premultiplied by its share of the pixel's
  // samples; A: the pieces' coverage. In both phases from the pieces (at rest before the first
  // release, so a cell's colour never jumps). The raw piece id is the Depth output's G channel.
  FragmentId,
  // R: metres along the view axis of the pixel's front-most sample (the layers' planes at rest,
  // the pieces, the virtual ground below the horizon), +infinity where it sees nothing (sky);
  // G: that sample's piece id (Cell::pieceId: from its site, so the same piece at another
  // resolution or proxy scale has the same id), an exact integer below 2^24, -1 where it sees
  // no piece; B: 0; A: 1.
  // Never blended (the front-most sample of the pixel centre, or of its edge samples).
  Depth,
  // R, G: screen velocity of the front-most sample's point, pixels per frame of the image
  // rendered (canonical pixels times the render scale, as OFX hosts expect of a proxy; x right,
  // y up), from the poses one frame later; 0 off the pieces and through the crack phase; B: 0;
  // A: 1. Not motion blurred.
  Motion,
};
constexpr int kOutputPassCount = int(OutputPass::Motion) + 1;
const char* outputPassName(OutputPass pass);  // "Beauty", ..., "Crack Matte", ...

// The painted shadow (the ShadowMatte clip) and the computed shadows (paper §7).
struct ShadowParams {
  // With a ShadowMatte: the light's direction (azimuth and elevation) and the shadow darkness
  // are estimated from the painted shadow, replacing those of RenderParams::light. Without a
  // ShadowMatte the light parameters rule.
  bool lightFromPaintedShadow = true;
  // Seconds, >= 0: from the first release the painted shadow fades out (the background under it
  // filled) and the computed shadows fade in, linearly over this time; 0: at once.
  double fadeSeconds = 0.25;
};
Status validate(const ShadowParams& params);
inline void hashFields(KeyBuilder& key, const ShadowParams& p) {
  key.add(p.lightFromPaintedShadow).add(p.fadeSeconds);
}

// Motion blur of the fracture phase: the mean of the frame rendered at evenly spaced times in
// a shutter centred on the frame's time, each pose set from the same cached simulation.
struct MotionBlurParams {
  double shutterDegrees = 0.0;  // open share of a frame x 360, in [0, 360]; 0: no motion blur
  int samples = 5;              // pose sets within the shutter, 1..16 (1: the frame's own poses)
};
Status validate(const MotionBlurParams& params);
inline void hashFields(KeyBuilder& key, const MotionBlurParams& p) {
  key.add(p.shutterDegrees).add(p.samples);
}

struct EffectParams {
  InkOutlineParams outline;  // the drawn outline added to the mattes
  ContourParams contours;
  SiteParams sites[2];               // [kFrontLayer], [kBackLayer]
  std::vector<ImpactPoint> impacts;  // at most kMaxImpacts
  CrackTimingParams timing;
  CrackDrawParams drawing;
  CameraParams camera;
  FragmentParams fragments;
  ReleaseParams release;
  SimParams sim;
  RenderParams render;  // the light's shadowDarkness is 0.5 by default (shadows on)
  ShadowParams shadows;
  MotionBlurParams motionBlur;
  ViewMode view = ViewMode::Final;
  OutputPass output = OutputPass::Beauty;  // Final only: the other views are one image
};

// Defaults that work on any reasonable plate of this size (canonical pixels).
EffectParams defaultEffectParams(int frameWidth, int frameHeight);
Status validate(const EffectParams& params);
// Every field: with the inputs and the request, everything a frame depends on.
inline void hashFields(KeyBuilder& key, const EffectParams& p) {
  key.add(p.outline)
      .add(p.contours)
      .add(p.sites)
      .add(p.impacts)
      .add(p.timing)
      .add(p.drawing)
      .add(p.camera);
  key.add(p.fragments).add(p.release).add(p.sim).add(p.render).add(p.shadows).add(p.motionBlur);
  key.add(p.view).add(p.output);
}

// The content hash of each input image, in the order of EffectInputs (source, frontMatte,
// backMatte, backTexture, background, shadowMatte, sideTexture), as hashInputs finds them.
struct InputHashes {
  enum Index {
    kSource,
    kFrontMatte,
    kBackMatte,
    kBackTexture,
    kBackground,
    kShadowMatte,
    kSideTexture,
    kCount
  };
  std::uint64_t image[kCount] = {};
};

struct EffectInputs {
  const Image* source = nullptr;       // the plate, RGBA premultiplied scene-linear
  const Image* frontMatte = nullptr;   // required
  const Image* backMatte = nullptr;    // optional
  const Image* backTexture = nullptr;  // optional
  const Image* background = nullptr;   // optional
  const Image* shadowMatte = nullptr;  // optional
  // Optional RGBA premultiplied, the plate's size: the colour of the pieces' sides and backs
  // for a half whose SideFaces tone is Texture (or Auto). A point of a side or a back takes
  // the texture's colour where it lay on the plate at rest (where the camera saw it before it
  // moved: a side point, at its front edge's place), over its Auto tone by the texture's alpha;
  // the light bands and the outline shade it as any side. The front faces never see it.
  const Image* sideTexture = nullptr;
  double renderScale = 1.0;  // image pixels per canonical pixel
  // Optional: the frame in canonical pixels (an OFX project's size, x over the pixel aspect
  // ratio), on which the cells, the camera and the lengths are laid out, so that any proxy
  // scale gives the full frame's cells; a proxy's images, whole pixels, may be a part pixel
  // larger (1080 lines at 0.333: 360 rows, 1081 lines over the scale). 0: the source's size
  // over renderScale.
  double frameWidth = 0.0, frameHeight = 0.0;
  // Optional: the images' hashes from hashInputs of these very images, so that the caches'
  // keys need not hash them again; null: hashed where needed.
  const InputHashes* hashes = nullptr;
};

struct FrameRequest {
  double time = 0.0;  // seconds of effect time (may be fractional)
  PixelRect window;   // image pixels to render
  int threads = 1;    // worker threads this render may use; the result never depends on it
  // Seconds per frame (1 / frame rate), > 0: the motion blur shutter and the Motion output's
  // unit (pixels per frame) follow it.
  double frameDuration = 1.0 / 24.0;
  // Optional: where whole simulation runs are kept between processes (SimulationStore); null:
  // memory only. Changes no bit of any frame.
  std::shared_ptr<SimulationStore> simulationStore;
  // Optional: seconds of effect time of the last frame of the sequence this frame is rendered
  // in (a host's BeginSequenceRender range), NaN when none is known. While the frames before the
  // pieces' release render, the simulation runs ahead to it on a core of its own. Changes no
  // bit of any frame.
  double sequenceEnd = std::numeric_limits<double>::quiet_NaN();
  // Optional: the caller's id of that sequence (0: none), so that endSequence(id) stops only
  // the runs ahead this sequence asked for and not another's rendering beside it.
  std::uint64_t sequence = 0;
  // Optional: asked between the frame's stages and between simulation steps; once it says true
  // the render fails with cancelledStatus() and the output's pixels are undefined. Nothing
  // half-done is kept: a later render of the frame gives the same bits (the simulation steps
  // made are exact and kept). Empty: never asked.
  CancelCheck cancelled;
};

// Renders `request.window` of `params.output` (or of the view) into `out` (4 channels, bounds
// covering the window).
// Thread safety: may be called concurrently from several threads (caches are locked).
Status renderFrame(const EffectInputs& inputs, const EffectParams& params,
                   const FrameRequest& request, const ImageView& out, Diagnostics* diagnostics);

// Several outputs of one frame, computed together (one render pass: the rays are shared). One
// view per OutputPass, 4 channels covering the window; a view with data == nullptr is not
// computed. Each view gets, bit for bit, what renderFrame gives with params.output set to its
// pass (params.output itself is ignored). Views other than Final write their one image into
// every view given. Thread safety as renderFrame.
struct FrameOutputs {
  ImageView pass[kOutputPassCount];
  ImageView& operator[](OutputPass p) { return pass[static_cast<int>(p)]; }
  const ImageView& operator[](OutputPass p) const { return pass[static_cast<int>(p)]; }
};
Status renderFrameOutputs(const EffectInputs& inputs, const EffectParams& params,
                          const FrameRequest& request, const FrameOutputs& outputs,
                          Diagnostics* diagnostics);

// A 64-bit hash of the content of every input image (bits, sizes, which are connected) and of
// the render scale, the same on every run and for any `threads`: with the parameters and the
// request, everything a frame depends on (for a caller's cache of finished frames).
// `each` (optional): every image's own hash, for EffectInputs::hashes. `known` (optional): the
// hashes the caller already knows (nonzero entries), taken as they are instead of hashing those
// images again, e.g. when the host says an image is the one it gave before.
std::uint64_t hashInputs(const EffectInputs& inputs, int threads, InputHashes* each = nullptr,
                         const InputHashes* known = nullptr);

// The host has ended a sequence of frames (OFX kOfxImageEffectActionEndSequenceRender): the
// simulations running ahead for it (FrameRequest::sequence) stop before their next step, so that
// a render cancelled early leaves no core busy (FrameRequest::sequenceEnd); runs ahead that
// another sequence asked for go on. Their steps are kept. 0: every sequence's.
void endSequence(std::uint64_t sequence = 0);

// Drops every in-memory cache (scene and simulation). For tests and for hosts under memory
// pressure (OFX kOfxActionPurgeCaches).
void purgeCaches();

}  // namespace crackfx
