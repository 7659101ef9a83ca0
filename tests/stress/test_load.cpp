// The plug-in under load inside our host (crackfx::host, the real CrackFX.ofx.bundle in
// process): instances created and destroyed by the thousand with memory flat, and several
// instances with different parameters rendering at once on more threads than the machine has
// cores, each in a random frame order with parameter changes between renders; every frame must
// equal, bit for bit, the same frame rendered alone.
//
// CRACKFX_SOAK=N multiplies the work (cycles, rounds) for a longer soak:
//   CRACKFX_SOAK=20 build/tests/stress/test_load
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "job/render_job.h"
#include "job/session.h"

#if defined(__SANITIZE_ADDRESS__)
#define CRACKFX_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CRACKFX_ASAN 1
#endif
#endif
#ifdef CRACKFX_ASAN
#include <sanitizer/lsan_interface.h>
// The sanitizer runtime's count of heap bytes in use (gcc ships no allocator_interface.h).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace crackfx::job {
namespace {

int soak() {
  const char* text = std::getenv("CRACKFX_SOAK");
  const int n = text ? std::atoi(text) : 1;
  return n > 0 ? n : 1;
}

// Resident memory of this process, in bytes.
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * double(::sysconf(_SC_PAGESIZE));
}

// Heap bytes in use (allocated, not yet freed): ASan's count under ASan (its freed blocks wait
// in quarantine, so resident memory grows there without a leak), glibc's otherwise.
double heapBytesInUse() {
#ifdef CRACKFX_ASAN
  return double(__sanitizer_get_current_allocated_bytes());
#else
  return double(mallinfo2().uordblks);
#endif
}

// Under LeakSanitizer: the number of leaks it finds now (memory no pointer reaches), reported on
// stderr; 0 in other builds, which have no leak checker.
int leaksNow() {
#ifdef CRACKFX_ASAN
  return __lsan_do_recoverable_leak_check();
#else
  return 0;
#endif
}

class QuietUi : public host::HostUi {
 public:
  void message(const std::string&, const std::string& type, const std::string& text) override {
    if (type == "error") errors.push_back(text);
  }
  std::vector<std::string> errors;
};

// A 160 x 90 shot: a disc on a two-tone background, its lower half the front matte.
struct Shot {
  std::shared_ptr<const Image> plate, front, back;
};

Shot makeShot() {
  const int w = 160, h = 90;
  auto plate = std::make_shared<Image>(w, h, 4), front = std::make_shared<Image>(w, h, 1),
       back = std::make_shared<Image>(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double dx = x - 80.0, dy = y - 50.0;
      const bool inside = dx * dx + dy * dy < 30.0 * 30.0;
      float* p = plate->at(x, y);
      p[0] = inside ? 0.8f : 0.1f;
      p[1] = inside ? 0.4f : (y < 40 ? 0.3f : 0.5f);
      p[2] = inside ? 0.1f : 0.6f;
      p[3] = 1.0f;
      front->at(x, y)[0] = inside && dy < 0 ? 1.0f : 0.0f;
      back->at(x, y)[0] = inside ? 1.0f : 0.0f;
    }
  }
  return {plate, front, back};
}

// One instance's parameters: its fixed settings and, per render, one more change.
struct InstanceSetup {
  std::vector<std::string> base;
  std::vector<std::vector<std::string>> changes;  // applied before the render of that index
};

std::vector<InstanceSetup> setups() {
  return {
      {{"frontCellCount=12", "backCellCount=8", "frontSeed=3"},
       {{"crackWidth=2"}, {"crackWidth=4"}, {"output=Fragments"}, {"output=Beauty"}}},
      {{"frontCellCount=20", "backCellCount=6", "burst=1", "spin=2"},
       {{"output=Depth"}, {"output=Beauty"}, {"inkOpacity=0.5"}, {"inkOpacity=1"}}},
      {{"frontCellCount=8", "backCellCount=8", "releaseMode=Per Piece", "shutterAngle=180",
        "motionBlurSamples=3"},
       {{"zigAmplitude=1"}, {"zigAmplitude=3"}, {"output=Motion"}, {"output=Beauty"}}},
      {{"frontCellCount=15", "backCellCount=10", "view=Cells"},
       {{"view=Final"}, {"view=Crack Graph"}, {"view=Final"}, {"shadowDarkness=0.8"}}},
  };
}

const std::vector<int> kFrames = {1, 2, 3, 5, 8, 12, 18, 26};

class LoadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SessionOptions options;
    options.threads = 2;
    options.pluginPaths = {std::string(CRACKFX_BUNDLE_DIR) + "/CrackFX.ofx.bundle"};
    options.standardPaths = false;
    options.ui = &ui;
    Status status = Session::open(options, &session);
    ASSERT_TRUE(status.ok()) << status.message();
    status = session->findPlugin(kCrackfxEffectId, &plugin);
    ASSERT_TRUE(status.ok()) << status.message();
    shot = makeShot();
  }

  std::unique_ptr<host::Instance> create() {
    host::ProjectSettings project;
    project.width = shot.plate->width;
    project.height = shot.plate->height;
    project.firstFrame = 1;
    project.lastFrame = 30;
    std::unique_ptr<host::Instance> instance;
    Status status = host::Instance::create(
        *plugin, kOfxImageEffectContextGeneral, project,
        {{"Source", std::make_shared<host::StillSource>(shot.plate, "plate")},
         {"FrontMatte", std::make_shared<host::StillSource>(shot.front, "front")},
         {"BackMatte", std::make_shared<host::StillSource>(shot.back, "back")}},
        &instance);
    EXPECT_TRUE(status.ok()) << status.message();
    return instance;
  }

  static Status set(host::Instance& instance, const std::vector<std::string>& args) {
    std::vector<ParamSetting> settings;
    for (const std::string& arg : args) {
      ParamSetting s;
      if (Status st = parseSetting(arg, &s); !st) return st;
      settings.push_back(s);
    }
    return applySettings(instance, settings, 1.0);
  }

  // Frame `frame` of setup `s` after `changes` changes, rendered alone in a fresh instance.
  Image alone(const InstanceSetup& s, int changes, int frame) {
    std::unique_ptr<host::Instance> instance = create();
    EXPECT_TRUE(set(*instance, s.base).ok());
    for (int c = 0; c < changes; ++c) EXPECT_TRUE(set(*instance, s.changes[c]).ok());
    Image out;
    Status status = instance->renderFrame(frame, 1, &out);
    EXPECT_TRUE(status.ok()) << status.message();
    return out;
  }

  QuietUi ui;
  std::unique_ptr<Session> session;
  host::Plugin* plugin = nullptr;
  Shot shot;
};

TEST_F(LoadTest, AThousandInstanceCyclesKeepMemoryFlat) {
  const int cycles = 1000 * soak();
  auto cycle = [&] {
    std::unique_ptr<host::Instance> instance = create();
    ASSERT_TRUE(instance);
    ASSERT_TRUE(set(*instance, {"frontCellCount=12", "backCellCount=8"}).ok());
    Image out;
    Status status = instance->renderFrame(3, 1, &out);  // a crack frame: the scene is built
    ASSERT_TRUE(status.ok()) << status.message();
  };
  for (int i = 0; i < 50; ++i) cycle();  // caches and the allocator settle
  const double residentBefore = residentBytes(), heapBefore = heapBytesInUse();
  for (int i = 0; i < cycles; ++i) cycle();
  const double residentAfter = residentBytes(), heapAfter = heapBytesInUse();
  std::printf(
      "resident memory: %.1f MiB after 50 instance cycles, %.1f MiB after %d more; heap "
      "in use: %.2f MiB, then %.2f MiB\n",
      residentBefore / 1048576.0, residentAfter / 1048576.0, cycles, heapBefore / 1048576.0,
      heapAfter / 1048576.0);
  // A cycle that kept 1 KiB would grow the heap by 1 MiB over a thousand cycles.
  EXPECT_LT(heapAfter - heapBefore, 1048576.0) << "the heap grew over the instance cycles";
#ifndef CRACKFX_ASAN
  EXPECT_LT(residentAfter - residentBefore, 16.0 * 1048576.0)
      << "memory grew over the instance cycles";
#endif
  EXPECT_EQ(leaksNow(), 0) << "LeakSanitizer found leaks after the instance cycles (stderr)";
}

TEST_F(LoadTest, ConcurrentInstancesInRandomOrdersGiveTheFramesRenderedAlone) {
  const std::vector<InstanceSetup> all = setups();
  const int changes = int(all.front().changes.size());
  // Each frame of each setup after each number of changes, rendered alone, one at a time.
  std::map<std::tuple<int, int, int>, Image> reference;
  for (int s = 0; s < int(all.size()); ++s) {
    for (int c = 0; c <= changes; ++c) {
      for (int frame : kFrames) reference[{s, c, frame}] = alone(all[std::size_t(s)], c, frame);
    }
  }
  // Eight threads on the shared plug-in (2 cores here): two per setup, each its own instance
  // that walks the frames in its own random order, a parameter change after every few renders.
  const int rounds = 2 * soak();
  std::vector<std::string> mismatches;
  std::mutex mutex;
  auto worker = [&](int s, unsigned seed) {
    std::mt19937 random(seed);
    const InstanceSetup& setup = all[std::size_t(s)];
    for (int round = 0; round < rounds; ++round) {
      std::unique_ptr<host::Instance> instance = create();
      if (!instance || !set(*instance, setup.base).ok()) {
        std::lock_guard<std::mutex> lock(mutex);
        mismatches.push_back("setup " + std::to_string(s) + ": no instance");
        return;
      }
      for (int c = 0; c <= changes; ++c) {
        if (c > 0) set(*instance, setup.changes[std::size_t(c - 1)]);
        std::vector<int> frames = kFrames;
        std::shuffle(frames.begin(), frames.end(), random);
        frames.resize(3);
        for (int frame : frames) {
          Image out;
          Status status = instance->renderFrame(frame, 1 + int(random() % 3), &out);
          const Image& expected = reference.at({s, c, frame});
          if (!status.ok() || out.pixels != expected.pixels) {
            std::lock_guard<std::mutex> lock(mutex);
            mismatches.push_back("setup " + std::to_string(s) + " change " + std::to_string(c) +
                                 " frame " + std::to_string(frame) + ": " +
                                 (status.ok() ? "other bits" : status.message()));
          }
        }
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) threads.emplace_back(worker, t % int(all.size()), 1234u + t);
  for (auto& thread : threads) thread.join();
  EXPECT_TRUE(mismatches.empty()) << mismatches.size()
                                  << " frames differ, first: " << mismatches.front();
  EXPECT_TRUE(ui.errors.empty()) << ui.errors.front();
}

}  // namespace
}  // namespace crackfx::job
