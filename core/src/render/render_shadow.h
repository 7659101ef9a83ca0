// Shadows of the fracture render: the fixed ray directions spread over the light, which points
// cast rays (the ground's block mask, the faces that may receive), and the blocked share of the
// rays turned into a flat band. Every answer depends only on the scene and the point, and each
// packet of rays is built from a fixed pattern, so tiles and threads never matter.
#pragma once

#include <cstdint>
#include <vector>

#include "render/render_frame.h"

namespace crackfx::render {

// Fills scene.shadow, each fragment's groundShadow and each face group's receivesShadow, from
// the posed vertices of each fragment (world, metres).
void prepareShadows(const std::vector<std::vector<Vec3>>& posed, PosedScene& scene);

// For each fragment, whether another may shadow it (receives[a], 0 or 1) and how far the
// farthest of those reaches (FragmentState::shadowReach, kept if larger). Each fragment's
// candidates come from a grid across the light (`toLight`, widened by `spread` per metre
// along it); `everyPair` tests every pair instead, the reference: the answers are the same.
void findShadowCasters(std::vector<FragmentState>& fragments, const Vec3& toLight, double spread,
                       std::vector<std::uint8_t>& receives, bool everyPair = false);

// Where shadow rays start: a surface point, nudged off the surface towards the camera.
struct ShadowOrigin {
  Vec3 point;
  int own = -1;      // the fragment (index) the point is on, whose faces never block it; -1: ground
  double reach = 0;  // metres: no occluder lies farther along any ray
};

// The point of `key`'s surface (a face group, or kKeyGround) seen along the camera ray
// `direction` (PixelRays::direction: unit component along the view axis).
ShadowOrigin surfaceOrigin(const PosedScene& scene, int key, const Vec3& direction);

// A set of ray directions: bit j for ShadowSetup::rays[j].
using RayMask = std::uint16_t;  // at most 9 directions

// Traces, for each of the `count` points (at most 16), the directions in todo[i], and sets
// those found blocked in blocked[i] (other bits are left as they are). The rays are packed 16
// to a packet in a fixed order (direction by direction, point by point), so the packets depend
// only on the points and their todo sets.
void traceBlocked(const PosedScene& scene, const ShadowOrigin* origins, const RayMask* todo,
                  int count, RayMask* blocked);
// The band of one point casting the rays `rays` (traceBlocked over it alone: one packet).
std::uint8_t shadowBandAt(const PosedScene& scene, const ShadowOrigin& origin, RayMask rays);

// `blocked` of `rays` directions blocked -> band: the nearest of bands + 1 even steps.
inline int bandOfBlocked(int blocked, int rays, int bands) {
  return (2 * blocked * bands + rays) / (2 * rays);
}

// Set bits of a ray mask (the baseline x86-64 target has no popcount instruction).
inline int countRays(RayMask m) {
  unsigned v = m;
  v = v - ((v >> 1) & 0x5555u);
  v = (v & 0x3333u) + ((v >> 2) & 0x3333u);
  v = (v + (v >> 4)) & 0x0f0fu;
  return int((v + (v >> 8)) & 0x1fu);
}

// The band of a point casting `rays`, `blocked` of them blocked.
inline std::uint8_t bandOf(const ShadowSetup& shadow, RayMask rays, RayMask blocked) {
  return std::uint8_t(bandOfBlocked(countRays(blocked & rays), countRays(rays), shadow.bands));
}

// How much shadow a band is: 0 (lit) to 1 (umbra).
inline float shadowLevel(const ShadowSetup& shadow, int band) {
  return float(band) / float(shadow.bands);
}

}  // namespace crackfx::render
