// shadeWindow: how each pixel looks, from what its centre sees (render_trace.cpp).
//
// Per pixel: if its 4 neighbours see its face group and its shadow band, it is shaded once;
// otherwise it takes `edgeSamples` more samples at fixed sub-pixel positions (one packet per
// pixel; at most 4 on a shadow edge alone, which needs no packet) with their shadow rays, and
// each (face group, band) seen is shaded once, weighted by its share of the samples. The geometric
// outputs (IdColour, Id, Depth, Motion) look only at face groups, so they never depend on whether
// shadows were traced.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "crackfx/parallel.h"
#include "crackfx/rng.h"
#include "render/render_passes.h"
#include "render/render_shade.h"
#include "render/render_shadow.h"

namespace crackfx::render {
namespace {

constexpr int kMaxBehind = 3;          // layers seen through a partly transparent front face
constexpr int kMaxSamples = 1 + 16;    // centre + edge samples
constexpr int kShadowEdgeSamples = 4;  // at most, in a pixel on a shadow edge only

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
  const PosedScene& frame;
  const CentreSamples& centres;
  const Outputs& outputs;
  PixelRays rays;
  float origin[3];  // the camera, for Embree
  bool shaded;      // Beauty, Fragments or Shadow wanted
  bool geometric;   // IdColour, Id, Depth or Motion wanted
  // The front faces' textures; for the Coverage output the coverage textures, and then
  // `coverage`: black sides, no outline, no shadows (as a render with those settings).
  const Image* const* textures;
  bool coverage;
};

struct Rgba {
  float v[4] = {0, 0, 0, 0};
};

// Pixel (x, y) of `image` (inside it), or of `patch` where that covers it.
const float* patched(const Image& image, const Image* patch, int x, int y) {
  if (patch != nullptr && patch->covers(x, y)) return patch->atFrame(x, y);
  return image.at(x, y);
}

// The background, crossfaded from the painted one (whose bits it is at fade 0).
Rgba backgroundAt(const Context& ctx, int x, int y) {
  const PosedScene& f = ctx.frame;
  const Image& bg = *f.background;
  Rgba c;
  if (x < 0 || y < 0 || x >= bg.width || y >= bg.height) return c;
  const float* b = patched(bg, f.backgroundPatch, x, y);
  if (f.paintedBackground == nullptr) {
    std::copy(b, b + 4, c.v);
    return c;
  }
  const float fade = f.backgroundFade;
  const float* p = patched(*f.paintedBackground, f.paintedPatch, x, y);
  for (int k = 0; k < 4; ++k) c.v[k] = fade > 0.0f ? p[k] + (b[k] - p[k]) * fade : p[k];
  return c;
}

// The background under a ground shadow of opacity `s`: a black layer composited over it.
Rgba shadowedBackground(const Context& ctx, int x, int y, float s) {
  Rgba c = backgroundAt(ctx, x, y);
  for (int k = 0; k < 3; ++k) c.v[k] *= 1.0f - s;
  c.v[3] = s + c.v[3] * (1.0f - s);
  return c;
}

// How much a face or the ground is darkened in shadow band `band`.
float shadowOpacity(const Context& ctx, int band) {
  return ctx.frame.shadow.darkness * shadowLevel(ctx.frame.shadow, band);
}

// A sample: an image-pixel position of the pixel being shaded.
struct Sample {
  double px, py;
};

// Sample s of a pattern in pixel (x, y).
Sample subSample(int x, int y, const int (*pattern)[2], int s) {
  return {x + 0.5 + pattern[s][0] / 16.0, y + 0.5 + pattern[s][1] / 16.0};
}

// What one sample sees, front to back: the fragments' colour (premultiplied, composited front
// over back), how much of what lies beyond them shows through, and what that is.
struct Shaded {
  Rgba colour;
  float transmit = 1.0f;
  bool ground = false;  // beyond is the ground, at shadow `level`; else the plain background
  float level = 0.0f;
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

// The shadow band of what `key` shows through `s` (a sample behind a transparent front face).
int bandBehind(const Context& ctx, int key, Sample s, int x, int y) {
  if (ctx.coverage) return 0;
  const RayMask rays = shadowRaysOf(ctx.frame, ctx.centres, key, x, y);
  if (rays == 0) return 0;
  return shadowBandAt(ctx.frame, surfaceOrigin(ctx.frame, key, ctx.rays.direction(s.px, s.py)),
                      rays);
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

Shaded shadeKey(const Context& ctx, int key, int band, int x, int y, Sample centre, Sample own,
                int* excluded, int excludedCount);

Shaded opaque(const float* rgb) {
  Shaded l;
  std::copy(rgb, rgb + 3, l.colour.v);
  l.colour.v[3] = 1.0f;
  l.transmit = 0.0f;
  return l;
}

constexpr float kBlack[3] = {0.0f, 0.0f, 0.0f};

// A front face: its layer's texture where this point was at rest (darkened where the face is in
// shadow), over what lies behind it. Shaded through the pixel centre (so that at rest every face
// gives the plate's own pixel), or through the face's own sample when the centre does not meet
// its plane.
Shaded shadeFront(const Context& ctx, const FaceGroup& g, int band, int x, int y, Sample centre,
                  Sample own, int* excluded, int excludedCount) {
  const FragmentState& f = ctx.frame.fragments[g.fragment];
  Vec2 rest;
  Sample through = centre;
  if (!restPosition(ctx, g, centre, rest)) {
    through = own;
    if (!restPosition(ctx, g, own, rest)) return opaque(g.tone);
  }
  Shaded out;
  Rgba& c = out.colour;
  // The origin is an integer: subtracting it changes neither the bilinear weights nor the texels.
  const Image& texture = *ctx.textures[f.layer];
  sampleBilinear(texture, rest.x * ctx.rays.scale - texture.x0,
                 rest.y * ctx.rays.scale - texture.y0, c.v);
  if (band > 0) {
    const float keep = 1.0f - shadowOpacity(ctx, band);
    for (int k = 0; k < 3; ++k) c.v[k] *= keep;
  }
  const float coverage = c.v[3];
  out.transmit = 1.0f - coverage;
  if (coverage >= 1.0f) {
    out.transmit = 0.0f;
    return out;
  }
  if (excludedCount >= kMaxBehind) return out;  // beyond: the plain background
  excluded[excludedCount] = g.fragment;
  const int key = keyBehind(ctx, through, excluded, excludedCount + 1);
  const int behindBand = bandBehind(ctx, key, through, x, y);
  const Shaded behind =
      shadeKey(ctx, key, behindBand, x, y, through, through, excluded, excludedCount + 1);
  for (int k = 0; k < 4; ++k) c.v[k] += out.transmit * behind.colour.v[k];
  out.transmit *= behind.transmit;
  out.ground = behind.ground;
  out.level = behind.level;
  return out;
}

// A side or back face's colour in its light band: its tone, or with a side texture the
// texture where the point seen through `s` was at rest, over the tone by the texture's alpha.
void sideTone(const Context& ctx, const FaceGroup& g, Sample s, float tone[3]) {
  std::copy(g.tone, g.tone + 3, tone);
  const Image* texture = ctx.frame.sideTexture[ctx.frame.fragments[g.fragment].layer];
  Vec2 rest;
  if (texture == nullptr || !restPosition(ctx, g, s, rest)) return;
  float c[4];
  sampleBilinear(*texture, rest.x * ctx.rays.scale - texture->x0,
                 rest.y * ctx.rays.scale - texture->y0, c);
  for (int k = 0; k < 3; ++k) tone[k] = c[k] * g.light + (1.0f - c[3]) * tone[k];
}

// A side or back face: its banded tone (darkened where in shadow), inked within the outline's
// width of its edges.
Shaded shadeSide(const Context& ctx, const FaceGroup& g, int band, int x, int y, Sample own) {
  if (ctx.coverage) return opaque(kBlack);
  float tone[3];
  sideTone(ctx, g, own, tone);
  if (band > 0) {
    const float keep = 1.0f - shadowOpacity(ctx, band);
    for (float& t : tone) t *= keep;
  }
  const PosedScene& frame = ctx.frame;
  const OutlineParams& outline = frame.settings.outline;
  if (!outline.enabled || !(outline.width > 0)) return opaque(tone);
  const Vec2 c{(x + 0.5) / ctx.rays.scale, (y + 0.5) / ctx.rays.scale};
  double nearest2 = std::numeric_limits<double>::infinity();
  for (int e = g.edgeBegin; e < g.edgeEnd; ++e) {
    const Edge& edge = frame.edges[e];
    if (!frame.inFront[edge.a] || !frame.inFront[edge.b]) continue;
    nearest2 =
        std::min(nearest2, squaredDistanceToSegment(c, frame.screen[edge.a], frame.screen[edge.b]));
  }
  const double nearest = std::sqrt(nearest2);
  const float cover = float(std::clamp((outline.width - nearest) * ctx.rays.scale + 0.5, 0.0, 1.0));
  float inked[3];
  for (int k = 0; k < 3; ++k) inked[k] = tone[k] + (outline.colour[k] - tone[k]) * cover;
  return opaque(inked);
}

Shaded shadeKey(const Context& ctx, int key, int band, int x, int y, Sample centre, Sample own,
                int* excluded, int excludedCount) {
  if (key < 0) {
    Shaded l;
    l.ground = key == kKeyGround;
    l.level = l.ground ? shadowLevel(ctx.frame.shadow, band) : 0.0f;
    return l;
  }
  const FaceGroup& g = ctx.frame.groups[key];
  if (g.kind == kFaceFront) {
    return shadeFront(ctx, g, band, x, y, centre, own, excluded, excludedCount);
  }
  return shadeSide(ctx, g, band, x, y, own);
}

// The shaded outputs of one pixel, summed over its samples.
struct Shade {
  Rgba beauty, fragments;
  float shadowSum = 0, seenSum = 0;  // the Shadow output is shadowSum / seenSum

  void add(const Context& ctx, const Shaded& l, int x, int y, float weight) {
    Rgba behind;
    if (ctx.outputs.targets.beauty.data != nullptr) {
      behind = l.ground ? shadowedBackground(ctx, x, y, ctx.frame.shadow.darkness * l.level)
                        : backgroundAt(ctx, x, y);
    }
    for (int k = 0; k < 4; ++k) {
      fragments.v[k] += weight * l.colour.v[k];
      beauty.v[k] += weight * (l.colour.v[k] + l.transmit * behind.v[k]);
    }
    if (l.ground) shadowSum += weight * l.transmit * l.level;
    seenSum += weight * l.transmit;
  }
};

// The edge samples of pixel (x, y): positions and keys as one packet, the same packet whatever
// the window.
void traceEdgeSamples(const Context& ctx, int x, int y, int n, Sample* samples, int* keys) {
  const int(*pattern)[2] = samplePattern(n);
  RayPacket packet;
  packet.count = n;
  std::copy(ctx.origin, ctx.origin + 3, packet.origin);
  bool ground[kMaxPacket];
  for (int s = 0; s < n; ++s) {
    samples[s] = subSample(x, y, pattern, s);
    const Vec3 d = ctx.rays.direction(samples[s].px, samples[s].py);
    packet.tfar[s] = float(ctx.rays.groundDistance(d, ground[s]));
    packet.dx[s] = float(d.x), packet.dy[s] = float(d.y), packet.dz[s] = float(d.z);
  }
  int prim[kMaxPacket];
  std::fill(prim, prim + n, kNoHit);
  if (ctx.centres.traced(x, y)) ctx.frame.bvh.intersect(packet, true, prim);
  for (int s = 0; s < n; ++s) keys[s] = keyOfHit(ctx.frame, prim[s], ground[s]);
}

// The edge samples' shadow bands. A light direction blocked alike at the centres of this pixel
// and of those of its 4 neighbours that see the same surface is taken as blocked alike across
// the pixel (a shadow outline crossing the pixel would separate two of them, as for geometric
// edges); the others are traced, one packet per direction over the samples that need it.
void traceEdgeBands(const Context& ctx, int x, int y, int n, const Sample* samples, const int* keys,
                    std::uint8_t* bands) {
  constexpr int kNx[5] = {0, -1, 1, 0, 0}, kNy[5] = {0, 0, 0, -1, 1};
  const CentreSamples& c = ctx.centres;
  ShadowOrigin origins[kMaxPacket];
  RayMask cast[kMaxPacket], todo[kMaxPacket], blocked[kMaxPacket];
  for (int s = 0; s < n; ++s) {
    blocked[s] = todo[s] = 0;
    cast[s] = shadowRaysOf(ctx.frame, c, keys[s], x, y);
    if (cast[s] == 0) continue;
    RayMask agreed = cast[s], value = 0;
    bool seen = false;
    for (int k = 0; k < 5; ++k) {
      if (c.key(x + kNx[k], y + kNy[k]) != keys[s]) continue;
      const RayMask m = c.blockedAt(x + kNx[k], y + kNy[k]);
      if (seen) agreed &= RayMask(~(m ^ value));
      value = seen ? value : m;
      seen = true;
    }
    if (!seen) agreed = 0;
    blocked[s] = value & agreed;
    todo[s] = cast[s] & RayMask(~agreed);
    if (todo[s] != 0) {
      origins[s] =
          surfaceOrigin(ctx.frame, keys[s], ctx.rays.direction(samples[s].px, samples[s].py));
    }
  }
  traceBlocked(ctx.frame, origins, todo, n, blocked);
  for (int s = 0; s < n; ++s) {
    bands[s] = cast[s] != 0 ? bandOf(ctx.frame.shadow, cast[s], blocked[s]) : 0;
  }
}

// The samples of one pixel: its centre, then its edge samples if it is on an edge.
struct PixelSamples {
  int count = 1;
  bool geometricEdge = false;  // a 4-neighbour sees another face group
  Sample at[kMaxSamples];
  int keys[kMaxSamples];
  std::uint8_t bands[kMaxSamples];
};

// A pixel is on an edge when one of its 4 neighbours' centres sees another face (or another
// shadow band): a straight edge through the pixel always separates its centre from one of
// theirs.
bool differs(const CentreSamples& c, int x, int y, int dx, int dy) {
  return c.key(x + dx, y + dy) != c.key(x, y);
}
bool bandDiffers(const CentreSamples& c, int x, int y, int dx, int dy) {
  return c.band(x + dx, y + dy) != c.band(x, y);
}

// The pixel's centre alone.
PixelSamples centreSample(const CentreSamples& c, int x, int y) {
  PixelSamples p;
  p.at[0] = {x + 0.5, y + 0.5};
  p.keys[0] = c.key(x, y);
  p.bands[0] = std::uint8_t(c.band(x, y));
  return p;
}

PixelSamples pixelSamples(const Context& ctx, int x, int y) {
  const CentreSamples& c = ctx.centres;
  PixelSamples p = centreSample(c, x, y);
  const int n = ctx.frame.settings.edgeSamples;
  if (n == 0) return p;
  p.geometricEdge = differs(c, x, y, -1, 0) || differs(c, x, y, 1, 0) || differs(c, x, y, 0, -1) ||
                    differs(c, x, y, 0, 1);
  const bool shadowEdge = c.shadows && (bandDiffers(c, x, y, -1, 0) || bandDiffers(c, x, y, 1, 0) ||
                                        bandDiffers(c, x, y, 0, -1) || bandDiffers(c, x, y, 0, 1));
  if (!p.geometricEdge && !shadowEdge) return p;
  if (p.geometricEdge) {
    p.count = n + 1;
    traceEdgeSamples(ctx, x, y, n, p.at + 1, p.keys + 1);
  } else {
    // Only a shadow edge: as for any pixel inside a face, every sample sees its face. Band
    // outlines are soft by design; 4 samples antialias them well at half the shadow rays.
    const int m = std::min(n, kShadowEdgeSamples);
    p.count = m + 1;
    const int(*pattern)[2] = samplePattern(m);
    for (int s = 1; s <= m; ++s) {
      p.at[s] = subSample(x, y, pattern, s - 1);
      p.keys[s] = p.keys[0];
    }
  }
  if (c.shadows) {
    traceEdgeBands(ctx, x, y, p.count - 1, p.at + 1, p.keys + 1, p.bands + 1);
  } else {
    std::fill(p.bands + 1, p.bands + p.count, 0);
  }
  return p;
}

// Each (face group, band) seen, in order of first sample, shaded once and weighted by its share
// of the samples.
Shade shadeSamples(const Context& ctx, const PixelSamples& p, int x, int y) {
  Shade shade;
  int excluded[kMaxBehind];
  bool done[kMaxSamples] = {};
  const float weight = 1.0f / float(p.count);
  for (int s = 0; s < p.count; ++s) {
    if (done[s]) continue;
    int count = 0;
    for (int t = s; t < p.count; ++t) {
      if (p.keys[t] == p.keys[s] && p.bands[t] == p.bands[s]) done[t] = true, ++count;
    }
    const Shaded l = shadeKey(ctx, p.keys[s], p.bands[s], x, y, p.at[0], p.at[s], excluded, 0);
    shade.add(ctx, l, x, y, weight * float(count));
  }
  return shade;
}

void writeShaded(const Context& ctx, const Shade& shade, int x, int y) {
  const RenderTargets& t = ctx.outputs.targets;
  if (t.beauty.data != nullptr) std::copy(shade.beauty.v, shade.beauty.v + 4, t.beauty.at(x, y));
  if (t.fragments.data != nullptr) {
    std::copy(shade.fragments.v, shade.fragments.v + 4, t.fragments.at(x, y));
  }
  if (t.shadow.data != nullptr) {
    const float m = shade.seenSum > 0 ? shade.shadowSum / shade.seenSum : 0.0f;
    std::fill(t.shadow.at(x, y), t.shadow.at(x, y) + t.shadow.channels, m);
  }
}

// The geometric outputs: the fragments' coverage by id colour, and the front-most sample's id,
// depth and motion. Over all samples on a geometric edge, else the centre alone.
void writeGeometric(const Context& ctx, const PixelSamples& p, int x, int y) {
  const int count = p.geometricEdge ? p.count : 1;
  const RenderTargets& t = ctx.outputs.targets;
  if (t.idColour.data != nullptr) {
    Rgba sum;
    bool done[kMaxSamples] = {};
    for (int s = 0; s < count; ++s) {
      if (done[s] || p.keys[s] < 0) continue;
      int n = 0;
      for (int u = s; u < count; ++u) {
        if (p.keys[u] == p.keys[s]) done[u] = true, ++n;
      }
      const float share = float(n) / float(count);
      float rgb[3];
      fragmentIdColour(ctx.frame.fragments[ctx.frame.groups[p.keys[s]].fragment].pieceId, rgb);
      for (int k = 0; k < 3; ++k) sum.v[k] += share * rgb[k];
      sum.v[3] += share;
    }
    std::copy(sum.v, sum.v + 4, t.idColour.at(x, y));
  }
  if (t.id.data == nullptr && t.depth.data == nullptr && t.motion.data == nullptr) return;
  int front = 0;
  double nearest = std::numeric_limits<double>::infinity();
  Vec3 frontDirection = ctx.rays.direction(p.at[0].px, p.at[0].py);
  for (int s = 0; s < count; ++s) {
    const Vec3 d = ctx.rays.direction(p.at[s].px, p.at[s].py);
    const double depth = keyDepth(ctx.frame, p.keys[s], d);
    if (depth < nearest) front = s, nearest = depth, frontDirection = d;
  }
  const int key = p.keys[front];
  if (t.id.data != nullptr) {
    *t.id.at(x, y) =
        key >= 0 ? float(ctx.frame.fragments[ctx.frame.groups[key].fragment].pieceId) : -1;
  }
  if (t.depth.data != nullptr) *t.depth.at(x, y) = float(nearest);
  if (t.motion.data != nullptr) {
    float* m = t.motion.at(x, y);
    m[0] = m[1] = 0.0f;
    if (key < 0) return;
    const Camera& cam = ctx.frame.camera;
    const Vec3 now = cam.position + frontDirection * nearest;
    const FragmentMotion& fm = (*ctx.outputs.motion)[ctx.frame.groups[key].fragment];
    const Vec3 moved = rotate(fm.rotation, now - fm.from) + fm.to;
    if (!(cam.depth(moved) > 1e-4)) return;  // gone behind the camera: no screen velocity
    const Vec2 move = cam.project(moved) - cam.project(now);
    m[0] = float(move.x / ctx.outputs.motionFrames);
    m[1] = float(move.y / ctx.outputs.motionFrames);
  }
}

// writeGeometric for a run of plain background pixels (their centres alone, each seeing the
// ground or the sky): the same values, without a sample set per pixel.
void writeGeometricBackground(const Context& ctx, int x1, int x2, int y) {
  const RenderTargets& t = ctx.outputs.targets;
  if (t.idColour.data != nullptr) {
    std::fill(t.idColour.at(x1, y), t.idColour.at(x1, y) + std::size_t(x2 - x1) * 4, 0.0f);
  }
  for (int x = x1; x < x2; ++x) {
    if (t.id.data != nullptr) *t.id.at(x, y) = -1.0f;
    if (t.depth.data != nullptr) {
      const Vec3 d = ctx.rays.direction(x + 0.5, y + 0.5);
      const double depth = keyDepth(ctx.frame, ctx.centres.key(x, y), d);
      *t.depth.at(x, y) = float(depth < std::numeric_limits<double>::infinity()
                                    ? depth
                                    : std::numeric_limits<double>::infinity());
    }
    if (t.motion.data != nullptr) {
      float* m = t.motion.at(x, y);
      m[0] = m[1] = 0.0f;
    }
  }
}

// Where the run of pixels from (x, y) that show the background as it is ends (x when (x, y) is
// not one of them), at most x2: a plain pixel's centre sees the ground or the sky unshadowed, and
// it takes no edge samples (pixelSamples would give that centre alone). Read along the row of
// the centre samples, the rows above and below a stride away.
int plainBackgroundEnd(const Context& ctx, int x, int x2, int y) {
  const CentreSamples& c = ctx.centres;
  const std::ptrdiff_t stride = c.apron.width();
  const std::size_t at = c.index(x, y);
  const int* keys = c.keys.get() + at;
  const std::uint16_t* shade = c.shadows ? c.shade.get() + at : nullptr;
  const bool edges = ctx.frame.settings.edgeSamples != 0;
  constexpr std::uint16_t kBanded = 1u << CentreSamples::kBandShift;  // band 1 and over
  int n = 0;
  for (; x + n < x2; ++n) {
    const int* k = keys + n;
    const int key = *k;
    if (key >= 0 || (shade != nullptr && shade[n] >= kBanded)) break;
    if (!edges) continue;
    if (k[-1] != key || k[1] != key || k[-stride] != key || k[stride] != key) break;
    if (shade == nullptr) continue;
    const std::uint16_t* s = shade + n;
    if (s[-1] >= kBanded || s[1] >= kBanded || s[-stride] >= kBanded || s[stride] >= kBanded) {
      break;
    }
  }
  return x + n;
}

// The shaded outputs of the plain background pixels [x1, x2) of row y: what shadeRow writes for
// each of them (Beauty the background, Fragments and Shadow 0), a run at a time.
void writeBackgroundRun(const Context& ctx, int x1, int x2, int y) {
  const RenderTargets& t = ctx.outputs.targets;
  if (t.beauty.data != nullptr) {
    const PosedScene& f = ctx.frame;
    const Image& bg = *f.background;
    if (f.paintedBackground == nullptr && y >= 0 && y < bg.height && x1 >= 0 && x2 <= bg.width) {
      // The background's row, and the patch's where it covers the run.
      int p1 = x2, p2 = x2;
      const Image* patch = f.backgroundPatch;
      if (patch != nullptr && y >= patch->y0 && y < patch->y0 + patch->height) {
        p1 = std::clamp(patch->x0, x1, x2);
        p2 = std::clamp(patch->x0 + patch->width, x1, x2);
      }
      auto copy = [&](const float* from, int a, int b) {
        if (b > a) std::memcpy(t.beauty.at(a, y), from, std::size_t(b - a) * 4 * sizeof(float));
      };
      copy(bg.at(x1, y), x1, p1);
      if (p2 > p1) copy(patch->atFrame(p1, y), p1, p2);
      copy(bg.at(p2, y), p2, x2);
    } else {
      for (int x = x1; x < x2; ++x) {
        const Rgba c = backgroundAt(ctx, x, y);
        std::copy(c.v, c.v + 4, t.beauty.at(x, y));
      }
    }
  }
  if (t.fragments.data != nullptr) {
    std::fill(t.fragments.at(x1, y), t.fragments.at(x1, y) + std::size_t(x2 - x1) * 4, 0.0f);
  }
  if (t.shadow.data != nullptr) {
    std::fill(t.shadow.at(x1, y),
              t.shadow.at(x1, y) + std::size_t(x2 - x1) * std::size_t(t.shadow.channels), 0.0f);
  }
}

// The samples a render without shadows takes where `p` are the samples of one with them: the
// same on a geometric edge (the same packet), else the centre alone; no shadow bands.
PixelSamples unshadowed(const PixelSamples& p) {
  PixelSamples q = p;
  if (!q.geometricEdge) q.count = 1;
  std::fill(q.bands, q.bands + q.count, std::uint8_t(0));
  return q;
}

void shadePixel(const Context& ctx, const PixelSamples& p, int x, int y) {
  Shade shade;
  if (p.count == 1 && p.keys[0] < 0 && p.bands[0] == 0) {
    if (!ctx.coverage) shade.beauty = backgroundAt(ctx, x, y);  // the background as is
    shade.seenSum = 1.0f;
  } else {
    shade = shadeSamples(ctx, p, x, y);
  }
  writeShaded(ctx, shade, x, y);
}

// `coverage`: the Coverage output's context, shaded from the same samples (null when not wanted).
void shadeRow(const Context& ctx, const Context* coverage, const PixelRect& window, int y) {
  for (int x = window.x1; x < window.x2; ++x) {
    const int end = ctx.shaded || ctx.geometric ? plainBackgroundEnd(ctx, x, window.x2, y) : x;
    if (end > x) {
      if (ctx.shaded) writeBackgroundRun(ctx, x, end, y);
      if (ctx.geometric) writeGeometricBackground(ctx, x, end, y);
      if (coverage != nullptr) writeBackgroundRun(*coverage, x, end, y);
      x = end - 1;
      continue;
    }
    const PixelSamples p = pixelSamples(ctx, x, y);
    if (ctx.shaded) shadePixel(ctx, p, x, y);
    if (ctx.geometric) writeGeometric(ctx, p, x, y);
    if (coverage != nullptr) shadePixel(*coverage, unshadowed(p), x, y);
  }
}

}  // namespace

void shadeWindow(const PosedScene& frame, const CentreSamples& centres, const PixelRect& window,
                 double scale, int threads, const Outputs& outputs) {
  const RenderTargets& t = outputs.targets;
  const Context ctx{frame,
                    centres,
                    outputs,
                    {frame.camera, scale},
                    {float(frame.camera.position.x), float(frame.camera.position.y),
                     float(frame.camera.position.z)},
                    outputs.shaded(),
                    t.idColour.data != nullptr || t.id.data != nullptr || t.depth.data != nullptr ||
                        t.motion.data != nullptr,
                    frame.texture,
                    false};
  // The Coverage output: the Fragments output of a context of its own, which shades the samples
  // of `ctx` or, when nothing else is wanted, takes them itself.
  Outputs coverageOutputs;
  coverageOutputs.targets.fragments = t.coverage;
  const Context coverage{frame,
                         centres,
                         coverageOutputs,
                         ctx.rays,
                         {ctx.origin[0], ctx.origin[1], ctx.origin[2]},
                         true,
                         false,
                         frame.coverageTexture,
                         true};
  const bool alone = !ctx.shaded && !ctx.geometric;
  const Context& first = alone ? coverage : ctx;
  const Context* second = t.coverage.data != nullptr && !alone ? &coverage : nullptr;
  if (alone && t.coverage.data == nullptr) return;
  parallelFor(window.height(), threads,
              [&](int row) { shadeRow(first, second, window, window.y1 + row); });
}

}  // namespace crackfx::render

namespace crackfx {

void fragmentIdColour(std::uint32_t pieceId, float rgb[3]) {
  // A fixed key: the colours are part of the output format, never to change.
  const std::uint64_t h = hashKey(0x1d, 0x636f6c6f7572ull, pieceId);
  for (int k = 0; k < 3; ++k) rgb[k] = 0.1f + 0.8f * float((h >> (16 * k)) & 0xffff) / 65535.0f;
}

}  // namespace crackfx
