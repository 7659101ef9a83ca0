// The ray-tracing structure of the fracture render (Embree 3), behind a small interface so that
// Embree's headers stay in render_bvh.cpp. One Embree device per process, created on first use.
#pragma once

#include <cstdint>
#include <vector>

#include "crackfx/status.h"

struct RTCSceneTy;  // Embree's scene handle (RTCScene)

namespace crackfx::render {

constexpr int kMaxPacket = 16;

// Up to 16 rays sharing one origin, struct of arrays. Lanes at and beyond `count` are unused.
struct RayPacket {
  int count = 0;
  float origin[3] = {0, 0, 0};
  alignas(64) float dx[kMaxPacket];
  alignas(64) float dy[kMaxPacket];
  alignas(64) float dz[kMaxPacket];
  alignas(64) float tfar[kMaxPacket];  // the ray ends here (the ground, or infinity)
};

constexpr int kNoHit = -1;

// A bounding volume hierarchy over triangles, built once and then only read: any number of
// threads may trace it at once.
class Bvh {
 public:
  Bvh() = default;
  ~Bvh();
  Bvh(const Bvh&) = delete;
  Bvh& operator=(const Bvh&) = delete;

  // `xyz`: 3 floats per vertex; `indices`: 3 per triangle. The build runs on the calling thread
  // alone, so the hierarchy (and hence which of two equally near triangles a ray reports) never
  // depends on how many threads happened to be free.
  Status build(const std::vector<float>& xyz, const std::vector<std::uint32_t>& indices);
  bool empty() const { return scene_ == nullptr; }

  // Primitive index of the nearest hit of each lane in (0, tfar), or kNoHit. Each ray's answer
  // depends only on the ray and on which other rays share its packet, so callers build packets
  // from fixed pixel patterns. `coherent`: the rays are neighbours (a pixel block).
  void intersect(const RayPacket& rays, bool coherent, int* prim) const;
  // One ray in (tnear, tfar); returns the primitive or kNoHit, and the distance in `t`.
  int intersect1(const float origin[3], const float direction[3], float tnear, float tfar,
                 float& t) const;

 private:
  RTCSceneTy* scene_ = nullptr;
};

}  // namespace crackfx::render
