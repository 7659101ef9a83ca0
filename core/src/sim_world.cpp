// The live Bullet run: one world, fixed 1/240 s steps, bodies created in fragment order, and our
// own rest rule (a piece that has stayed put long enough is frozen: made static at its exact
// transform), because Bullet's sleeping never settles a pile that is one contact island.
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "sim_ground.h"
#include "sim_internal.h"

namespace crackfx {

namespace {

std::atomic<std::uint64_t> gRunsStarted{0};

constexpr int kMaxHullPointsPerFace = 24;  // collision cost grows with the hull's vertex count
constexpr double kMarginFraction = 0.01;   // collision margin, of the thickness (kept tiny: the
                                          // polyhedral contacts and the ground use the hull itself)
constexpr double kEscapeBelow = -1.0 * kSimHeight;  // one object height under the ground
constexpr double kEscapeAway = 60.0 * kSimHeight;   // object heights away, sideways or up
constexpr double kGroundLookAhead = 1.25;           // steps of the fastest expected travel
constexpr double kGroundLevel = 0.05;               // of the thinnest thickness
constexpr double kSettleGrace = 3.0;         // seconds after release before the rest rule loosens
constexpr double kSettleRamp = 1.0;          // seconds for each further multiple of the thresholds
constexpr double kSplitImpulseDepth = 0.04;  // of the thinnest thickness: deeper -> split impulse

// Bump whenever the simulated motion changes in a way the constants above do not show (contact
// handling, the rest rule, the order of operations): it is part of every cache key, so files
// written by an older build are never read as this one's.
constexpr std::uint64_t kBehaviourVersion = 1;

enum class BodyState : unsigned char { Waiting, Dynamic, Frozen, Never };

btVector3 toBt(Vec3 v) {
  return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z));
}

// Counter-clockwise 2D convex hull (x, y) of points [0, n), as indices; ties by index.
std::vector<int> hull2d(const std::vector<Vec3>& p, int n) {
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    if (p[a].x != p[b].x) return p[a].x < p[b].x;
    return p[a].y != p[b].y ? p[a].y < p[b].y : a < b;
  });
  auto turn = [&](int o, int a, int b) {
    return (p[a].x - p[o].x) * (p[b].y - p[o].y) - (p[a].y - p[o].y) * (p[b].x - p[o].x);
  };
  std::vector<int> h(2 * std::size_t(n) + 1);
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && turn(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  h.resize(std::size_t(std::max(0, k - 1)));
  return h;
}

// Drops the hull vertices that add the least area until at most `limit` remain.
void decimate(const std::vector<Vec3>& p, std::vector<int>& h, std::size_t limit) {
  while (h.size() > limit) {
    std::size_t best = 0;
    double bestArea = 1e300;
    for (std::size_t i = 0; i < h.size(); ++i) {
      const Vec3 a = p[h[(i + h.size() - 1) % h.size()]], b = p[h[i]], c = p[h[(i + 1) % h.size()]];
      const double area = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
      if (area < bestArea) {
        bestArea = area;
        best = i;
      }
    }
    h.erase(h.begin() + std::ptrdiff_t(best));
  }
}

// The collision points of a slab (body space, metres): its convex hull, which is the 2D hull of
// the front face and the same vertices on the back face (the back face is the front's central
// projection, so its hull has the same vertices).
std::vector<Vec3> slabHull(const std::vector<Vec3>& v) {
  const int n = int(v.size() / 2);
  std::vector<int> h = hull2d(v, n);
  decimate(v, h, kMaxHullPointsPerFace);
  std::vector<Vec3> out;
  for (int side = 0; side < 2; ++side) {
    for (int i : h) out.push_back(v[i + side * n]);
  }
  return out;
}

// The paper's box: the smallest-area rectangle around the face (rotating calipers over its hull)
// times the slab's depth, as its eight corners (body space, metres).
std::vector<Vec3> slabBox(const std::vector<Vec3>& v) {
  const std::vector<int> h = hull2d(v, int(v.size() / 2));
  double bestArea = 1e300, bestC = 1, bestS = 0;
  Vec3 bestLo, bestHi;
  for (std::size_t e = 0; e < h.size(); ++e) {
    const Vec3 a = v[h[e]], c = v[h[(e + 1) % h.size()]];
    const double len = std::hypot(c.x - a.x, c.y - a.y);
    if (!(len > 0)) continue;
    const double cs = (c.x - a.x) / len, sn = (c.y - a.y) / len;
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const Vec3& p : v) {
      const Vec3 q{cs * p.x + sn * p.y, -sn * p.x + cs * p.y, p.z};
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    const double area = (hi.x - lo.x) * (hi.y - lo.y);
    if (area < bestArea) {
      bestArea = area;
      bestLo = lo;
      bestHi = hi;
      bestC = cs;
      bestS = sn;
    }
  }
  std::vector<Vec3> corners;
  for (int k = 0; k < 8; ++k) {
    const Vec3 q{k & 1 ? bestHi.x : bestLo.x, k & 2 ? bestHi.y : bestLo.y,
                 k & 4 ? bestHi.z : bestLo.z};
    corners.push_back({bestC * q.x - bestS * q.y, bestS * q.x + bestC * q.y, q.z});
  }
  return corners;
}

}  // namespace

struct SimRun::World {
  const SimSetup& setup;
  SimRecord& record;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  bt32BitAxisSweep3 broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::vector<std::vector<btVector3>> hullPoints;  // body space, sim units: for the ground
  GroundContactSettings groundSettings;
  GroundContacts groundContacts{groundSettings};
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btStaticPlaneShape groundShape{btVector3(0, 1, 0), 0};
  std::unique_ptr<btRigidBody> ground;
  std::vector<std::unique_ptr<btConvexHullShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<btScalar> mass;
  std::vector<btVector3> inertia;
  std::vector<BodyState> state;
  std::vector<int> calmSteps;
  std::vector<btTransform> anchor;  // where the current calm window began
  std::vector<int> releaseOrder;    // body indices by (release step, index)
  std::size_t nextRelease = 0;
  int dynamicCount = 0;
  int calmNeeded = 1;
  std::int64_t capStep = 0;

  World(const SimSetup& s, SimRecord& r)
      : setup(s),
        record(r),
        broadphase(btVector3(-2 * kEscapeAway, 2 * kEscapeBelow, -2 * kEscapeAway),
                   btVector3(2 * kEscapeAway, 2 * kEscapeAway, 2 * kEscapeAway),
                   unsigned(s.bodies.size() + 2)),
        groundSettings(settingsFor(s, r, hullPoints)),
        groundContacts(groundSettings) {}

  ~World() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
    if (ground) world.removeRigidBody(ground.get());
  }

  static double thinnestIn(const SimSetup& s) {
    double thinnest = 1e300;
    for (const SimSetup::Body& b : s.bodies) thinnest = std::min(thinnest, b.thickness);
    return thinnest;
  }

  static GroundContactSettings settingsFor(const SimSetup& s, const SimRecord& r,
                                           const std::vector<std::vector<btVector3>>& points) {
    // The fastest expected travel: a fall from twice the object's height plus the fastest release.
    double release = 0;
    for (const Vec3& v : s.schedule.linearVelocity) release = std::max(release, length(v));
    const double thinnest = thinnestIn(s);
    const double fastest = std::sqrt(4 * s.params.gravity * r.scale) + release * r.scale;
    GroundContactSettings g;
    g.hullPoints = &points;
    g.lookAhead =
        btScalar(kGroundLookAhead * fastest * kSimStep + kGroundLevel * thinnest * r.scale);
    g.level = btScalar(kGroundLevel * thinnest * r.scale);
    return g;
  }

  btConvexHullShape* makeShape(const SimSetup::Body& b, CollisionShape kind) {
    std::vector<btVector3> points;
    for (const Vec3& p : kind == CollisionShape::Box ? slabBox(b.points) : slabHull(b.points)) {
      points.push_back(toBt(p * record.scale));
    }
    auto* shape = new btConvexHullShape();
    for (const btVector3& p : points) shape->addPoint(p, false);
    shape->recalcLocalAabb();
    shape->setMargin(btScalar(kMarginFraction * b.thickness * record.scale));
    shape->initializePolyhedralFeatures();  // full contact manifolds between pieces: stable piles
    shapes.emplace_back(shape);
    hullPoints.push_back(std::move(points));
    return shape;
  }

  void createBodies() {
    const SimParams& p = setup.params;
    const btScalar friction = btScalar(std::sqrt(p.friction));        // Bullet multiplies the pair
    const btScalar restitution = btScalar(std::sqrt(p.restitution));  // likewise
    world.setGravity(btVector3(0, btScalar(-p.gravity * record.scale), 0));
    world.getSolverInfo().m_splitImpulsePenetrationThreshold =
        btScalar(-kSplitImpulseDepth * thinnestIn(setup) * record.scale);
    groundContacts.registerOn(dispatcher);

    ground = std::make_unique<btRigidBody>(
        btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &groundShape, btVector3(0, 0, 0)));
    ground->setFriction(friction);
    ground->setRestitution(restitution);
    ground->setUserIndex(-1);
    world.addRigidBody(ground.get());

    const double s3 = record.scale * record.scale * record.scale;
    for (const SimSetup::Body& b : setup.bodies) {
      btCollisionShape* shape = makeShape(b, p.shape);
      const btScalar m = btScalar(p.density * b.volume * s3);
      btVector3 localInertia(0, 0, 0);
      shape->calculateLocalInertia(m, localInertia);
      mass.push_back(m);
      inertia.push_back(localInertia);
      auto body = std::make_unique<btRigidBody>(
          btRigidBody::btRigidBodyConstructionInfo(0, nullptr, shape, btVector3(0, 0, 0)));
      body->setUserIndex(int(bodies.size()));
      btTransform t;
      t.setIdentity();
      t.setOrigin(toBt((b.rest.translation - record.origin) * record.scale));
      body->setWorldTransform(t);
      body->setInterpolationWorldTransform(t);
      body->setFriction(friction);
      body->setRestitution(restitution);
      body->setDamping(btScalar(p.linearDamping), btScalar(p.angularDamping));
      world.addRigidBody(body.get());  // static until released: a collider at its rest pose
      bodies.push_back(std::move(body));
    }
  }

  void pushSample(int i) {
    const btTransform& t = bodies[i]->getWorldTransform();
    const btQuaternion q = t.getRotation();
    const btVector3& o = t.getOrigin();
    record.samples[i].insert(record.samples[i].end(),
                             {float(o.x()), float(o.y()), float(o.z()), float(q.x()), float(q.y()),
                              float(q.z()), float(q.w())});
  }

  static bool finite(const btTransform& t) {
    const btVector3& o = t.getOrigin();
    const btQuaternion q = t.getRotation();
    return std::isfinite(o.x() + o.y() + o.z()) && std::isfinite(q.x() + q.y() + q.z() + q.w());
  }

  void restoreLastSample(int i) {
    const float* f = record.samples[i].data() + record.samples[i].size() - kSampleFloats;
    btTransform t(btQuaternion(f[3], f[4], f[5], f[6]), btVector3(f[0], f[1], f[2]));
    bodies[i]->setWorldTransform(t);
  }

  // Static <-> dynamic: Bullet sorts bodies into its static and dynamic sets when they are added.
  void setMotion(int i, bool dynamic) {
    btRigidBody* b = bodies[i].get();
    world.removeRigidBody(b);
    if (dynamic) {
      b->setMassProps(mass[i], inertia[i]);
      b->setCollisionFlags(b->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT);
    } else {
      b->setMassProps(0, btVector3(0, 0, 0));
      b->setCollisionFlags(b->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    }
    b->updateInertiaTensor();
    b->setInterpolationWorldTransform(b->getWorldTransform());
    world.addRigidBody(b);
    if (dynamic) b->setActivationState(DISABLE_DEACTIVATION);  // our rest rule decides
  }

  void release(int i) {
    setMotion(i, true);
    bodies[i]->setLinearVelocity(toBt(setup.schedule.linearVelocity[i] * record.scale));
    bodies[i]->setAngularVelocity(toBt(setup.schedule.angularVelocity[i]));
    state[i] = BodyState::Dynamic;
    anchor[i] = bodies[i]->getWorldTransform();
    ++dynamicCount;
    pushSample(i);
  }

  void freeze(int i, std::int64_t step) {
    bodies[i]->setLinearVelocity(btVector3(0, 0, 0));
    bodies[i]->setAngularVelocity(btVector3(0, 0, 0));
    setMotion(i, false);
    state[i] = BodyState::Frozen;
    record.freezeStep[i] = step;
    --dynamicCount;
  }

  void releaseDue(std::int64_t step) {
    while (nextRelease < releaseOrder.size() &&
           record.releaseStep[releaseOrder[nextRelease]] == step) {
      release(releaseOrder[nextRelease++]);
    }
  }

  static bool escaped(const btVector3& o) {
    return o.y() < kEscapeBelow || o.y() > kEscapeAway || std::abs(o.x()) > kEscapeAway ||
           std::abs(o.z()) > kEscapeAway;
  }

  // The rest rule, after each step: a body that has stayed within restSpeed x restDuration of
  // where its calm window began, and turned less than restSpin x restDuration, for a whole
  // window, is frozen. Judging the net motion over the window (not the speed) also settles the
  // contact jitter of a pile. A body still moving kSettleGrace s after its release has its
  // thresholds raised steadily, so every run ends.
  void settle(int i, std::int64_t step) {
    const btTransform& t = bodies[i]->getWorldTransform();
    const double age = double(step - record.releaseStep[i]) * kSimStep;
    const double loosen = 1.0 + std::max(0.0, age - kSettleGrace) / kSettleRamp;
    const double window = calmNeeded * kSimStep * loosen;
    const double moved = (t.getOrigin() - anchor[i].getOrigin()).length();
    const double turned = t.getRotation().angleShortestPath(anchor[i].getRotation());
    const double speed = setup.params.restSpeed * kSimHeight;  // object heights -> sim units
    if (moved <= speed * window && turned <= setup.params.restSpin * window) {
      ++calmSteps[i];
    } else {
      calmSteps[i] = 0;
      anchor[i] = t;
    }
    if (calmSteps[i] >= calmNeeded || escaped(t.getOrigin())) freeze(i, step);
  }

  void start() {
    const std::size_t n = setup.bodies.size();
    state.assign(n, BodyState::Waiting);
    calmSteps.assign(n, 0);
    anchor.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (record.releaseStep[i] < 0) {
        state[i] = BodyState::Never;
      } else {
        releaseOrder.push_back(int(i));
      }
    }
    std::stable_sort(releaseOrder.begin(), releaseOrder.end(),
                     [&](int a, int b) { return record.releaseStep[a] < record.releaseStep[b]; });
    calmNeeded = std::max(1, int(std::ceil(setup.params.restDuration / kSimStep)));
    capStep = std::int64_t(std::ceil(setup.params.maxDuration / kSimStep));
    createBodies();
    releaseDue(0);
    updateFinished();
  }

  // The hang guard: whatever still moves at maxDuration stops there; later releases never come.
  void cap(std::int64_t step) {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (state[i] != BodyState::Dynamic) continue;
      freeze(int(i), step);
      record.capped = true;
    }
    for (; nextRelease < releaseOrder.size(); ++nextRelease) {
      record.releaseStep[releaseOrder[nextRelease]] = -1;
    }
  }

  void updateFinished() {
    if (dynamicCount == 0 && nextRelease >= releaseOrder.size()) record.finished = true;
  }

  void step() {
    world.stepSimulation(btScalar(kSimStep), 0, btScalar(kSimStep));
    const std::int64_t k = record.endStep + 1;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (state[i] != BodyState::Dynamic) continue;
      // A body the solver blew up (absurd input) stops where it last was; never NaN poses.
      const bool blownUp = !finite(bodies[i]->getWorldTransform());
      if (blownUp) restoreLastSample(int(i));
      pushSample(int(i));
      if (blownUp) {
        freeze(int(i), k);
      } else {
        settle(int(i), k);
      }
    }
    releaseDue(k);
    record.endStep = k;
    if (k >= capStep) cap(k);
    updateFinished();
  }
};

SimRun::SimRun(const SimSetup& setup, SimRecord& record)
    : world_(std::make_unique<World>(setup, record)) {
  ++gRunsStarted;
  world_->start();
}

SimRun::~SimRun() = default;

void SimRun::advanceTo(std::int64_t step) {
  while (!world_->record.finished && world_->record.endStep < step) world_->step();
}

std::uint64_t simRunsStarted() {
  return gRunsStarted.load();
}

std::vector<double> simBehaviour() {
  return {double(kBehaviourVersion),
          kSimHeight,
          double(kMaxHullPointsPerFace),
          kMarginFraction,
          kEscapeBelow,
          kEscapeAway,
          kGroundLookAhead,
          kGroundLevel,
          kSettleGrace,
          kSettleRamp,
          kSplitImpulseDepth,
          double(BT_BULLET_VERSION),
          double(sizeof(btScalar))};
}

}  // namespace crackfx
