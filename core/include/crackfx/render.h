// Stage 9 (paper §6-7): the fracture phase rendered in 3D. The posed fragments are ray traced
// from the camera of stage 8; front faces show their layer's texture at the fragment's original
// place (so at rest the render is the 2D frame), side and back faces a flat cartoon tone in a few
// light bands with an ink outline, and everything else is the clean background.
//
// Determinism: every output pixel is a pure function of the scene, the poses, the settings, the
// render scale and its own coordinates. A window rendered whole equals the same window rendered
// as tiles, and any thread count gives the same bits.
//
// Across machines: Embree picks its kernels by instruction set, and its AVX-512 and AVX2 kernels
// may report a different triangle for a ray exactly on a shared edge. So the ray tracer runs on
// AVX2 by default on every CPU that has it (AVX2 and AVX-512 farm nodes then give the same
// bits), at a measured cost of about 12 ms per 1080p frame in primary rays on AVX-512 machines.
// The environment variable CRACKFX_EMBREE_ISA overrides it: native (Embree's fastest for the
// CPU), avx512, avx2, avx, sse4.2 or sse2; a CPU without AVX2 gets Embree's own choice, which
// matches only machines like it.
//
// Planned auxiliary outputs (not yet produced): fragment id (-1 for background), camera depth in
// metres, screen-space motion in image pixels (needs the previous frame's poses), and the
// fragments alone, premultiplied over transparent.
#pragma once

#include <memory>
#include <vector>

#include "crackfx/camera.h"
#include "crackfx/fragments.h"
#include "crackfx/image.h"
#include "crackfx/layers.h"
#include "crackfx/status.h"

namespace crackfx {

// One directional light: it bands the side and back faces (and will cast the shadows).
struct LightParams {
  double azimuthDegrees = -40.0;   // around the vertical axis: 0 = from behind the camera,
                                   // +90 = from the right of the frame, -90 = from the left
  double elevationDegrees = 50.0;  // above the ground plane: 90 = straight overhead
  int bands = 3;                   // flat tones per colour (1: no shading)
  double bandContrast = 0.45;      // darkest band = (1 - contrast) x the side colour
};

// A thin ink line along the edges of side and back faces (front faces carry the drawn cracks).
struct InkParams {
  bool enabled = true;
  double width = 1.0;                       // canonical pixels, measured into each face
  float colour[3] = {0.02f, 0.02f, 0.02f};  // scene-linear
};

struct RenderSettings {
  LightParams light;
  InkParams ink;
  int edgeSamples = 8;  // extra samples in pixels on a geometric edge: 0, 4, 8 or 16
};
RenderSettings defaultRenderSettings();
Status validate(const RenderSettings& settings);

// What the caller prepares for one frame. Nothing is copied: everything pointed to must outlive
// the FractureFrame built from it. Images are at image pixels = canonical pixels x scale, the
// scale later passed to renderFractureFrame.
struct FractureScene {
  const Camera* camera = nullptr;                    // required
  const std::vector<Fragment>* fragments = nullptr;  // required, may be empty
  // Premultiplied RGBA per layer with the cracks already drawn at this frame's time; required
  // for every layer a fragment uses. Front faces sample it at their rest position.
  const Image* texture[kLayerCount] = {nullptr, nullptr};
  // Premultiplied RGBA, required: the clean background (the Background clip, or the plate with
  // the object filled) seen wherever no fragment is; its alpha is carried to the output.
  const Image* background = nullptr;
};

// The scene posed for one frame, with its ray-tracing structure built: immutable, and safe to
// render from several threads at once (e.g. the tiles of one frame).
class FractureFrame;

// Poses the fragments (`poses[i]` for `(*scene.fragments)[i]`) and builds the frame. Fails,
// naming the input, when something is missing or not finite. Thread safe.
Status prepareFractureFrame(const FractureScene& scene, const std::vector<Pose>& poses,
                            const RenderSettings& settings,
                            std::shared_ptr<const FractureFrame>& frame);

// Renders `window` (image pixels) into `out`: 4 channels, premultiplied scene-linear RGBA,
// bounds covering the window. `scale`: image pixels per canonical pixel (the OFX render scale).
// Uses at most `threads` threads. Thread safe: concurrent calls on one frame are fine.
Status renderFractureFrame(const FractureFrame& frame, const PixelRect& window, double scale,
                           int threads, const ImageView& out);

// Both steps at once, for a caller that renders a frame in one piece.
Status renderFracture(const FractureScene& scene, const std::vector<Pose>& poses,
                      const RenderSettings& settings, const PixelRect& window, double scale,
                      int threads, const ImageView& out);

}  // namespace crackfx
