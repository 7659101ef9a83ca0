#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <thread>

#include "sim_fixtures.h"
#include "simulation/sim_internal.h"

namespace crackfx {
namespace {

using fixtures::FallingScene;
using fixtures::fallingScene;

SimSetup setupOf(const FallingScene& s, const SimParams& params = defaultSimParams()) {
  SimSetup setup;
  for (const Fragment& f : s.fragments) setup.bodies.push_back(simBody(f));
  setup.schedule = s.schedule;
  setup.params = params;
  return setup;
}

// A run to its end, as a timeline does it.
struct WholeRun {
  SimSetup setup;
  SimRecord record;
  explicit WholeRun(SimSetup s) : setup(std::move(s)) {
    simFrame(setup, record.origin, record.scale);
    releaseSteps(setup.schedule, record.t0, record.releaseStep);
    record.freezeStep.assign(setup.bodies.size(), -1);
    record.samples.assign(setup.bodies.size(), {});
    SimRun run(setup, record);
    run.advanceTo(std::numeric_limits<std::int64_t>::max());
  }
};

bool samePoses(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Pose)) == 0;
}

// Lowest point of every fragment over every recorded step, in thicknesses (negative: under the
// ground), during the fall and once at rest.
void sinkDepths(const FallingScene& s, const SimRecord& r, double& fall, double& rest) {
  fall = rest = 0;
  for (std::size_t i = 0; i < s.fragments.size(); ++i) {
    const Fragment& f = s.fragments[i];
    for (std::int64_t k = 0; k <= r.endStep; ++k) {
      const Pose p = r.pose(int(i), k, f.rest);
      double low = 1e300;
      for (const Vec3& v : f.vertices) low = std::min(low, transform(p, v).y / f.thickness);
      fall = std::min(fall, low);
      if (k == r.endStep) rest = std::min(rest, low);
    }
  }
}

TEST(Simulation, AFallingCupSettlesEveryFragmentIsFrozenAndStaysStill) {
  const FallingScene s = fallingScene(20, 15, 0.3);  // 300 fragments
  ASSERT_EQ(s.fragments.size(), 300u);
  const WholeRun run(setupOf(s));
  const SimRecord& r = run.record;
  ASSERT_TRUE(r.finished);
  EXPECT_FALSE(r.capped);
  for (std::size_t i = 0; i < s.fragments.size(); ++i) {
    EXPECT_GE(r.releaseStep[i], 0);
    EXPECT_GE(r.freezeStep[i], r.releaseStep[i]) << "fragment " << i;
  }
  const double restTime = r.t0 + double(r.endStep) * kSimStep;
  EXPECT_LT(restTime, 8.0);  // default tuning: well before the 30 s hang guard
  // Every later time has the very same poses.
  std::vector<Pose> atRest, later, muchLater;
  auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  ASSERT_TRUE(timeline->posesAt(restTime, atRest).ok());
  ASSERT_TRUE(timeline->posesAt(restTime + 1.0 / 24, later).ok());
  ASSERT_TRUE(timeline->posesAt(restTime + 100, muchLater).ok());
  EXPECT_TRUE(samePoses(atRest, later));
  EXPECT_TRUE(samePoses(atRest, muchLater));
  EXPECT_EQ(timeline->restTime(), restTime);
  // The fragments fell: the pile is lower than the object stood.
  double restHeight = 0, standingHeight = 0;
  for (std::size_t i = 0; i < s.fragments.size(); ++i) {
    restHeight = std::max(restHeight, atRest[i].translation.y);
    standingHeight = std::max(standingHeight, s.fragments[i].rest.translation.y);
  }
  EXPECT_LT(restHeight, 0.5 * standingHeight);
}

TEST(Simulation, NoFragmentSinksIntoTheGroundBeyondAFractionOfItsThickness) {
  for (double height : {0.3, 6.0}) {
    const FallingScene s = fallingScene(12, 10, height);
    const WholeRun run(setupOf(s));
    double fall, rest;
    sinkDepths(s, run.record, fall, rest);
    // While the wall collapses the bottom pieces carry the pile for a few steps; at rest they lie
    // on the ground.
    EXPECT_GT(fall, -0.35) << height << " m";
    EXPECT_GT(rest, -0.05) << height << " m";
  }
}

// The rest rule's clock runs in fall times, sqrt(height / g): a 30 cm cup and a 6 m house of the
// same pieces come to rest after a like number of them (with the rule in absolute seconds the
// cup took 21 fall times to the house's 4.5).
TEST(Simulation, ACupAndAHouseComeToRestInProportionToTheirFallTimes) {
  double falls[2];
  for (int k = 0; k < 2; ++k) {
    const double height = k == 0 ? 0.3 : 6.0;
    const WholeRun run(setupOf(fallingScene(20, 15, height)));
    ASSERT_TRUE(run.record.finished);
    EXPECT_FALSE(run.record.capped);
    falls[k] = double(run.record.endStep) * kSimStep / std::sqrt(height / 9.81);
    EXPECT_LT(falls[k], 8.0) << height << " m";
  }
  EXPECT_LT(std::max(falls[0], falls[1]), 2.0 * std::min(falls[0], falls[1]))
      << "cup " << falls[0] << ", house " << falls[1] << " fall times";
}

TEST(Simulation, TwoFreshWorldsGiveTheSameBits) {
  const FallingScene s = fallingScene(10, 8, 0.3);
  const WholeRun a(setupOf(s));
  // Disturb the heap between the runs: addresses must not matter.
  std::vector<std::unique_ptr<char[]>> junk;
  for (int i = 0; i < 1000; ++i) junk.emplace_back(new char[std::size_t(17 + (i * 7919) % 4096)]);
  const WholeRun b(setupOf(s));
  EXPECT_EQ(a.record.endStep, b.record.endStep);
  EXPECT_EQ(a.record.freezeStep, b.record.freezeStep);
  ASSERT_EQ(a.record.samples.size(), b.record.samples.size());
  for (std::size_t i = 0; i < a.record.samples.size(); ++i) {
    ASSERT_EQ(a.record.samples[i].size(), b.record.samples[i].size());
    EXPECT_EQ(std::memcmp(a.record.samples[i].data(), b.record.samples[i].data(),
                          a.record.samples[i].size() * sizeof(float)),
              0)
        << "fragment " << i;
  }
}

TEST(Simulation, FramesInReverseOrderEqualFramesInOrder) {
  const FallingScene s = fallingScene(10, 8, 0.3);
  std::vector<double> times;
  for (int frame = 0; frame < 24 * 5; ++frame) times.push_back(frame / 24.0);
  std::vector<std::vector<Pose>> forward(times.size()), backward(times.size());
  purgeSimulationCache();
  auto first = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  for (std::size_t i = 0; i < times.size(); ++i)
    ASSERT_TRUE(first->posesAt(times[i], forward[i]).ok());
  first.reset();
  purgeSimulationCache();
  auto second = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  for (std::size_t i = times.size(); i-- > 0;)
    ASSERT_TRUE(second->posesAt(times[i], backward[i]).ok());
  for (std::size_t i = 0; i < times.size(); ++i)
    EXPECT_TRUE(samePoses(forward[i], backward[i])) << times[i];
}

TEST(Simulation, BeforeTheFirstReleaseFragmentsRestWithoutSimulating) {
  const FallingScene s = fallingScene(6, 5, 0.3, 2.0);
  purgeSimulationCache();
  const std::uint64_t runs = simRunsStarted();
  auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  std::vector<Pose> poses;
  ASSERT_TRUE(timeline->posesAt(1.5, poses).ok());
  ASSERT_EQ(poses.size(), s.fragments.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(std::memcmp(&poses[i], &s.fragments[i].rest, sizeof(Pose)), 0);
  }
  EXPECT_EQ(simRunsStarted(), runs);
  EXPECT_EQ(timeline->restTime(), kNever);
  ASSERT_TRUE(timeline->posesAt(2.3, poses).ok());
  EXPECT_EQ(simRunsStarted(), runs + 1);
}

TEST(Simulation, FractionalStepsInterpolateBetweenTheStepsAround) {
  const FallingScene s = fallingScene(6, 5, 0.3);
  auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  const double t0 = s.schedule.time[0];
  std::vector<Pose> a, b, mid;
  ASSERT_TRUE(timeline->posesAt(t0 + 40 * kSimStep, a).ok());
  ASSERT_TRUE(timeline->posesAt(t0 + 41 * kSimStep, b).ok());
  ASSERT_TRUE(timeline->posesAt(t0 + 40.5 * kSimStep, mid).ok());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec3 m = (a[i].translation + b[i].translation) * 0.5;
    EXPECT_NEAR(mid[i].translation.y, m.y, 1e-6);
    EXPECT_NEAR(mid[i].translation.x, m.x, 1e-6);
    const Quat& q = mid[i].rotation;
    EXPECT_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, 1e-12);
  }
}

TEST(Simulation, AFragmentNeverReleasedStaysAStaticColliderAtRest) {
  FallingScene s = fallingScene(6, 5, 0.3);
  for (std::size_t i = 0; i < s.fragments.size(); i += 2) s.schedule.time[i] = kNever;
  const WholeRun run(setupOf(s));
  ASSERT_TRUE(run.record.finished);
  auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  std::vector<Pose> poses;
  ASSERT_TRUE(timeline->posesAt(6.0, poses).ok());
  for (std::size_t i = 0; i < s.fragments.size(); ++i) {
    const bool same = std::memcmp(&poses[i], &s.fragments[i].rest, sizeof(Pose)) == 0;
    EXPECT_EQ(same, i % 2 == 0) << "fragment " << i;
  }
}

TEST(Simulation, ReleaseVelocityIsApplied) {
  // One fragment thrown up and sideways: ballistic until it lands.
  FallingScene s = fallingScene(1, 1, 1.0);
  s.schedule.linearVelocity[0] = {1.0, 3.0, 0.0};
  s.schedule.angularVelocity[0] = {0, 0, 0};
  auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  std::vector<Pose> poses;
  const double t = 0.2, t0 = s.schedule.time[0];
  ASSERT_TRUE(timeline->posesAt(t0 + t, poses).ok());
  const Vec3 moved = poses[0].translation - s.fragments[0].rest.translation;
  EXPECT_NEAR(moved.x, 1.0 * t, 0.01);
  EXPECT_NEAR(moved.y, 3.0 * t - 0.5 * 9.81 * t * t, 0.01);
}

TEST(Simulation, BoxShapesSettleToo) {
  const FallingScene s = fallingScene(8, 6, 0.3);
  SimParams p = defaultSimParams();
  p.shape = CollisionShape::Box;
  const WholeRun run(setupOf(s, p));
  EXPECT_TRUE(run.record.finished);
  EXPECT_FALSE(run.record.capped);
}

TEST(Simulation, TheHangGuardStopsEverythingAndWarns) {
  ReleaseParams release = defaultReleaseParams();
  release.burst = 3;
  const FallingScene s = fallingScene(6, 5, 0.3, 1.0, release);
  SimParams p = defaultSimParams();
  p.maxDuration = 0.2;  // the pieces are still in the air
  auto timeline = acquireTimeline(s.fragments, s.schedule, p, {});
  std::vector<Pose> poses;
  Diagnostics d;
  ASSERT_TRUE(timeline->posesAt(5.0, poses, &d).ok());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("come to rest"), std::string::npos);
  EXPECT_NEAR(timeline->restTime(), s.schedule.time[0] + 0.2, 1e-9);
}

// The cut-off warning says the time as set (not truncated to whole seconds) and is given on the
// frames at and after the cut-off only, each once, whatever order they are asked in.
TEST(Simulation, TheHangGuardWarningNamesTheTimeOnTheFramesFromTheCutOffOn) {
  ReleaseParams release = defaultReleaseParams();
  release.burst = 3;
  const FallingScene s = fallingScene(6, 5, 0.3, 1.0, release);
  SimParams p = defaultSimParams();
  p.maxDuration = 0.5;
  purgeSimulationCache();
  auto timeline = acquireTimeline(s.fragments, s.schedule, p, {});
  const double cut = s.schedule.time[0] + 0.5;
  std::vector<Pose> poses;
  for (double t : {cut + 1.0, cut - 0.1, cut, s.schedule.time[0] - 0.5, cut + 0.01, cut - 0.01}) {
    Diagnostics d;
    ASSERT_TRUE(timeline->posesAt(t, poses, &d).ok());
    if (t < cut - 1e-9) {
      EXPECT_TRUE(d.warnings.empty()) << t;
      continue;
    }
    ASSERT_EQ(d.warnings.size(), 1u) << t;
    EXPECT_NE(d.warnings[0].find(" 0.5 s after the release"), std::string::npos) << d.warnings[0];
  }
}

TEST(Simulation, APieceFlyingOffIsFrozenAndTheRunEnds) {
  FallingScene s = fallingScene(2, 2, 0.3);
  s.schedule.linearVelocity[1] = {500.0, 0, 0};  // leaves the scene sideways at once
  const WholeRun run(setupOf(s));
  EXPECT_TRUE(run.record.finished);
  EXPECT_FALSE(run.record.capped);
  EXPECT_LT(run.record.freezeStep[1] - run.record.releaseStep[1], 240);
}

TEST(Simulation, BadInputGivesAClearMessage) {
  const FallingScene s = fallingScene(3, 3, 0.3);
  std::vector<Pose> poses;
  ReleaseSchedule nan = s.schedule;
  nan.linearVelocity[2].y = std::nan("");
  Status st = acquireTimeline(s.fragments, nan, defaultSimParams(), {})->posesAt(2.0, poses);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("fragment"), std::string::npos);

  ReleaseSchedule shorter = s.schedule;
  shorter.time.pop_back();
  EXPECT_FALSE(
      acquireTimeline(s.fragments, shorter, defaultSimParams(), {})->posesAt(2.0, poses).ok());

  SimParams bouncy = defaultSimParams();
  bouncy.restitution = 2;
  st = acquireTimeline(s.fragments, s.schedule, bouncy, {})->posesAt(2.0, poses);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("Restitution"), std::string::npos);
  for (double bad : {0.0, -1.0, std::nan("")}) {
    SimParams p = defaultSimParams();
    p.density = bad;
    EXPECT_FALSE(validate(p).ok());
  }

  st = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {})
           ->posesAt(std::nan(""), poses);
  EXPECT_FALSE(st.ok());

  std::vector<Fragment> many(std::size_t(kMaxSimulatedFragments) + 1, s.fragments[0]);
  ReleaseSchedule manyReleases;
  manyReleases.time.assign(many.size(), 1.0);
  manyReleases.linearVelocity.assign(many.size(), Vec3{});
  manyReleases.angularVelocity.assign(many.size(), Vec3{});
  st = acquireTimeline(many, manyReleases, defaultSimParams(), {})->posesAt(2.0, poses);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("lower Front Cell Count or Back Cell Count"), std::string::npos);

  std::vector<Fragment> broken = s.fragments;
  broken[0].vertices[3].x = std::nan("");
  EXPECT_FALSE(
      acquireTimeline(broken, s.schedule, defaultSimParams(), {})->posesAt(2.0, poses).ok());
}

TEST(Simulation, ConcurrentRendersOfOneTimelineAgree) {
  const FallingScene s = fallingScene(8, 6, 0.3);
  purgeSimulationCache();
  auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  std::vector<std::vector<Pose>> results(4);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&, k] { timeline->posesAt(1.0 + 0.5 * (4 - k), results[k]); });
  }
  for (auto& t : threads) t.join();
  purgeSimulationCache();
  auto alone = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  for (int k = 0; k < 4; ++k) {
    std::vector<Pose> expected;
    ASSERT_TRUE(alone->posesAt(1.0 + 0.5 * (4 - k), expected).ok());
    EXPECT_TRUE(samePoses(results[k], expected)) << k;
  }
}

}  // namespace
}  // namespace crackfx

namespace crackfx {
namespace {

// The very first request of a fresh timeline may be the release time itself (a farm node whose
// first frame is the release frame): step 0 must be simulated, not assumed known.
TEST(Simulation, AFreshTimelineAnswersTheReleaseTimeItself) {
  using namespace fixtures;
  const FallingScene s = fallingScene(4, 3, 0.3, 1.0);
  purgeSimulationCache();
  auto timeline = acquireTimeline(s.fragments, s.schedule, defaultSimParams(), {});
  double first = kNever;
  for (double t : s.schedule.time) first = std::min(first, t);
  std::vector<Pose> poses;
  ASSERT_TRUE(timeline->posesAt(first, poses).ok());
  ASSERT_EQ(poses.size(), s.fragments.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(poses[i].translation.y, s.fragments[i].rest.translation.y, 1e-6) << i;
  }
}

}  // namespace
}  // namespace crackfx
