// The live Bullet run: one world, fixed 1/240 s steps, bodies created in fragment order, and our
// own rest rule (a piece that has stayed put long enough is frozen: made static at its exact
// transform), because Bullet's sleeping never settles a pile that is one contact island.
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "simulation/sim_dispatch.h"
#include "simulation/sim_ground.h"
#include "simulation/sim_internal.h"
#include "simulation/sim_shapes.h"

namespace crackfx {

namespace {

std::atomic<std::uint64_t> gRunsStarted{0};

constexpr double kMarginFraction = 0.01;  // collision margin, of the thickness (kept tiny: the
                                          // polyhedral contacts and the ground use the hull itself)
constexpr double kGapFraction = 0.005;    // of the thickness: the parts' inset beyond the margin,
                                          // so pieces touching at rest start this far apart
constexpr double kEscapeBelow = -1.0 * kSimHeight;  // one object height under the ground
constexpr double kEscapeAway = 60.0 * kSimHeight;   // object heights away, sideways or up
constexpr double kGroundLookAhead = 1.25;           // steps of the fastest expected travel
constexpr double kGroundLevel = 0.05;               // of the thinnest thickness
// The rest rule's clock runs in fall times, sqrt(object height / gravity) (a cup: 0.17 s, a
// house: 0.78 s), so pieces of any size settle in proportion.
constexpr double kSettleGrace = 1.5;    // fall times after release before the rest rule loosens
constexpr double kSettleRamp = 0.1;     // fall times for each further multiple of the thresholds
constexpr double kStillGravity = 9.81;  // m/s^2: the fall time's gravity when there is none
constexpr double kSplitImpulseDepth = 0.04;  // of the thinnest thickness: deeper -> split impulse

// Bump whenever the simulated motion changes in a way the constants above do not show (contact
// handling, the rest rule, the order of operations): it is part of every cache key, so files
// written by an older build are never read as this one's.
constexpr std::uint64_t kBehaviourVersion = 4;

enum class BodyState : unsigned char { Waiting, Dynamic, Frozen, Never };

btVector3 toBt(Vec3 v) {
  return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z));
}

btQuaternion toBt(const Quat& q) {
  return btQuaternion(btScalar(q.x), btScalar(q.y), btScalar(q.z), btScalar(q.w));
}

}  // namespace

struct SimRun::World {
  const SimSetup& setup;
  SimRecord& record;
  btDefaultCollisionConfiguration config;
  ParallelDispatcher dispatcher{&config};  // the narrowphase on several threads, same bits
  bt32BitAxisSweep3 broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::vector<std::vector<btVector3>> hullPoints;  // principal frame, sim units: for the ground
  GroundContactParams groundParams;
  GroundContacts groundContacts{groundParams};
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btStaticPlaneShape groundShape{btVector3(0, 1, 0), 0};
  std::unique_ptr<btRigidBody> ground;
  std::vector<std::unique_ptr<btConvexHullShape>> parts;
  std::vector<std::unique_ptr<btCompoundShape>> compounds;  // only for pieces of several parts
  std::vector<btTransform> principal;    // principal frame -> body frame (Bullet's body frame is
                                         // the principal one: its inertia is diagonal)
  std::vector<btTransform> toBodyFrame;  // principal[i].inverse(), computed once per body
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
  double fallTime = 1;  // seconds: sqrt(object height / gravity)
  std::int64_t capStep = 0;

  World(const SimSetup& s, SimRecord& r)
      : setup(s),
        record(r),
        broadphase(btVector3(-2 * kEscapeAway, 2 * kEscapeBelow, -2 * kEscapeAway),
                   btVector3(2 * kEscapeAway, 2 * kEscapeAway, 2 * kEscapeAway),
                   unsigned(s.bodies.size() + 2)),
        groundParams(groundParamsFor(s, r, hullPoints)),
        groundContacts(groundParams) {}

  ~World() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
    if (ground) world.removeRigidBody(ground.get());
  }

  static double thinnestIn(const SimSetup& s) {
    double thinnest = 1e300;
    for (const SimSetup::Body& b : s.bodies) thinnest = std::min(thinnest, b.thickness);
    return thinnest;
  }

  static GroundContactParams groundParamsFor(const SimSetup& s, const SimRecord& r,
                                             const std::vector<std::vector<btVector3>>& points) {
    // The fastest expected travel: a fall from twice the object's height plus the fastest release.
    double release = 0;
    for (const Vec3& v : s.schedule.linearVelocity) release = std::max(release, length(v));
    const double thinnest = thinnestIn(s);
    const double fastest = std::sqrt(4 * s.params.gravity * r.scale) + release * r.scale;
    GroundContactParams g;
    g.hullPoints = &points;
    g.lookAhead =
        btScalar(kGroundLookAhead * fastest * kSimStep + kGroundLevel * thinnest * r.scale);
    g.level = btScalar(kGroundLevel * thinnest * r.scale);
    return g;
  }

  // One convex part (inset by the margin and a gap) as a hull in the principal frame.
  btConvexHullShape* makeHull(const std::vector<Vec3>& part, double margin) {
    const double s = record.scale;
    auto* hull = new btConvexHullShape();
    for (const Vec3& p : part) hull->addPoint(toBt(p * s), false);
    hull->recalcLocalAabb();
    hull->setMargin(btScalar(margin * s));
    hull->initializePolyhedralFeatures();  // full contact manifolds between pieces: stable piles
    parts.emplace_back(hull);
    return hull;
  }

  // The body's collision shape, in the principal frame: a piece of one convex part collides as
  // that bare hull (no compound: Bullet's compound algorithm and its child tree cost more per
  // pair than the hull test itself), a piece of several as a compound of its hulls. Sets the
  // body's inertia per kilogram.
  btCollisionShape* makeShape(const SimSetup::Body& b, CollisionShape kind, btVector3& inertia) {
    const double margin = kMarginFraction * b.thickness;
    const BodyGeometry g =
        bodyGeometry(b.points, b.face, kind, margin + kGapFraction * b.thickness);
    const double s = record.scale;
    btCollisionShape* shape = nullptr;
    if (g.parts.size() == 1) {
      shape = makeHull(g.parts.front(), margin);
    } else {
      auto* compound = new btCompoundShape(true);
      btTransform identity;
      identity.setIdentity();
      for (const std::vector<Vec3>& part : g.parts) {
        compound->addChildShape(identity, makeHull(part, margin));
      }
      compounds.emplace_back(compound);
      shape = compound;
    }
    std::vector<btVector3> ground;
    for (const Vec3& p : g.groundPoints) ground.push_back(toBt(p * s));
    hullPoints.push_back(std::move(ground));
    principal.emplace_back(toBt(g.principal));
    toBodyFrame.push_back(principal.back().inverse());
    inertia = toBt(g.inertia * (s * s));
    return shape;
  }

  void createBodies() {
    const SimParams& p = setup.params;
    const btScalar friction = btScalar(std::sqrt(p.friction));        // Bullet multiplies the pair
    const btScalar restitution = btScalar(std::sqrt(p.restitution));  // likewise
    world.setGravity(btVector3(0, btScalar(-p.gravity * record.scale), 0));
    // A static body (the ground, a piece waiting for its release or frozen) never moves while it
    // is in the world: setMotion re-adds a body whenever it changes, which sets its box. By
    // default Bullet recomputed every static box on every step, to the same bits (in a bake of
    // the 300-piece house shot the boxes' updates fell from 0.6% to 0.3% of the samples: Bullet's
    // collision detection is 83% of the run, its solver 15%, our own code around it 1-2%).
    world.setForceUpdateAllAabbs(false);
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
      btVector3 perKilogram;
      btCollisionShape* shape = makeShape(b, p.shape, perKilogram);
      const btScalar m = btScalar(p.density * b.volume * s3);
      mass.push_back(m);
      inertia.push_back(perKilogram * m);
      auto body = std::make_unique<btRigidBody>(
          btRigidBody::btRigidBodyConstructionInfo(0, nullptr, shape, btVector3(0, 0, 0)));
      body->setUserIndex(int(bodies.size()));
      btTransform rest(toBt(b.rest.rotation),
                       toBt((b.rest.translation - record.origin) * record.scale));
      const btTransform t = rest * principal.back();
      body->setWorldTransform(t);
      body->setInterpolationWorldTransform(t);
      body->setFriction(friction);
      body->setRestitution(restitution);
      body->setDamping(btScalar(p.linearDamping), btScalar(p.angularDamping));
      world.addRigidBody(body.get());  // static until released: a collider at its rest pose
      bodies.push_back(std::move(body));
    }
  }

  // Samples are poses of the fragment's own body frame.
  void pushSample(int i) {
    const btTransform t = bodies[i]->getWorldTransform() * toBodyFrame[i];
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
    bodies[i]->setWorldTransform(t * principal[i]);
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
  // contact jitter of a pile. A body still moving kSettleGrace fall times after its release has
  // its thresholds raised steadily (one more multiple every kSettleRamp fall times), so every run
  // ends.
  void settle(int i, std::int64_t step) {
    const btTransform& t = bodies[i]->getWorldTransform();
    const double age = double(step - record.releaseStep[i]) * kSimStep;
    const double loosen =
        1.0 + std::max(0.0, age - kSettleGrace * fallTime) / (kSettleRamp * fallTime);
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
    const double gravity = setup.params.gravity > 0 ? setup.params.gravity : kStillGravity;
    fallTime = std::sqrt(kSimHeight / record.scale / gravity);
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

void SimRun::advanceTo(std::int64_t step, int threads) {
  world_->dispatcher.setThreads(threads);
  while (!world_->record.finished && world_->record.endStep < step) world_->step();
}

std::uint64_t SimRun::callsOnThreads() const {
  return world_->dispatcher.callsOnThreads();
}

std::uint64_t SimRun::partCallsOnThreads() const {
  return world_->dispatcher.partCallsOnThreads();
}

std::uint64_t simRunsStarted() {
  return gRunsStarted.load();
}

std::vector<double> simBehaviour() {
  return {double(kBehaviourVersion),
          kSimHeight,
          double(kMaxHullPointsPerFace),
          kMarginFraction,
          kGapFraction,
          kEscapeBelow,
          kEscapeAway,
          kGroundLookAhead,
          kGroundLevel,
          kSettleGrace,
          kSettleRamp,
          kStillGravity,
          kSplitImpulseDepth,
          double(BT_BULLET_VERSION),
          double(sizeof(btScalar))};
}

}  // namespace crackfx
