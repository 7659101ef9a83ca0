#include "render_bvh.h"

#include <embree3/rtcore.h>
#include <tbb/task_arena.h>

#include <cstring>
#include <limits>
#include <string>

namespace crackfx::render {
namespace {

// One device for the whole process (Embree's advice: devices are heavy, and thread safe).
struct Device {
  RTCDevice handle = nullptr;
  std::string error;

  Device() {
    handle = rtcNewDevice(nullptr);
    if (handle == nullptr) error = "the ray tracer (Embree) could not start on this machine";
  }
  ~Device() {
    if (handle != nullptr) rtcReleaseDevice(handle);
  }
};

Device& device() {
  static Device instance;
  return instance;
}

template <typename RayHitN>
void fillPacket(const RayPacket& rays, int lanes, RayHitN& rh, int* valid) {
  for (int i = 0; i < lanes; ++i) {
    const bool used = i < rays.count;
    valid[i] = used ? -1 : 0;
    rh.ray.org_x[i] = rays.origin[0];
    rh.ray.org_y[i] = rays.origin[1];
    rh.ray.org_z[i] = rays.origin[2];
    rh.ray.dir_x[i] = used ? rays.dx[i] : 0.0f;
    rh.ray.dir_y[i] = used ? rays.dy[i] : 0.0f;
    rh.ray.dir_z[i] = used ? rays.dz[i] : -1.0f;
    rh.ray.tnear[i] = 0.0f;
    rh.ray.tfar[i] = used ? rays.tfar[i] : 0.0f;
    rh.ray.time[i] = 0.0f;
    rh.ray.mask[i] = 0xffffffffu;
    rh.ray.id[i] = unsigned(i);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
  }
}

template <typename RayHitN>
void readPacket(const RayHitN& rh, int count, int* prim) {
  for (int i = 0; i < count; ++i) {
    prim[i] = rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID ? kNoHit : int(rh.hit.primID[i]);
  }
}

}  // namespace

Bvh::~Bvh() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
}

Status Bvh::build(const std::vector<float>& xyz, const std::vector<std::uint32_t>& indices) {
  Device& dev = device();
  if (dev.handle == nullptr) return Status::error(dev.error);
  if (indices.empty()) return Status::success();  // nothing to hit: every ray misses

  RTCScene scene = rtcNewScene(dev.handle);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);  // no leaks through shared edges: no speckle
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);

  RTCGeometry mesh = rtcNewGeometry(dev.handle, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(mesh, RTC_BUILD_QUALITY_MEDIUM);
  const std::size_t vertexCount = xyz.size() / 3;
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertexCount));
  auto* triangles = static_cast<std::uint32_t*>(
      rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(std::uint32_t), indices.size() / 3));
  if (vertices == nullptr || triangles == nullptr) {
    rtcReleaseGeometry(mesh);
    rtcReleaseScene(scene);
    return Status::error("the ray tracer (Embree) ran out of memory for the fragments");
  }
  std::memcpy(vertices, xyz.data(), xyz.size() * sizeof(float));
  std::memcpy(triangles, indices.data(), indices.size() * sizeof(std::uint32_t));
  rtcCommitGeometry(mesh);
  rtcAttachGeometry(scene, mesh);
  rtcReleaseGeometry(mesh);

  // A one-thread arena: Embree's builder then runs serially, whatever the caller's TBB pool.
  tbb::task_arena serial(1);
  serial.execute([&] { rtcCommitScene(scene); });
  if (rtcGetDeviceError(dev.handle) != RTC_ERROR_NONE) {
    rtcReleaseScene(scene);
    return Status::error("the ray tracer (Embree) could not build the fragments' scene");
  }
  scene_ = scene;
  return Status::success();
}

void Bvh::intersect(const RayPacket& rays, bool coherent, int* prim) const {
  if (scene_ == nullptr) {
    for (int i = 0; i < rays.count; ++i) prim[i] = kNoHit;
    return;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags =
      coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  if (rays.count <= 4) {
    alignas(16) int valid[4];
    RTCRayHit4 rh;
    fillPacket(rays, 4, rh, valid);
    rtcIntersect4(valid, scene_, &context, &rh);
    readPacket(rh, rays.count, prim);
  } else if (rays.count <= 8) {
    alignas(32) int valid[8];
    RTCRayHit8 rh;
    fillPacket(rays, 8, rh, valid);
    rtcIntersect8(valid, scene_, &context, &rh);
    readPacket(rh, rays.count, prim);
  } else {
    alignas(64) int valid[16];
    RTCRayHit16 rh;
    fillPacket(rays, 16, rh, valid);
    rtcIntersect16(valid, scene_, &context, &rh);
    readPacket(rh, rays.count, prim);
  }
}

int Bvh::intersect1(const float origin[3], const float direction[3], float tnear, float tfar,
                    float& t) const {
  if (scene_ == nullptr) return kNoHit;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin[0];
  rh.ray.org_y = origin[1];
  rh.ray.org_z = origin[2];
  rh.ray.dir_x = direction[0];
  rh.ray.dir_y = direction[1];
  rh.ray.dir_z = direction[2];
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xffffffffu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return kNoHit;
  t = rh.ray.tfar;
  return int(rh.hit.primID);
}

}  // namespace crackfx::render
