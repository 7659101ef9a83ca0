// The fracture render's per-frame state: the fragments posed in world space, grouped into flat
// faces, projected on screen, and traced by a BVH. Built by prepareFractureFrame, then only read.
#pragma once

#include <cstdint>
#include <vector>

#include "crackfx/render.h"
#include "render_bvh.h"

namespace crackfx {
namespace render {

// What a sample sees, as an integer: a face group (>= 0), or one of these.
constexpr int kKeyMiss = -1;
constexpr int kKeyGround = -2;

// A flat face of one fragment (the front, the back, or one planar side): the unit of shading,
// and what edge supersampling compares.
struct FaceGroup {
  int fragment = 0;
  FaceKind kind = kFaceSide;
  Vec3 normal;                // world, unit (zero for a degenerate face)
  double offset = 0;          // world plane: dot(normal, p) = offset, metres
  float tone[3] = {0, 0, 0};  // side and back faces: side colour in its light band
  // Front faces: canonical screen point -> the same point of the face at rest, on screen, as a
  // homography (the face is planar and moved rigidly). Row major; `mapped` false when the
  // plane passes through the camera.
  double toRest[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  bool mapped = false;
  int edgeBegin = 0, edgeEnd = 0;  // outline edges, [begin, end) in FractureFrame::edges
};

// An outline edge: indices into FractureFrame::screen.
struct Edge {
  int a = 0, b = 0;
};

struct FragmentState {
  int layer = 0;
  Quat toRest;       // rotation from the posed frame back to the rest pose
  Vec3 translation;  // posed centre of mass, metres
  Vec3 restTranslation;
  Box2 screen;                // canonical pixels: bounds of the projected posed vertices
  bool behindCamera = false;  // some vertex is not in front of the camera: bounds unknown
};

}  // namespace render

class FractureFrame {
 public:
  Camera camera;
  const Image* texture[kLayerCount] = {nullptr, nullptr};
  const Image* background = nullptr;
  RenderSettings settings;

  std::vector<render::FragmentState> fragments;
  std::vector<int> triangleGroup;  // per BVH primitive: its face group
  std::vector<render::FaceGroup> groups;
  std::vector<render::Edge> edges;
  std::vector<Vec2> screen;           // per posed vertex: canonical pixels
  std::vector<std::uint8_t> inFront;  // per posed vertex: 1 if in front of the camera
  render::Bvh bvh;
};

}  // namespace crackfx
