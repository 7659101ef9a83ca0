#include "simulation/sim_ground.h"

#include <algorithm>
#include <memory>

namespace crackfx {

namespace {

constexpr int kMaxGroundContacts = 4;  // Bullet's manifold size

class GroundAlgorithm : public btCollisionAlgorithm {
 public:
  GroundAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, bool hullFirst,
                  const GroundContactParams& settings)
      : btCollisionAlgorithm(ci), hullFirst_(hullFirst), settings_(settings) {}
  ~GroundAlgorithm() override {
    dispatcher().runKeptCall(keptCall_);
    if (manifold_) m_dispatcher->releaseManifold(manifold_);
  }

  void processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                        const btDispatcherInfo& info, btManifoldResult* out) override {
    if (manifold_ && dispatcher().keep(*this, &computeNow, w0, w1, info, *out, keptCall_)) return;
    compute(w0, w1, out);
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    if (manifold_) manifolds.push_back(manifold_);
  }

 private:
  ParallelDispatcher& dispatcher() { return *static_cast<ParallelDispatcher*>(m_dispatcher); }

  static void computeNow(btCollisionAlgorithm& a, const btCollisionObjectWrapper* w0,
                         const btCollisionObjectWrapper* w1, const btDispatcherInfo&,
                         btManifoldResult* out) {
    static_cast<GroundAlgorithm&>(a).compute(w0, w1, out);
  }

  void compute(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
               btManifoldResult* out) {
    const btCollisionObjectWrapper* hull = hullFirst_ ? w0 : w1;
    if (!manifold_) {
      manifold_ = m_dispatcher->getNewManifold(w0->getCollisionObject(), w1->getCollisionObject());
      manifold_->setContactBreakingThreshold(settings_.lookAhead);
    }
    out->setPersistentManifold(manifold_);
    const int body = hull->getCollisionObject()->getUserIndex();
    const std::vector<btVector3>& local = (*settings_.hullPoints)[std::size_t(body)];
    const btTransform& t = hull->getWorldTransform();
    world_.resize(local.size());
    candidates_.clear();
    for (int i = 0; i < int(local.size()); ++i) {
      world_[i] = t * local[i];
      if (world_[i].y() < settings_.lookAhead) candidates_.push_back(i);
    }
    chooseContacts();
    replaceContacts(w0->getCollisionObject(), w1->getCollisionObject(), local);
  }

  // Among the vertices level with the deepest: the deepest, then the ones adding the most area
  // (as Bullet's manifold reduction); then the others by height (ties by vertex index).
  void chooseContacts() {
    chosen_.clear();
    if (candidates_.empty()) return;
    std::stable_sort(candidates_.begin(), candidates_.end(),
                     [&](int a, int b) { return world_[a].y() < world_[b].y(); });
    const btScalar level = world_[candidates_[0]].y() + settings_.level;
    chosen_.push_back(candidates_[0]);
    while (chosen_.size() < std::size_t(kMaxGroundContacts)) {
      int best = -1;
      btScalar bestScore = 0;
      for (int i : candidates_) {
        if (world_[i].y() > level) break;
        if (std::find(chosen_.begin(), chosen_.end(), i) != chosen_.end()) continue;
        const btScalar score = spread(i);
        if (score > bestScore) {
          bestScore = score;
          best = i;
        }
      }
      if (best < 0) break;
      chosen_.push_back(best);
    }
    for (int i : candidates_) {
      if (chosen_.size() >= std::size_t(kMaxGroundContacts)) break;
      if (std::find(chosen_.begin(), chosen_.end(), i) == chosen_.end()) chosen_.push_back(i);
    }
  }

  // How much candidate i widens the contacts chosen so far, on the ground plane.
  btScalar spread(int i) const {
    auto flat = [&](int k) { return btVector3(world_[k].x(), 0, world_[k].z()); };
    const btVector3 p = flat(i), a = flat(chosen_[0]);
    if (chosen_.size() == 1) return (p - a).length2();
    const btVector3 b = flat(chosen_[1]);
    if (chosen_.size() == 2) return (b - a).cross(p - a).length2();
    const btVector3 c = flat(chosen_[2]);
    return std::min({(b - a).cross(p - a).length2(), (c - b).cross(p - b).length2(),
                     (a - c).cross(p - c).length2()});
  }

  // New contacts for the chosen vertices, keeping each vertex's warm-start impulses.
  void replaceContacts(const btCollisionObject* o0, const btCollisionObject* o1,
                       const std::vector<btVector3>& local) {
    struct Warm {
      int vertex;
      btScalar impulse, friction1, friction2;
      int lifeTime;
    };
    Warm warm[kMaxGroundContacts];
    int warmCount = 0;
    for (int c = 0; c < manifold_->getNumContacts() && c < kMaxGroundContacts; ++c) {
      const btManifoldPoint& p = manifold_->getContactPoint(c);
      warm[warmCount++] = {hullFirst_ ? p.m_index0 : p.m_index1, p.m_appliedImpulse,
                           p.m_appliedImpulseLateral1, p.m_appliedImpulseLateral2, p.m_lifeTime};
    }
    manifold_->clearManifold();
    const btScalar friction = btManifoldResult::calculateCombinedFriction(o0, o1);
    const btScalar restitution = btManifoldResult::calculateCombinedRestitution(o0, o1);
    const btScalar rolling = btManifoldResult::calculateCombinedRollingFriction(o0, o1);
    const btScalar spinning = btManifoldResult::calculateCombinedSpinningFriction(o0, o1);
    // The normal is on body 1 and points from body 1 towards body 0.
    const btVector3 normal = hullFirst_ ? btVector3(0, 1, 0) : btVector3(0, -1, 0);
    for (int v : chosen_) {
      const btVector3 onHull = world_[v], onGround(onHull.x(), 0, onHull.z());
      btManifoldPoint pt(hullFirst_ ? local[v] : onGround, hullFirst_ ? onGround : local[v], normal,
                         onHull.y());
      pt.m_positionWorldOnA = hullFirst_ ? onHull : onGround;
      pt.m_positionWorldOnB = hullFirst_ ? onGround : onHull;
      pt.m_combinedFriction = friction;
      pt.m_combinedRestitution = restitution;
      pt.m_combinedRollingFriction = rolling;
      pt.m_combinedSpinningFriction = spinning;
      (hullFirst_ ? pt.m_index0 : pt.m_index1) = v;
      for (int k = 0; k < warmCount; ++k) {
        if (warm[k].vertex != v) continue;
        pt.m_appliedImpulse = warm[k].impulse;
        pt.m_appliedImpulseLateral1 = warm[k].friction1;
        pt.m_appliedImpulseLateral2 = warm[k].friction2;
        pt.m_lifeTime = warm[k].lifeTime;
      }
      manifold_->addManifoldPoint(pt);
    }
  }

  btPersistentManifold* manifold_ = nullptr;
  int keptCall_ = -1;  // the dispatcher's number of this algorithm's call while it waits
  bool hullFirst_;
  const GroundContactParams& settings_;
  std::vector<btVector3> world_;
  std::vector<int> candidates_, chosen_;
};

}  // namespace

struct GroundContacts::CreateFunc : btCollisionAlgorithmCreateFunc {
  CreateFunc(bool hullFirst, const GroundContactParams& settings)
      : hullFirst(hullFirst), settings(settings) {}
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper*,
                                                 const btCollisionObjectWrapper*) override {
    void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(GroundAlgorithm));
    return new (mem) GroundAlgorithm(ci, hullFirst, settings);
  }
  bool hullFirst;
  GroundContactParams settings;
};

GroundContacts::GroundContacts(const GroundContactParams& settings) {
  funcs_.push_back(std::make_unique<CreateFunc>(true, settings));
  funcs_.push_back(std::make_unique<CreateFunc>(false, settings));
}

GroundContacts::~GroundContacts() = default;

void GroundContacts::registerOn(ParallelDispatcher& dispatcher) {
  // Bodies are compounds of convex parts; the ground meets the whole body's points at once.
  for (int shape : {int(CONVEX_HULL_SHAPE_PROXYTYPE), int(COMPOUND_SHAPE_PROXYTYPE)}) {
    dispatcher.registerCollisionCreateFunc(shape, STATIC_PLANE_PROXYTYPE, funcs_[0].get());
    dispatcher.registerCollisionCreateFunc(STATIC_PLANE_PROXYTYPE, shape, funcs_[1].get());
  }
}

}  // namespace crackfx
