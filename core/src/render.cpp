// renderFractureFrame: what each pixel sees (render_trace.cpp), then how it looks (here).
//
// 1. A block mask: which aligned 4x4 pixel blocks some fragment's projected bounds may touch.
// 2. Centre samples for the window and a 1-pixel apron around it: blocks in the mask are traced
//    as one 16-ray packet each (always the whole block, so a pixel's packet never depends on the
//    window); everything else is the ground or the sky, decided analytically.
// 3. Per pixel: if its 4 neighbours see its face group, it is shaded once; otherwise it
//    takes `edgeSamples` more samples at fixed sub-pixel positions (one packet per pixel) and
//    each face group seen is shaded once, weighted by its share of the samples.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "crackfx/parallel.h"
#include "render_passes.h"
#include "render_shade.h"

namespace crackfx::render {
namespace {

constexpr int kMaxBehind = 3;        // layers seen through a partly transparent front face
constexpr int kMaxSamples = 1 + 16;  // centre + edge samples

// Sub-pixel sample offsets in 1/16 pixel from the pixel centre: the common MSAA patterns.
constexpr int kPattern4[4][2] = {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}};
constexpr int kPattern8[8][2] = {{1, -3}, {-1, 3},  {5, 1}, {-3, -5},
                                 {-5, 5}, {-7, -1}, {3, 7}, {7, -7}};
constexpr int kPattern16[16][2] = {{1, 1},  {-1, -3}, {-3, 2}, {4, -1}, {-5, -2}, {2, 5},
                                   {5, 3},  {3, -5},  {-2, 6}, {0, -7}, {-4, -6}, {-6, 4},
                                   {-8, 0}, {7, -4},  {6, 7},  {-7, -8}};

const int (*samplePattern(int n))[2] {
  return n == 4 ? kPattern4 : n == 8 ? kPattern8 : kPattern16;
}

// Everything the shading of one window shares (read only).
struct Context {
  const FractureFrame& frame;
  const CentreSamples& centres;
  PixelRays rays;
  float origin[3];  // the camera, for Embree
};

struct Rgba {
  float v[4] = {0, 0, 0, 0};
};

Rgba backgroundAt(const Context& ctx, int x, int y) {
  const Image& bg = *ctx.frame.background;
  Rgba c;
  if (x >= 0 && y >= 0 && x < bg.width && y < bg.height) {
    std::copy(bg.at(x, y), bg.at(x, y) + 4, c.v);
  }
  return c;
}

Rgba opaque(const float* rgb) {
  Rgba c;
  std::copy(rgb, rgb + 3, c.v);
  c.v[3] = 1.0f;
  return c;
}

// A sample: an image-pixel position of the pixel being shaded.
struct Sample {
  double px, py;
};

// The face seen through `s` when the fragments in `excluded` are taken away.
int keyBehind(const Context& ctx, Sample s, const int* excluded, int excludedCount) {
  const Vec3 dir = normalize(ctx.rays.direction(s.px, s.py));
  bool ground = false;
  const float tfar = float(ctx.rays.groundDistance(dir, ground));
  const float d[3] = {float(dir.x), float(dir.y), float(dir.z)};
  float tnear = 0.0f;
  for (int step = 0; step < 16; ++step) {
    float t = 0;
    const int prim = ctx.frame.bvh.intersect1(ctx.origin, d, tnear, tfar, t);
    if (prim == kNoHit) break;
    const int group = ctx.frame.triangleGroup[prim];
    const int fragment = ctx.frame.groups[group].fragment;
    if (std::find(excluded, excluded + excludedCount, fragment) == excluded + excludedCount) {
      return group;
    }
    tnear = t + std::max(1e-6f * t, 1e-7f);  // past this fragment's surface
  }
  return ground ? kKeyGround : kKeyMiss;
}

// Where the point of front face `g` seen through `s` was at rest, on screen (canonical).
bool restPosition(const Context& ctx, const FaceGroup& g, Sample s, Vec2& rest) {
  if (!g.mapped) return false;
  const Camera& cam = ctx.frame.camera;
  const double u = s.px / ctx.rays.scale, v = s.py / ctx.rays.scale;
  const double nd = dot(g.normal, ctx.rays.direction(s.px, s.py));
  const double k = g.offset - dot(g.normal, cam.position);
  if (!(nd * k > 0)) return false;  // the plane is met behind the camera, or never
  const double* h = g.toRest;
  const double hz = h[6] * u + h[7] * v + h[8];
  if (!(hz > 0)) return false;  // at rest this point would be behind the camera
  rest = {(h[0] * u + h[1] * v + h[2]) / hz, (h[3] * u + h[4] * v + h[5]) / hz};
  return true;
}

Rgba shadeKey(const Context& ctx, int key, int x, int y, Sample centre, Sample own, int* excluded,
              int excludedCount);

// A front face: its layer's texture where this point was at rest, over what lies behind it.
// Shaded through the pixel centre (so that at rest every face gives the plate's own pixel),
// or through the face's own sample when the centre does not meet its plane.
Rgba shadeFront(const Context& ctx, const FaceGroup& g, int x, int y, Sample centre, Sample own,
                int* excluded, int excludedCount) {
  const FragmentState& f = ctx.frame.fragments[g.fragment];
  Vec2 rest;
  Sample through = centre;
  if (!restPosition(ctx, g, centre, rest)) {
    through = own;
    if (!restPosition(ctx, g, own, rest)) return opaque(g.tone);
  }
  Rgba c;
  sampleBilinear(*ctx.frame.texture[f.layer], rest.x * ctx.rays.scale, rest.y * ctx.rays.scale,
                 c.v);
  const float coverage = c.v[3];
  if (coverage >= 1.0f) return c;
  Rgba behind;
  if (excludedCount < kMaxBehind) {
    excluded[excludedCount] = g.fragment;
    const int key = keyBehind(ctx, through, excluded, excludedCount + 1);
    behind = shadeKey(ctx, key, x, y, through, through, excluded, excludedCount + 1);
  } else {
    behind = backgroundAt(ctx, x, y);
  }
  for (int k = 0; k < 4; ++k) c.v[k] += (1.0f - coverage) * behind.v[k];
  return c;
}

// A side or back face: its banded tone, inked within the ink width of its outline.
Rgba shadeSide(const Context& ctx, const FaceGroup& g, int x, int y) {
  const FractureFrame& frame = ctx.frame;
  const InkParams& ink = frame.settings.ink;
  if (!ink.enabled || !(ink.width > 0)) return opaque(g.tone);
  const Vec2 c{(x + 0.5) / ctx.rays.scale, (y + 0.5) / ctx.rays.scale};
  double nearest2 = std::numeric_limits<double>::infinity();
  for (int e = g.edgeBegin; e < g.edgeEnd; ++e) {
    const Edge& edge = frame.edges[e];
    if (!frame.inFront[edge.a] || !frame.inFront[edge.b]) continue;
    nearest2 =
        std::min(nearest2, squaredDistanceToSegment(c, frame.screen[edge.a], frame.screen[edge.b]));
  }
  const double nearest = std::sqrt(nearest2);
  const float cover = float(std::clamp((ink.width - nearest) * ctx.rays.scale + 0.5, 0.0, 1.0));
  Rgba out;
  for (int k = 0; k < 3; ++k) out.v[k] = g.tone[k] + (ink.colour[k] - g.tone[k]) * cover;
  out.v[3] = 1.0f;
  return out;
}

Rgba shadeKey(const Context& ctx, int key, int x, int y, Sample centre, Sample own, int* excluded,
              int excludedCount) {
  if (key < 0) return backgroundAt(ctx, x, y);
  const FaceGroup& g = ctx.frame.groups[key];
  if (g.kind == kFaceFront) return shadeFront(ctx, g, x, y, centre, own, excluded, excludedCount);
  return shadeSide(ctx, g, x, y);
}

// A pixel is on an edge when one of its 4 neighbours' centres sees another face: a straight edge
// through the pixel always separates its centre from one of theirs.
bool onEdge(const Context& ctx, int x, int y) {
  const int k = ctx.centres.key(x, y);
  return ctx.centres.key(x - 1, y) != k || ctx.centres.key(x + 1, y) != k ||
         ctx.centres.key(x, y - 1) != k || ctx.centres.key(x, y + 1) != k;
}

// The edge samples of pixel (x, y) as one packet: the same packet whatever the window.
void traceEdgeSamples(const Context& ctx, int x, int y, int n, Sample* samples, int* keys) {
  const int(*pattern)[2] = samplePattern(n);
  RayPacket packet;
  packet.count = n;
  std::copy(ctx.origin, ctx.origin + 3, packet.origin);
  bool ground[kMaxPacket];
  for (int s = 0; s < n; ++s) {
    samples[s] = {x + 0.5 + pattern[s][0] / 16.0, y + 0.5 + pattern[s][1] / 16.0};
    const Vec3 d = ctx.rays.direction(samples[s].px, samples[s].py);
    packet.tfar[s] = float(ctx.rays.groundDistance(d, ground[s]));
    packet.dx[s] = float(d.x), packet.dy[s] = float(d.y), packet.dz[s] = float(d.z);
  }
  int prim[kMaxPacket];
  std::fill(prim, prim + n, kNoHit);
  if (ctx.centres.traced(x, y)) ctx.frame.bvh.intersect(packet, true, prim);
  for (int s = 0; s < n; ++s) keys[s] = keyOfHit(ctx.frame, prim[s], ground[s]);
}

// A pixel on an edge: its edge samples, then each face group seen, in order of first sample,
// shaded once and weighted by its share of the samples. Kept out of line: most pixels are not
// on an edge, and this frame is large.
[[gnu::noinline]] Rgba shadeEdgePixel(const Context& ctx, int x, int y) {
  const int n = ctx.frame.settings.edgeSamples;
  Sample samples[kMaxSamples];
  int keys[kMaxSamples];
  samples[0] = {x + 0.5, y + 0.5};
  keys[0] = ctx.centres.key(x, y);
  traceEdgeSamples(ctx, x, y, n, samples + 1, keys + 1);

  Rgba sum;
  bool done[kMaxSamples] = {};
  const float weight = 1.0f / float(n + 1);
  int excluded[kMaxBehind];
  for (int s = 0; s <= n; ++s) {
    if (done[s]) continue;
    int count = 0;
    for (int t = s; t <= n; ++t) {
      if (keys[t] == keys[s]) done[t] = true, ++count;
    }
    const Rgba c = shadeKey(ctx, keys[s], x, y, samples[0], samples[s], excluded, 0);
    for (int k = 0; k < 4; ++k) sum.v[k] += c.v[k] * (weight * float(count));
  }
  return sum;
}

void shadeRow(const Context& ctx, const PixelRect& window, int y, const ImageView& out) {
  const bool edges = ctx.frame.settings.edgeSamples > 0;
  for (int x = window.x1; x < window.x2; ++x) {
    const int key = ctx.centres.key(x, y);
    Rgba c;
    if (edges && onEdge(ctx, x, y)) {
      c = shadeEdgePixel(ctx, x, y);
    } else if (key < 0) {  // most of the frame
      c = backgroundAt(ctx, x, y);
    } else {
      const Sample centre{x + 0.5, y + 0.5};
      int excluded[kMaxBehind];
      c = shadeKey(ctx, key, x, y, centre, centre, excluded, 0);
    }
    std::copy(c.v, c.v + 4, out.at(x, y));
  }
}

}  // namespace

void shadeWindow(const FractureFrame& frame, const CentreSamples& centres, const PixelRect& window,
                 double scale, int threads, const ImageView& out) {
  const Context ctx{frame,
                    centres,
                    {frame.camera, scale},
                    {float(frame.camera.position.x), float(frame.camera.position.y),
                     float(frame.camera.position.z)}};
  parallelFor(window.height(), threads,
              [&](int row) { shadeRow(ctx, window, window.y1 + row, out); });
}

}  // namespace crackfx::render

namespace crackfx {
namespace {

// Images must be at image pixels for this scale (one pixel of rounding either way).
Status checkImageSize(const Image& image, const Camera& camera, double scale, const char* what) {
  const double w = camera.frameWidth * scale, h = camera.frameHeight * scale;
  if (std::fabs(image.width - w) <= 1.0 && std::fabs(image.height - h) <= 1.0) return {};
  return Status::error("fracture render: the " + std::string(what) + " is " +
                       std::to_string(image.width) + "x" + std::to_string(image.height) +
                       " pixels, not the frame at render scale " + std::to_string(scale));
}

Status checkImages(const FractureFrame& frame, double scale) {
  if (Status s = checkImageSize(*frame.background, frame.camera, scale, "background"); !s) {
    return s;
  }
  for (int l = 0; l < kLayerCount; ++l) {
    const std::string what = std::string(layerName(l)) + " texture";
    if (frame.texture[l] == nullptr) continue;
    if (Status s = checkImageSize(*frame.texture[l], frame.camera, scale, what.c_str()); !s) {
      return s;
    }
  }
  return {};
}

}  // namespace

Status renderFractureFrame(const FractureFrame& frame, const PixelRect& window, double scale,
                           int threads, const ImageView& out) {
  if (!(scale > 0.0 && scale <= 64.0)) {
    return Status::error("fracture render: the render scale must be above 0 (at most 64)");
  }
  if (out.data == nullptr || out.channels != 4 || !(out.bounds.intersect(window) == window)) {
    return Status::error("fracture render: the output image does not cover the render window");
  }
  if (Status s = checkImages(frame, scale); !s) return s;
  if (window.empty()) return Status::success();
  render::CentreSamples centres;
  render::traceCentres(frame, window, scale, threads, centres);
  render::shadeWindow(frame, centres, window, scale, threads, out);
  return Status::success();
}

Status renderFracture(const FractureScene& scene, const std::vector<Pose>& poses,
                      const RenderSettings& settings, const PixelRect& window, double scale,
                      int threads, const ImageView& out) {
  std::shared_ptr<const FractureFrame> frame;
  if (Status s = prepareFractureFrame(scene, poses, settings, frame); !s) return s;
  return renderFractureFrame(*frame, window, scale, threads, out);
}

}  // namespace crackfx
