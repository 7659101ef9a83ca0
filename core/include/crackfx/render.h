// Stage 9 (paper §6-7): the fracture phase rendered in 3D. The posed fragments are ray traced
// from the camera of stage 8; front faces show their layer's texture at the fragment's original
// place (so at rest the render is the 2D frame), side and back faces a flat cartoon tone in a few
// light bands with an ink outline, and everything else is the clean background.
//
// Determinism: every output pixel is a pure function of the scene, the poses, the parameters, the
// render scale and its own coordinates. A window rendered whole equals the same window rendered
// as tiles, and any thread count gives the same bits.
//
// Across machines: Embree picks its kernels by instruction set, and its AVX-512 and AVX2 kernels
// may report a different triangle for a ray exactly on a shared edge. So the ray tracer runs on
// AVX2 by default on every CPU that has it (AVX2 and AVX-512 farm nodes then give the same
// bits), at a measured cost on AVX-512 machines of about 12 ms per 1080p frame in primary rays
// and 30% in shadow rays: about 15% of a whole frame.
// RenderParams::isa overrides it (the plug-in reads it from CRACKFX_EMBREE_ISA): native
// (Embree's fastest for the CPU), avx512, avx2, avx, sse4.2 or sse2; a CPU without AVX2 gets
// Embree's own choice for avx2, which matches only machines like it. Core reads no environment.
//
// Shadows (paper §7) are ray traced from each shaded point towards the light. The virtual
// ground (y = 0, wherever a camera ray meets it below the horizon before any fragment: there
// the background is the painted ground) casts a few fixed rays spread over the light's angular
// size, the blocked share quantised into flat bands: a cartoon shadow, flat inside, banded
// across the penumbra, antialiased by the edge samples. The fragments shadow each other with
// one ray, the light's centre: a hard cel shadow (pieces are close together, so their penumbrae
// would be a few pixels), on side and back faces that face the light and on front faces of
// fragments moved off their rest pose. A fragment never shadows itself; faces turned away from
// the light are already in the darkest light band and take no cast shadow; at rest front faces
// are the painting and stay unshadowed. The intact object's computed shadow (to crossfade with
// the painted one): the Shadow output of a frame prepared with restPoses(fragments).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "crackfx/camera.h"
#include "crackfx/fragments.h"
#include "crackfx/image.h"
#include "crackfx/key.h"
#include "crackfx/layers.h"
#include "crackfx/status.h"

namespace crackfx {

// One directional light: it bands the side and back faces and casts the shadows.
struct LightParams {
  double azimuthDegrees = -40.0;   // around the vertical axis: 0 = from behind the camera,
                                   // +90 = from the right of the frame, -90 = from the left
  double elevationDegrees = 50.0;  // above the ground plane, in (0, 90]: 90 = straight overhead
  int bands = 3;                   // flat tones per colour (1: no shading)
  double bandContrast = 0.45;      // darkest band = (1 - contrast) x the side colour
  double softnessDegrees = 3.0;    // the light's angular diameter: 0 = hard shadow edges
  // Opacity of a full shadow, 0..1; 0 traces no shadows. Off by default here: the effect
  // (defaultEffectParams: 0.5) fades it in from 0 as it fades the painted shadow out, so the
  // first fracture frame still matches the last crack frame.
  double shadowDarkness = 0.0;
  // Flat shadow tones, 1..8: 1 = one tone, its outline at the middle of the penumbra; 2 = the
  // umbra and a half tone across the penumbra; n = n even steps.
  int shadowBands = 2;
};
inline void hashFields(KeyBuilder& key, const LightParams& p) {
  key.add(p.azimuthDegrees).add(p.elevationDegrees).add(p.bands).add(p.bandContrast);
  key.add(p.softnessDegrees).add(p.shadowDarkness).add(p.shadowBands);
}

// A thin ink line along the edges of side and back faces (front faces carry the drawn cracks).
struct OutlineParams {
  bool enabled = true;
  double width = 1.0;                       // canonical pixels, measured into each face
  float colour[3] = {0.02f, 0.02f, 0.02f};  // scene-linear
};
inline void hashFields(KeyBuilder& key, const OutlineParams& p) {
  key.add(p.enabled).add(p.width).add(p.colour);
}

// The ray tracer's instruction set; the output bits may depend on it (see above).
enum class RayTracerIsa { Avx2, Native, Avx512, Avx, Sse42, Sse2 };
const char* rayTracerIsaName(RayTracerIsa isa);  // "avx2", "native", ..., "sse4.2", "sse2"
// The instruction set of a name rayTracerIsaName gives; false for any other text.
bool rayTracerIsaFromName(const std::string& name, RayTracerIsa& isa);

struct RenderParams {
  LightParams light;
  OutlineParams outline;
  int edgeSamples = 8;    // extra samples in pixels on a geometric or shadow edge: 0, 4, 8, 16
  int shadowSamples = 4;  // shadow rays per ground point: 1, 4 or 8 (1 when softness is 0)
  RayTracerIsa isa = RayTracerIsa::Avx2;  // AVX2 on every machine that has it: the same bits
};
RenderParams defaultRenderParams();
Status validate(const RenderParams& params);
inline void hashFields(KeyBuilder& key, const RenderParams& p) {
  key.add(p.light).add(p.outline).add(p.edgeSamples).add(p.shadowSamples).add(p.isa);
}

// What the caller prepares for one frame. Nothing is copied: everything pointed to must outlive
// the FractureFrame built from it. Images are at image pixels = canonical pixels x scale, the
// scale later passed to renderFractureFrame.
struct FractureScene {
  const Camera* camera = nullptr;                    // required
  const std::vector<Fragment>* fragments = nullptr;  // required, may be empty
  // Premultiplied RGBA per layer with the cracks already drawn at this frame's time; required
  // for every layer a fragment uses. Front faces sample it at their rest position. A texture
  // may cover only a rectangle of the frame (Image::rect, image pixels), and the layer is
  // transparent black outside it.
  const Image* texture[kLayerCount] = {nullptr, nullptr};
  // Premultiplied RGBA covering the frame from pixel (0, 0), required: the clean background (the
  // Background clip, or the plate with the object filled, or the plate itself under a
  // backgroundPatch of that fill) seen wherever no fragment is; its alpha is carried to the output,
  // under a ground shadow composited over it as black of the shadow's opacity.
  const Image* background = nullptr;
  // Optional premultiplied RGBA of the background's size: the background as painted (e.g. with
  // a painted shadow in it), crossfaded with `background`: seen = painted x (1 - fade) +
  // background x fade, per channel, before any ground shadow; a fade of 0 gives `painted`'s bits
  // and 1 (or no painted image) `background`'s.
  const Image* paintedBackground = nullptr;
  float backgroundFade = 1.0f;  // 0..1
  // Optional premultiplied RGBA over a rectangle of the frame (Image::rect, image pixels, inside
  // the frame), seen there instead of `background` (e.g. only the object's place filled,
  // `background` being the plate).
  const Image* backgroundPatch = nullptr;
  // The same over paintedBackground.
  const Image* paintedPatch = nullptr;
  // Optional, like `texture`: what front faces show in the Coverage output (e.g. the ink's
  // coverage of each layer); required for every layer a fragment uses when Coverage is wanted.
  const Image* coverageTexture[kLayerCount] = {nullptr, nullptr};
  // Optional premultiplied RGBA, 4 channels, like `texture`: per layer, what its fragments'
  // side and back faces show instead of their flat side colour. A point of such a face takes
  // the texture where it was seen at rest (its rest position, projected: for a side, the place
  // of its front edge), over the side colour by the texture's alpha, in the face's light band.
  const Image* sideTexture[kLayerCount] = {nullptr, nullptr};
};

// The poses of one frame, one per fragment in each set (index i poses (*scene.fragments)[i]).
struct FramePoses {
  // At the frame's time: rendered when there is no motion blur; the Depth, Id and Motion
  // outputs always come from these.
  std::vector<Pose> poses;
  // For the Motion output: the poses at the other end of the motion, `motionFrames` frames on
  // (negative: earlier), e.g. the simulation one frame on. Empty: no Motion output.
  std::vector<Pose> motionEndPoses;
  double motionFrames = 1.0;
  // Motion blur: pose sets at times inside the shutter (the caller samples the simulation).
  // When given, the Beauty, Fragments, Shadow and IdColour outputs are the plain mean of the
  // renders of these sets, in this order; a single set equal to `poses` is no blur, bit for bit.
  std::vector<std::vector<Pose>> shutter;
};

// The scene posed for one frame, with its ray-tracing structures built: immutable, and safe to
// render from several threads at once (e.g. the tiles of one frame).
class FractureFrame;

// Poses the fragments and builds the frame. Fails, naming the input, when something is missing
// or not finite. Thread safe.
Status prepareFractureFrame(const FractureScene& scene, const FramePoses& poses,
                            const RenderParams& params,
                            std::shared_ptr<const FractureFrame>& frame);
// The same without motion: FramePoses{poses}.
Status prepareFractureFrame(const FractureScene& scene, const std::vector<Pose>& poses,
                            const RenderParams& params,
                            std::shared_ptr<const FractureFrame>& frame);

// Where one render writes: any subset of the outputs, all computed by one pass over the pixels
// (the rays are shared). A view with data == nullptr is not computed. Each view's bounds must
// cover the render window; its `channels` must be as stated. Image pixels, as the window.
//
// Compositing: Beauty = Fragments over (Background darkened by shadowDarkness x Shadow), to
// float rounding (the Shadow matte is the ground's shadow behind the fragments, not reduced by
// their cover). The "front-most sample" of Id, Depth and Motion is the pixel centre's, or on a
// geometric edge the nearest to the camera of its samples.
struct RenderTargets {
  ImageView beauty;     // 4: premultiplied RGBA, the fragments over the shadowed background
  ImageView fragments;  // 4: premultiplied RGBA, the fragments alone (their shadows on each
                        //    other included) over transparent: no background, no ground shadow
  ImageView shadow;     // 1 or 4: the ground shadow matte, 1 = umbra (darkness not applied),
                        //    in every channel; 0 where opaque fragments hide all the ground
  ImageView idColour;   // 4: fragmentIdColour of each fragment seen, premultiplied by its share
                        //    of the pixel's samples; alpha = the fragments' geometric coverage
  ImageView id;         // 1: Fragment::pieceId of the pixel's front-most sample (an exact integer
                        //    in a float), -1 where it sees no fragment
  ImageView depth;      // 1: metres along the view axis of the front-most sample (the virtual
                        //    ground below the horizon), +infinity for the sky; never blended
  ImageView
      motion;  // 2: screen velocity of the front-most sample's point, canonical pixels
               //    per frame (x right, y up), from FramePoses::motionEndPoses; 0 off fragments
  ImageView coverage;  // 4: Fragments as it would be with FractureScene::coverageTexture as the
                       //    textures, black sides, no outline and no shadows (the same bits as
                       //    that render), from the same camera rays
};

// Renders `window` (image pixels) into the targets. `scale`: image pixels per canonical pixel
// (the OFX render scale). Uses at most `threads` threads. Thread safe: concurrent calls on one
// frame are fine (e.g. one per tile). Fails when a target does not cover the window or has the
// wrong channel count, or the Motion output is asked of a frame prepared without motion end
// poses.
Status renderFractureFrame(const FractureFrame& frame, const PixelRect& window, double scale,
                           int threads, const RenderTargets& targets);
// The Beauty output alone into `out` (4 channels).
Status renderFractureFrame(const FractureFrame& frame, const PixelRect& window, double scale,
                           int threads, const ImageView& out);

// Both steps at once, for a caller that renders a frame in one piece.
Status renderFracture(const FractureScene& scene, const FramePoses& poses,
                      const RenderParams& params, const PixelRect& window, double scale,
                      int threads, const RenderTargets& targets);
Status renderFracture(const FractureScene& scene, const std::vector<Pose>& poses,
                      const RenderParams& params, const PixelRect& window, double scale,
                      int threads, const ImageView& out);

// Each fragment's rest pose: the intact object (for its computed shadow, see above).
std::vector<Pose> restPoses(const std::vector<Fragment>& fragments);

// The IdColour output's colour of a piece id (Fragment::pieceId): a hash of the id, stable
// across versions, scene-linear RGB in [0.1, 0.9] per channel.
void fragmentIdColour(std::uint32_t pieceId, float rgb[3]);

}  // namespace crackfx
