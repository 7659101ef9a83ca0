#include "render/render_test_scene.h"

#include <algorithm>
#include <cmath>

#include "crackfx/rng.h"
#include "render/render_shade.h"

namespace crackfx::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 onDepthPlane(const Camera& camera, Vec2 canonical, double depth) {
  const Ray r = camera.ray(canonical);
  return r.origin + r.direction * (depth / dot(r.direction, camera.forward));
}

// Keeps the part of a convex polygon where dot(p, n) <= c.
Ring clipHalfPlane(const Ring& ring, Vec2 n, double c) {
  Ring out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
    const double da = dot(a, n) - c, db = dot(b, n) - c;
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

}  // namespace

RenderParams renderParamsWithShadows(double darkness) {
  RenderParams s = defaultRenderParams();
  s.light.shadowDarkness = darkness;
  return s;
}

Camera makeTestCamera(int frameWidth, int frameHeight, double fovDegrees, double height,
                      double pitchDegrees) {
  Camera c;
  c.frameWidth = frameWidth;
  c.frameHeight = frameHeight;
  c.focal = 0.5 * frameWidth / std::tan(0.5 * fovDegrees * kPi / 180.0);
  c.position = {0, height, 0};
  const double p = pitchDegrees * kPi / 180.0;
  c.right = {1, 0, 0};
  c.forward = {0, -std::sin(p), -std::cos(p)};
  c.up = {0, std::cos(p), -std::sin(p)};
  return c;
}

Fragment extrudeOutline(const Camera& camera, const Ring& outline, double depth, double thickness,
                        int id, int layer) {
  const int n = int(outline.size());
  std::vector<Vec3> world;
  for (const Vec2& p : outline) world.push_back(onDepthPlane(camera, p, depth));
  for (int i = 0; i < n; ++i) {
    world.push_back(camera.position + (world[i] - camera.position) * ((depth + thickness) / depth));
  }
  Vec3 centre;
  for (const Vec3& v : world) centre = centre + v * (1.0 / double(world.size()));

  Fragment f;
  f.id = id;
  f.pieceId = std::uint32_t(id);
  f.layer = layer;
  f.rest.translation = centre;
  for (const Vec3& v : world) f.vertices.push_back(v - centre);
  auto add = [&](int a, int b, int c, FaceKind kind) {
    f.triangles.push_back({a, b, c});
    f.faceKinds.push_back(kind);
  };
  // Fans: fine for the convex outlines used here.
  for (int i = 1; i + 1 < n; ++i) add(0, i, i + 1, kFaceFront);  // counter-clockwise: +z
  for (int i = 1; i + 1 < n; ++i) add(n, n + i + 1, n + i, kFaceBack);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    add(i, n + i, n + j, kFaceSide);
    add(i, n + j, j, kFaceSide);
  }
  f.sideColour[0] = 0.55f, f.sideColour[1] = 0.35f, f.sideColour[2] = 0.2f;
  return f;
}

std::vector<Fragment> voronoiSlab(const Camera& camera, const Ring& outline, int count,
                                  double depth, double thickness, std::uint64_t seed,
                                  std::vector<Ring>* cells) {
  Box2 box;
  for (const Vec2& p : outline) box.extend(p);
  const double w = box.max.x - box.min.x, h = box.max.y - box.min.y;
  // A jittered grid over the bounds, cut to the outline (which is convex).
  const double spacing = std::sqrt(w * h / count);
  std::vector<Vec2> sites;
  int index = 0;
  for (double y = box.min.y + 0.5 * spacing; y < box.max.y; y += spacing) {
    for (double x = box.min.x + 0.5 * spacing; x < box.max.x; x += spacing, ++index) {
      const Vec2 s{x + spacing * (uniform01(seed, kStreamDemo, 2 * index) - 0.5) * 0.8,
                   y + spacing * (uniform01(seed, kStreamDemo, 2 * index + 1) - 0.5) * 0.8};
      bool inside = true;
      for (std::size_t i = 0; i < outline.size() && inside; ++i) {
        inside = cross(outline[(i + 1) % outline.size()] - outline[i], s - outline[i]) > 0;
      }
      if (inside) sites.push_back(s);
    }
  }
  std::vector<Fragment> out;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    Ring cell = outline;
    for (std::size_t j = 0; j < sites.size() && cell.size() >= 3; ++j) {
      if (j == i) continue;
      const Vec2 n = sites[j] - sites[i];
      cell = clipHalfPlane(cell, n, dot(n, (sites[i] + sites[j]) * 0.5));
    }
    if (cell.size() < 3 || signedArea(cell) < 1.0) continue;
    Fragment f = extrudeOutline(camera, cell, depth, thickness, int(out.size()), 0);
    const float tint = float(uniform01(seed, kStreamDemo, 100000 + i));
    f.sideColour[0] = 0.45f + 0.2f * tint;
    f.sideColour[1] = 0.3f + 0.1f * tint;
    f.sideColour[2] = 0.18f;
    out.push_back(std::move(f));
    if (cells != nullptr) cells->push_back(cell);
  }
  return out;
}

std::vector<Pose> scatteredPoses(const std::vector<Fragment>& fragments, double progress,
                                 std::uint64_t seed) {
  std::vector<Pose> poses;
  for (const Fragment& f : fragments) {
    Rng rng(seed, kStreamSpin, std::uint64_t(f.id));
    const Vec3 axis = normalize({rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)});
    const double angle = progress * kPi * rng.range(0.3, 1.0);
    const Quat turn{std::cos(0.5 * angle), axis.x * std::sin(0.5 * angle),
                    axis.y * std::sin(0.5 * angle), axis.z * std::sin(0.5 * angle)};
    Pose p;
    p.rotation = multiply(turn, f.rest.rotation);
    const Vec3 r = f.rest.translation;
    p.translation = {r.x * (1 + 0.6 * progress) + rng.range(-0.1, 0.1) * progress,
                     std::max(r.y * (1 - progress * rng.range(0.5, 1.0)), 0.03),
                     r.z + rng.range(-0.4, 0.4) * progress};
    poses.push_back(p);
  }
  return poses;
}

Fragment makeBox(Vec3 half, int id, int layer) {
  Fragment f;
  f.id = id;
  f.pieceId = std::uint32_t(id);
  f.layer = layer;
  for (int i = 0; i < 8; ++i) {
    f.vertices.push_back(
        {i & 1 ? half.x : -half.x, i & 2 ? half.y : -half.y, i & 4 ? half.z : -half.z});
  }
  // Each face as a counter-clockwise quad seen from outside.
  const int faces[6][4] = {{4, 5, 7, 6}, {0, 2, 3, 1}, {1, 3, 7, 5},
                           {0, 4, 6, 2}, {2, 6, 7, 3}, {0, 1, 5, 4}};
  const FaceKind kinds[6] = {kFaceFront, kFaceBack, kFaceSide, kFaceSide, kFaceSide, kFaceSide};
  for (int q = 0; q < 6; ++q) {
    f.triangles.push_back({faces[q][0], faces[q][1], faces[q][2]});
    f.triangles.push_back({faces[q][0], faces[q][2], faces[q][3]});
    f.faceKinds.push_back(kinds[q]);
    f.faceKinds.push_back(kinds[q]);
  }
  f.sideColour[0] = 0.6f, f.sideColour[1] = 0.4f, f.sideColour[2] = 0.2f;
  return f;
}

Ring regularPolygon(Vec2 centre, double radius, int sides, double startDegrees) {
  Ring ring;
  for (int i = 0; i < sides; ++i) {
    const double a = (startDegrees + 360.0 * i / sides) * kPi / 180.0;
    ring.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
  return ring;
}

}  // namespace crackfx::render

namespace crackfx::render {
namespace {

// Premultiplied colour of the painted object at canonical point p (alpha 1): soft bands.
void objectColour(Vec2 p, Vec2 centre, float* rgba) {
  const double band = 0.5 + 0.5 * std::sin((p.y - centre.y) * 0.02 + std::sin(p.x * 0.01));
  rgba[0] = float(0.75 - 0.25 * band);
  rgba[1] = float(0.45 + 0.15 * band);
  rgba[2] = float(0.25 + 0.35 * band);
  rgba[3] = 1.0f;
}

}  // namespace

FractureScene TestShatter::view() const {
  FractureScene s;
  s.camera = &camera;
  s.fragments = &fragments;
  s.texture[0] = &texture;
  s.background = &background;
  return s;
}

TestShatter makeTestShatter(int frameWidth, int frameHeight, int count, std::uint64_t seed) {
  TestShatter t;
  t.camera = makeTestCamera(frameWidth, frameHeight, 40.0, 1.2, 5.0);
  const Vec2 centre{0.5 * frameWidth, 0.52 * frameHeight};
  const double radius = 0.366 * frameHeight;
  const Ring outline = regularPolygon(centre, radius, 14, 10);
  std::vector<Ring> cells;
  t.fragments = voronoiSlab(t.camera, outline, count, 4.0, 0.06, seed, &cells);

  // The background: sky above the horizon, a ground of stripes receding below it.
  const double horizon = t.camera.project(t.camera.position + Vec3{0, 0, -1e6}).y;
  t.background = Image(frameWidth, frameHeight, 4);
  for (int y = 0; y < frameHeight; ++y) {
    for (int x = 0; x < frameWidth; ++x) {
      float* p = t.background.at(x, y);
      if (y + 0.5 > horizon) {
        const float k = float((y + 0.5 - horizon) / (frameHeight - horizon + 1));
        p[0] = 0.45f + 0.2f * k, p[1] = 0.65f + 0.15f * k, p[2] = 0.9f;
      } else {
        const Ray r = t.camera.ray({x + 0.5, y + 0.5});
        const Vec3 g = r.origin + r.direction * (-r.origin.y / r.direction.y);
        const bool stripe = int(std::floor(g.z * 2.0)) % 2 == 0;
        p[0] = stripe ? 0.32f : 0.36f, p[1] = stripe ? 0.42f : 0.46f, p[2] = 0.25f;
      }
      p[3] = 1.0f;
    }
  }

  // The object: its antialiased outline, colour bands, and 2-pixel ink cracks along the cells.
  t.texture = Image(frameWidth, frameHeight, 4);
  Image crack(frameWidth, frameHeight, 1, 1e9f);
  for (const Ring& cell : cells) {
    for (std::size_t i = 0; i < cell.size(); ++i) {
      const Vec2 a = cell[i], b = cell[(i + 1) % cell.size()];
      const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - 3)));
      const int x1 = std::min(frameWidth - 1, int(std::ceil(std::max(a.x, b.x) + 3)));
      const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - 3)));
      const int y1 = std::min(frameHeight - 1, int(std::ceil(std::max(a.y, b.y) + 3)));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          float& d = *crack.at(x, y);
          d = std::min(d, float(distanceToSegment({x + 0.5, y + 0.5}, a, b)));
        }
      }
    }
  }
  for (int y = 0; y < frameHeight; ++y) {
    for (int x = 0; x < frameWidth; ++x) {
      int inside = 0;  // 4 x 4 coverage of the outline
      for (int k = 0; k < 16; ++k) {
        const Vec2 s{x + (k % 4 + 0.5) / 4, y + (k / 4 + 0.5) / 4};
        bool in = true;
        for (std::size_t i = 0; i < outline.size() && in; ++i) {
          in = cross(outline[(i + 1) % outline.size()] - outline[i], s - outline[i]) > 0;
        }
        inside += in;
      }
      if (inside == 0) continue;
      float* p = t.texture.at(x, y);
      objectColour({x + 0.5, y + 0.5}, centre, p);
      const float ink = std::clamp(1.5f - *crack.at(x, y), 0.0f, 1.0f);
      for (int c = 0; c < 3; ++c) p[c] = p[c] * (1 - ink) + 0.03f * ink;
      const float a = inside / 16.0f;
      for (int c = 0; c < 4; ++c) p[c] *= a;
    }
  }
  return t;
}

}  // namespace crackfx::render
