// The fracture render's per-frame state: the fragments posed in world space (once per pose set:
// the frame's own and each motion-blur sample), grouped into flat faces, projected on screen,
// and traced by BVHs. Built by prepareFractureFrame, then only read.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "crackfx/render.h"
#include "render/render_bvh.h"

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
  float light = 1.0f;         // side and back faces: the light band's factor (bandFactor)
  // Front faces, and the sides and backs of a layer with a side texture: canonical screen
  // point -> the same point of the face at rest, on screen, as a homography (the face is planar
  // and moved rigidly). Row major; `mapped` false when the plane passes through the camera.
  double toRest[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  bool mapped = false;
  int edgeBegin = 0, edgeEnd = 0;  // outline edges, [begin, end) in PosedScene::edges
  // Shadow rays are cast from this face: shadows are on, it may receive them (a side or back
  // face facing the light, or a front face moved off its rest pose) and some other fragment
  // may stand between it and the light.
  bool receivesShadow = false;
};

// An outline edge: indices into FractureFrame::screen.
struct Edge {
  int a = 0, b = 0;
};

struct FragmentState {
  int id = 0;                 // Fragment::id
  std::uint32_t pieceId = 0;  // Fragment::pieceId: what the Id outputs show
  int layer = 0;
  Quat toRest;       // rotation from the posed frame back to the rest pose
  Vec3 translation;  // posed centre of mass, metres
  Vec3 restTranslation;
  Box2 screen;                // canonical pixels: bounds of the projected posed vertices
  bool behindCamera = false;  // some vertex is not in front of the camera: bounds unknown
  bool moved = false;         // some vertex is more than kRestTolerance off its rest place
  Vec3 centre;                // posed bounding sphere (of the vertices' box), metres
  double radius = 0;
  // Canonical pixels: the outline on screen (convex) of the part of its ground shadow in front
  // of the camera (empty when none is), for the ground's shadow block mask.
  std::vector<Vec2> groundShadow;
  // Metres: no fragment that may shadow this one is farther than this from any of its points.
  double shadowReach = 0;
};

constexpr double kRestTolerance = 1e-6;  // metres

// The shadow rays of a scene: what each shaded point casts towards the light. The ground casts
// RenderParams::shadowSamples rays spread over the light (its soft, banded shadow); faces cast
// one, the light's centre (pieces are close together: their penumbrae would be a few pixels,
// and a hard cel shadow reads better on them and costs a quarter).
struct ShadowSetup {
  bool enabled = false;                        // darkness above 0
  int bands = 1;                               // LightParams::shadowBands
  float darkness = 0;                          // LightParams::shadowDarkness
  std::vector<Vec3> rays;                      // unit directions towards the light, at most 9
  std::uint16_t groundRays = 0, faceRays = 0;  // bit j: rays[j] is cast
  double top = 0;         // metres: the highest fragment vertex (no ray need go above it)
  double lowestRise = 1;  // the smallest y component of the rays
};

// One pose set of a frame, posed and ready to trace.
struct PosedScene {
  Camera camera;
  const Image* texture[kLayerCount] = {nullptr, nullptr};          // FractureScene::texture
  const Image* coverageTexture[kLayerCount] = {nullptr, nullptr};  // FractureScene's, or null
  const Image* sideTexture[kLayerCount] = {nullptr, nullptr};      // FractureScene's, or null
  const Image* background = nullptr;
  const Image* paintedBackground = nullptr;  // FractureScene::paintedBackground
  float backgroundFade = 1.0f;
  const Image* backgroundPatch = nullptr;  // FractureScene::backgroundPatch
  const Image* paintedPatch = nullptr;     // FractureScene::paintedPatch
  RenderParams settings;

  std::vector<FragmentState> fragments;
  std::vector<int> triangleGroup;  // per BVH primitive: its face group
  std::vector<FaceGroup> groups;
  std::vector<Edge> edges;
  std::vector<Vec2> screen;           // per posed vertex: canonical pixels
  std::vector<std::uint8_t> inFront;  // per posed vertex: 1 if in front of the camera
  Bvh bvh;

  ShadowSetup shadow;
  std::vector<int> triangleFragment;  // per shadow BVH primitive: its fragment
  Bvh shadowBvh;  // every triangle, edge-on ones too (light crosses a slab at rest sideways)
};

// How a fragment moves between FramePoses::poses and FramePoses::motionEndPoses: a point p of its
// posed surface is at rotate(rotation, p - from) + to after FractureFrame::motionFrames frames.
struct FragmentMotion {
  Quat rotation;
  Vec3 from, to;
};

}  // namespace render

class FractureFrame {
 public:
  render::PosedScene atFrameTime;                            // FramePoses::poses
  std::vector<std::unique_ptr<render::PosedScene>> shutter;  // FramePoses::shutter, in order
  std::vector<render::FragmentMotion> motion;  // per fragment; empty without later poses
  double motionFrames = 1.0;
};

}  // namespace crackfx
