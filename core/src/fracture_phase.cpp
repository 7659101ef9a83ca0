#include "fracture_phase.h"

#include <algorithm>
#include <cstring>
#include <list>
#include <memory>
#include <mutex>

#include "crackfx/render.h"
#include "crackfx/rng.h"

namespace crackfx::fracture {
namespace {

// What the fragments of a scene depend on besides the textures (side colours, compared by
// identity): the cells (scene key), the camera set-up and the thickness parameters.
std::uint64_t fragmentsKey(const scene::Scene& sc, const EffectParams& p) {
  std::uint64_t h = hashKey(sc.key, 0xf7a9, 1);
  auto mix = [&h](double v) {
    std::uint64_t bits;
    static_assert(sizeof(bits) == sizeof(v));
    std::memcpy(&bits, &v, sizeof(bits));
    h = mix64(h ^ bits);
  };
  const CameraParams& c = p.camera;
  for (double v : {c.horizonY, c.floorY, c.fovDegrees, c.objectHeight, double(c.floorFromMattes),
                   double(p.fragments.type), p.fragments.thickness, p.fragments.backDepth}) {
    mix(v);
  }
  return h;
}

// The camera, textures and fragments of one scene and set-up: built once, shared by every frame.
struct Rig {
  Camera camera;
  std::shared_ptr<const Layers> textures;
  std::vector<Fragment> fragments;
};

class RigCache {
 public:
  Status acquire(const scene::Scene& sc, const EffectInputs& inputs, const EffectParams& p,
                 int threads, std::shared_ptr<const Rig>& out) {
    std::shared_ptr<const Layers> textures;
    if (Status s = scene::acquireTextures(sc, inputs, threads, textures); !s) return s;
    const std::uint64_t key = fragmentsKey(sc, p);
    std::shared_ptr<Slot> slot;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto it = slots_.begin(); it != slots_.end(); ++it) {
        if ((*it)->key == key && (*it)->textures == textures) {
          slot = *it;
          slots_.splice(slots_.begin(), slots_, it);  // most recently used first
          break;
        }
      }
      if (!slot) {
        slot = std::make_shared<Slot>();
        slot->key = key;
        slot->textures = textures;
        slots_.push_front(slot);
        if (slots_.size() > kCapacity) slots_.pop_back();
      }
    }
    // One build per slot, even when several renders ask at once; a failure is not kept.
    std::lock_guard<std::mutex> build(slot->mutex);
    if (!slot->rig) {
      auto rig = std::make_shared<Rig>();
      rig->textures = textures;
      if (Status s = buildRig(sc, p, *rig); !s) return s;
      slot->rig = std::move(rig);
    }
    out = slot->rig;
    return Status::success();
  }

  void purge() {
    std::lock_guard<std::mutex> lock(mutex_);
    slots_.clear();
  }

 private:
  static constexpr std::size_t kCapacity = 4;
  struct Slot {
    std::uint64_t key = 0;
    std::shared_ptr<const Layers> textures;
    std::mutex mutex;
    std::shared_ptr<const Rig> rig;
  };

  static Status buildRig(const scene::Scene& sc, const EffectParams& p, Rig& rig) {
    if (Status s =
            buildCamera(p.camera, sc.frameWidth, sc.frameHeight, sc.objectBounds, rig.camera);
        !s) {
      return s;
    }
    const Image* textures[2] = {&rig.textures->texture[kFrontLayer],
                                sc.layerCount > 1 ? &rig.textures->texture[kBackLayer] : nullptr};
    return buildFragments(sc.allCells(), rig.camera, p.fragments, textures, sc.scale,
                          rig.fragments);
  }

  std::mutex mutex_;
  std::list<std::shared_ptr<Slot>> slots_;
};

RigCache& rigCache() {
  static RigCache cache;
  return cache;
}

Status releaseSchedule(const scene::Scene& sc, const scene::Cracks& cracks, const Rig& rig,
                       const EffectParams& p, ReleaseSchedule& schedule) {
  LayerCracks layerCracks[2];
  for (int l = 0; l < sc.layerCount; ++l) {
    layerCracks[l] = {&sc.layer[l].cells.graph, &cracks.timing[l]};
  }
  return computeReleaseSchedule(rig.fragments, layerCracks, rig.camera, p.impacts, p.release,
                                schedule);
}

// No fragment lets go before the first crack edge has run end to end (plus the delay): until
// then the frame is 2D and needs neither textures nor fragments.
double releaseLowerBound(const scene::Scene& sc, const scene::Cracks& cracks,
                         const EffectParams& p) {
  double first = kNever;
  for (int l = 0; l < sc.layerCount; ++l) {
    const CrackGraph& graph = sc.layer[l].cells.graph;
    for (std::size_t e = 0; e < graph.edges.size(); ++e) {
      first = std::min(first, cracks.timing[l].edgeComplete(graph, int(e)));
    }
  }
  return first + p.release.delay;
}

double earliest(const ReleaseSchedule& schedule) {
  double first = kNever;
  for (double t : schedule.time) first = std::min(first, t);
  return first;
}

// Per-thread buffers for the cracked textures: a fresh full-frame buffer costs more in page
// faults than drawing the cracks into it.
Image& textureBuffer(int layer) {
  thread_local Image buffers[kLayerCount];
  return buffers[layer];
}

}  // namespace

Status renderFinal(const scene::Scene& sc, const scene::Cracks& cracks, const EffectInputs& inputs,
                   const EffectParams& params, double t, const PixelRect& window, int threads,
                   const ImageView& out, Diagnostics* diagnostics, bool* rendered) {
  *rendered = false;
  if (!(t >= releaseLowerBound(sc, cracks, params))) return Status::success();
  std::shared_ptr<const Rig> rig;
  if (Status s = rigCache().acquire(sc, inputs, params, threads, rig); !s) return s;
  ReleaseSchedule schedule;
  if (Status s = releaseSchedule(sc, cracks, *rig, params, schedule); !s) return s;
  if (!(t >= earliest(schedule))) return Status::success();

  std::shared_ptr<SimTimeline> timeline =
      acquireTimeline(rig->fragments, schedule, params.sim, SimCacheOptions{params.cacheDirectory});
  std::vector<Pose> poses;
  if (Status s = timeline->posesAt(t, poses, diagnostics); !s) return s;

  FractureScene frame;
  frame.camera = &rig->camera;
  frame.fragments = &rig->fragments;
  frame.background = &rig->textures->background;
  for (int l = 0; l < sc.layerCount; ++l) {
    Image& texture = textureBuffer(l);
    scene::crackedTexture(sc, cracks, *rig->textures, params.style, l, t, threads, texture);
    frame.texture[l] = &texture;
  }
  if (Status s = renderFracture(frame, poses, params.render, window, sc.scale, threads, out); !s) {
    return s;
  }
  *rendered = true;
  return Status::success();
}

void purge() {
  rigCache().purge();
}

}  // namespace crackfx::fracture
