// The ray-tracing structure of the fracture render (Embree 3), behind a small interface so that
// Embree's headers stay in render_bvh.cpp. One Embree device per process, created on first use,
// per instruction set asked for (RenderParams::isa; see render.h: why AVX2 by default).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "crackfx/render.h"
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

// Up to 16 shadow rays, each with its own origin and length. `own[i]` is the fragment the ray
// starts on: that fragment never blocks it (-1: none), so no face can shadow itself.
struct ShadowPacket {
  int count = 0;
  alignas(64) float ox[kMaxPacket];
  alignas(64) float oy[kMaxPacket];
  alignas(64) float oz[kMaxPacket];
  alignas(64) float dx[kMaxPacket];
  alignas(64) float dy[kMaxPacket];
  alignas(64) float dz[kMaxPacket];
  alignas(64) float tfar[kMaxPacket];  // nothing beyond this can block the ray
  int own[kMaxPacket];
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
  // depends on how many threads happened to be free. `triangleFragment` (kept by pointer, must
  // outlive the Bvh): the fragment of each triangle, for ShadowPacket::own; null if unused.
  Status build(const std::vector<float>& xyz, const std::vector<std::uint32_t>& indices,
               RayTracerIsa isa, const std::vector<int>* triangleFragment = nullptr);
  bool empty() const { return scene_ == nullptr; }

  // Primitive index of the nearest hit of each lane in (0, tfar), or kNoHit. Each ray's answer
  // depends only on the ray and on which other rays share its packet, so callers build packets
  // from fixed pixel patterns. `coherent`: the rays are neighbours (a pixel block).
  void intersect(const RayPacket& rays, bool coherent, int* prim) const;
  // One ray in (tnear, tfar); returns the primitive or kNoHit, and the distance in `t`.
  int intersect1(const float origin[3], const float direction[3], float tnear, float tfar,
                 float& t) const;
  // Whether each of the packet's `count` lanes meets a triangle not of its own fragment.
  // As for intersect, callers build packets from fixed patterns.
  void occluded(const ShadowPacket& rays, bool* blocked) const;

 private:
  RTCSceneTy* scene_ = nullptr;
};

// The Embree device configuration for an instruction set: "isa=avx2" for Avx2, the default
// (`fallback` true: Embree's own choice if this CPU cannot run AVX2); "" (Embree's own choice)
// for Native; exactly the one asked for otherwise.
void embreeIsaConfig(RayTracerIsa isa, std::string& config, bool& fallback);

// What a device made with `config` reports: its native packet width (16 with AVX-512, 8 with
// AVX or AVX2, 4 with SSE; Embree 3 has no direct ISA query), or 0 if it could not be made.
int embreeNativePacketWidth(const std::string& config);

// The process's device as it was made: the config used ("isa=avx2", or "" for Embree's own
// choice) and an error if it failed. Makes the device on first use.
struct EmbreeDeviceInfo {
  std::string config;
  std::string error;
  int nativePacketWidth = 0;
};
const EmbreeDeviceInfo& embreeDeviceInfo(RayTracerIsa isa = RayTracerIsa::Avx2);

}  // namespace crackfx::render
