#include "render/render_bvh.h"

#include <embree3/rtcore.h>

#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "common/task_arenas.h"

namespace crackfx::render {
namespace {

// One device for the whole process (Embree's advice: devices are heavy, and thread safe).
struct Device {
  RTCDevice handle = nullptr;
  EmbreeDeviceInfo info;

  explicit Device(RayTracerIsa isa) {
    bool fallback = false;
    embreeIsaConfig(isa, info.config, fallback);
    handle = rtcNewDevice(info.config.empty() ? nullptr : info.config.c_str());
    if (handle == nullptr && fallback) {
      info.config.clear();  // no AVX2 here: Embree's own choice (see render.h)
      handle = rtcNewDevice(nullptr);
    }
    if (handle == nullptr) {
      info.error = info.config.empty()
                       ? "the ray tracer (Embree) could not start on this machine"
                       : std::string("the ray tracer (Embree) cannot run ") +
                             rayTracerIsaName(isa) +
                             " on this machine: ask for avx2 (the default) or native";
      return;
    }
    info.nativePacketWidth = packetWidth(handle);
  }
  ~Device() {
    if (handle != nullptr) rtcReleaseDevice(handle);
  }

  static int packetWidth(RTCDevice d) {
    if (rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) return 16;
    if (rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) return 8;
    return 4;
  }
};

// One device per instruction set asked for, made on first use and kept for the process.
Device& device(RayTracerIsa isa) {
  static std::mutex mutex;
  static std::map<RayTracerIsa, std::unique_ptr<Device>> devices;
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<Device>& d = devices[isa];
  if (!d) d = std::make_unique<Device>(isa);
  return *d;
}

// The occlusion context: Embree hands it back to the filter, which reads each lane's own
// fragment (lanes carry their index as the ray id).
struct ShadowContext {
  RTCIntersectContext base;  // first: Embree sees only this
  const int* own = nullptr;
};

// Occlusion filter of the shadow scene: a ray is never blocked by its own fragment.
void ignoreOwnFragment(const RTCFilterFunctionNArguments* args) {
  const auto* table = static_cast<const int*>(args->geometryUserPtr);
  const auto* context = reinterpret_cast<const ShadowContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const unsigned lane = RTCRayN_id(args->ray, args->N, i);
    if (table[RTCHitN_primID(args->hit, args->N, i)] == context->own[lane]) args->valid[i] = 0;
  }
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

Status Bvh::build(const std::vector<float>& xyz, const std::vector<std::uint32_t>& indices,
                  RayTracerIsa isa, const std::vector<int>* triangleFragment) {
  Device& dev = device(isa);
  if (dev.handle == nullptr) return Status::error(dev.info.error);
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
  if (triangleFragment != nullptr) {
    rtcSetGeometryUserData(mesh, const_cast<int*>(triangleFragment->data()));
    rtcSetGeometryOccludedFilterFunction(mesh, ignoreOwnFragment);
  }
  rtcCommitGeometry(mesh);
  rtcAttachGeometry(scene, mesh);
  rtcReleaseGeometry(mesh);

  // A one-thread arena: Embree's builder then runs serially, whatever the caller's TBB pool.
  sharedArena(1).execute([&] { rtcCommitScene(scene); });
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

namespace {

template <typename RayN>
void fillShadowPacket(const ShadowPacket& rays, int lanes, RayN& r, int* valid) {
  for (int i = 0; i < lanes; ++i) {
    const bool used = i < rays.count;
    valid[i] = used ? -1 : 0;
    r.org_x[i] = used ? rays.ox[i] : 0.0f;
    r.org_y[i] = used ? rays.oy[i] : 0.0f;
    r.org_z[i] = used ? rays.oz[i] : 0.0f;
    r.dir_x[i] = used ? rays.dx[i] : 0.0f;
    r.dir_y[i] = used ? rays.dy[i] : 1.0f;
    r.dir_z[i] = used ? rays.dz[i] : 0.0f;
    r.tnear[i] = 0.0f;
    r.tfar[i] = used ? rays.tfar[i] : 0.0f;
    r.time[i] = 0.0f;
    r.mask[i] = 0xffffffffu;
    r.id[i] = unsigned(i);
    r.flags[i] = 0;
  }
}

// Embree marks an occluded ray by setting its tfar to -infinity.
template <typename RayN>
void readShadowPacket(const ShadowPacket& rays, const RayN& r, bool* blocked) {
  for (int i = 0; i < rays.count; ++i) blocked[i] = r.tfar[i] < 0.0f;
}

}  // namespace

void Bvh::occluded(const ShadowPacket& rays, bool* blocked) const {
  if (scene_ == nullptr) {
    for (int i = 0; i < rays.count; ++i) blocked[i] = false;
    return;
  }
  ShadowContext context;
  rtcInitIntersectContext(&context.base);
  context.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  context.own = rays.own;
  if (rays.count <= 4) {
    alignas(16) int valid[4];
    RTCRay4 r;
    fillShadowPacket(rays, 4, r, valid);
    rtcOccluded4(valid, scene_, &context.base, &r);
    readShadowPacket(rays, r, blocked);
  } else if (rays.count <= 8) {
    alignas(32) int valid[8];
    RTCRay8 r;
    fillShadowPacket(rays, 8, r, valid);
    rtcOccluded8(valid, scene_, &context.base, &r);
    readShadowPacket(rays, r, blocked);
  } else {
    alignas(64) int valid[16];
    RTCRay16 r;
    fillShadowPacket(rays, 16, r, valid);
    rtcOccluded16(valid, scene_, &context.base, &r);
    readShadowPacket(rays, r, blocked);
  }
}

void embreeIsaConfig(RayTracerIsa isa, std::string& config, bool& fallback) {
  fallback = isa == RayTracerIsa::Avx2;
  config = isa == RayTracerIsa::Native ? "" : std::string("isa=") + rayTracerIsaName(isa);
}

int embreeNativePacketWidth(const std::string& config) {
  RTCDevice d = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (d == nullptr) return 0;
  const int width = Device::packetWidth(d);
  rtcReleaseDevice(d);
  return width;
}

const EmbreeDeviceInfo& embreeDeviceInfo(RayTracerIsa isa) {
  return device(isa).info;
}

}  // namespace crackfx::render

namespace crackfx {

namespace {
constexpr std::pair<RayTracerIsa, const char*> kIsaNames[] = {
    {RayTracerIsa::Avx2, "avx2"},     {RayTracerIsa::Native, "native"},
    {RayTracerIsa::Avx512, "avx512"}, {RayTracerIsa::Avx, "avx"},
    {RayTracerIsa::Sse42, "sse4.2"},  {RayTracerIsa::Sse2, "sse2"}};
}  // namespace

const char* rayTracerIsaName(RayTracerIsa isa) {
  for (const auto& [value, name] : kIsaNames) {
    if (value == isa) return name;
  }
  return "avx2";
}

bool rayTracerIsaFromName(const std::string& name, RayTracerIsa& isa) {
  for (const auto& [value, text] : kIsaNames) {
    if (name == text) {
      isa = value;
      return true;
    }
  }
  return false;
}

}  // namespace crackfx
