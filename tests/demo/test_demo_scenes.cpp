// Unit tests of the built-in demo scenes: sizes, matte ranges and consistency with the plate,
// the statue's holes, the painted shadow's place, parameters, errors, and the same bits in
// another process.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "demo_scenes.h"
#include "scene_digest.h"

namespace crackfx::demo {
namespace {

DemoScene make(const std::string& name, int width, int height) {
  DemoScene scene;
  std::string error;
  EXPECT_TRUE(makeDemoScene(name, width, height, scene, error)) << error;
  return scene;
}

float value(const DemoImage& image, int x, int y) {
  return image.at(x, y)[0];
}

// Binary mask of a matte above a threshold.
std::vector<char> mask(const DemoImage& matte, float threshold) {
  std::vector<char> m(std::size_t(matte.width) * matte.height);
  for (int y = 0; y < matte.height; ++y) {
    for (int x = 0; x < matte.width; ++x)
      m[std::size_t(y) * matte.width + x] = value(matte, x, y) > threshold;
  }
  return m;
}

// Holes of a mask: 4-connected components of outside pixels that do not reach the frame border.
int countHoles(const std::vector<char>& inside, int w, int h, int minPixels) {
  std::vector<int> label(inside.size(), 0);
  int holes = 0;
  std::vector<int> stack;
  for (int start = 0; start < w * h; ++start) {
    if (inside[start] || label[start]) continue;
    bool border = false;
    int size = 0;
    label[start] = 1;
    stack.push_back(start);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      ++size;
      const int x = i % w, y = i / w;
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) border = true;
      const int next[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= w || n[1] >= h) continue;
        const int j = n[1] * w + n[0];
        if (!inside[j] && !label[j]) {
          label[j] = 1;
          stack.push_back(j);
        }
      }
    }
    if (!border && size >= minPixels) ++holes;
  }
  return holes;
}

std::pair<double, double> parsePoint(const std::string& text) {
  const std::size_t comma = text.find(',');
  EXPECT_NE(comma, std::string::npos) << text;
  return {std::atof(text.substr(0, comma).c_str()), std::atof(text.substr(comma + 1).c_str())};
}

const std::vector<std::pair<int, int>> kSizes = {
    {320, 180}, {960, 540}, {1920, 1080}, {500, 500}, {1000, 400}};

TEST(DemoScenes, NamesAreTheThreeScenesInDemoOrder) {
  EXPECT_EQ(demoSceneNames(), (std::vector<std::string>{"bowl", "house", "statue"}));
}

TEST(DemoScenes, EverySceneDrawsAtSeveralSizesWithValidImages) {
  for (const std::string& name : demoSceneNames()) {
    for (const auto& [w, h] : kSizes) {
      SCOPED_TRACE(name + " " + std::to_string(w) + "x" + std::to_string(h));
      const DemoScene s = make(name, w, h);
      EXPECT_EQ(s.name, name);
      EXPECT_FALSE(s.description.empty());
      for (const DemoImage* rgba : {&s.plate, &s.background}) {
        ASSERT_EQ(rgba->width, w);
        ASSERT_EQ(rgba->height, h);
        ASSERT_EQ(rgba->channels, 4);
        for (float v : rgba->pixels) ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << v;
        for (int y = 0; y < h; y += 7) {
          for (int x = 0; x < w; x += 7) ASSERT_EQ(rgba->at(x, y)[3], 1.0f);  // opaque
        }
      }
      double front = 0, back = 0;
      for (const DemoImage* matte : {&s.frontMatte, &s.backMatte, &s.shadowMatte}) {
        ASSERT_EQ(matte->width, w);
        ASSERT_EQ(matte->height, h);
        ASSERT_EQ(matte->channels, 1);
        for (float v : matte->pixels) ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << v;
      }
      for (float v : s.frontMatte.pixels) front += v;
      for (float v : s.backMatte.pixels) back += v;
      EXPECT_GT(front, 0.02 * w * h) << "FH covers a real part of the frame";
      EXPECT_GE(back, front - 1e-3 * w * h) << "BH covers the whole back half";
      EXPECT_LT(s.firstFrame, s.lastFrame);
      EXPECT_GT(s.framesPerSecond, 0.0);
    }
  }
}

TEST(DemoScenes, TinyFramesStillDraw) {
  for (const std::string& name : demoSceneNames()) {
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{16, 16}, {40, 16}, {16, 64}}) {
      const DemoScene s = make(name, w, h);
      ASSERT_EQ(s.frontMatte.pixels.size(), std::size_t(w) * h);
      float peak = 0;
      for (float v : s.frontMatte.pixels) peak = std::max(peak, v);
      EXPECT_GT(peak, 0.5f) << name << " " << w << "x" << h;
    }
  }
}

TEST(DemoScenes, MattesHaveAntialiasedEdges) {
  for (const std::string& name : demoSceneNames()) {
    const DemoScene s = make(name, 960, 540);
    int partial = 0;
    for (float v : s.frontMatte.pixels) partial += v > 0.05f && v < 0.95f;
    EXPECT_GT(partial, 100) << name;
  }
}

// The object is drawn only inside its mattes and the shadow only inside the shadow matte: outside
// all three the plate is exactly the clean background, inside FH it is the object.
TEST(DemoScenes, PlateIsTheBackgroundOutsideTheMattesAndTheObjectInsideFH) {
  for (const std::string& name : demoSceneNames()) {
    const DemoScene s = make(name, 960, 540);
    long outside = 0, outsideDiffer = 0, inside = 0, insideDiffer = 0;
    for (int y = 0; y < 540; ++y) {
      for (int x = 0; x < 960; ++x) {
        const bool differ = std::memcmp(s.plate.at(x, y), s.background.at(x, y), 16) != 0;
        const float any = std::max(
            {value(s.frontMatte, x, y), value(s.backMatte, x, y), value(s.shadowMatte, x, y)});
        if (any == 0.0f) {
          ++outside;
          outsideDiffer += differ;
        }
        if (value(s.frontMatte, x, y) == 1.0f) {
          ++inside;
          insideDiffer += differ;
        }
      }
    }
    EXPECT_GT(outside, 960 * 540 / 4) << name;
    EXPECT_EQ(outsideDiffer, 0) << name;
    EXPECT_GT(insideDiffer, inside * 95 / 100) << name;
  }
}

TEST(DemoScenes, StatueMattesHaveTheArmLoopsAsHoles) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{320, 180}, {960, 540}, {500, 500}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const DemoScene s = make("statue", w, h);
    const int minPixels = std::max(4, w * h / 20000);
    EXPECT_EQ(countHoles(mask(s.frontMatte, 0.5f), w, h, minPixels), 2);
    // BH adds the plinth's top face, which closes the gap between the legs: a third hole.
    EXPECT_EQ(countHoles(mask(s.backMatte, 0.5f), w, h, minPixels), 3);
  }
}

TEST(DemoScenes, BowlAndHouseFrontHalvesHaveNoHoles) {
  for (const std::string name : {"bowl", "house"}) {
    const DemoScene s = make(name, 960, 540);
    EXPECT_EQ(countHoles(mask(s.frontMatte, 0.5f), 960, 540, 1), 0) << name;
  }
}

// The painted shadow lies on the floor (below the horizon) and touches the object's base.
TEST(DemoScenes, PaintedShadowIsOnTheFloorAtTheObjectsBase) {
  for (const std::string& name : demoSceneNames()) {
    SCOPED_TRACE(name);
    const int w = 960, h = 540;
    const DemoScene s = make(name, w, h);
    const double horizon = parsePoint(s.param("horizon")).second;
    ASSERT_GT(horizon, 0.0);
    int objectLow = h, objectHigh = -1;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (std::max(value(s.frontMatte, x, y), value(s.backMatte, x, y)) > 0.5f) {
          objectLow = std::min(objectLow, y);
          objectHigh = std::max(objectHigh, y);
        }
        if (value(s.shadowMatte, x, y) > 0.0f) {
          ASSERT_LT(y, horizon) << "shadow above horizon";
        }
      }
    }
    ASSERT_LT(objectLow, objectHigh);
    const int baseTop = objectLow + (objectHigh - objectLow) * 15 / 100;
    bool touches = false;
    for (int y = std::max(0, objectLow - 3); y <= baseTop && !touches; ++y) {
      for (int x = 0; x < w && !touches; ++x) {
        if (value(s.shadowMatte, x, y) <= 0.5f) continue;
        for (int dy = -3; dy <= 3 && !touches; ++dy) {
          for (int dx = -3; dx <= 3 && !touches; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u >= 0 && v >= 0 && u < w && v < h && value(s.frontMatte, u, v) > 0.5f) {
              touches = true;
            }
          }
        }
      }
    }
    EXPECT_TRUE(touches);
    // The floor handle sits at the bottom of the mattes.
    const double floorY = parsePoint(s.param("floor")).second;
    EXPECT_NEAR(floorY, objectLow, 0.01 * h);
  }
}

TEST(DemoScenes, ParametersNameTheObjectTypeAndImpactsInsideTheObject) {
  for (const std::string& name : demoSceneNames()) {
    SCOPED_TRACE(name);
    const DemoScene s = make(name, 960, 540);
    EXPECT_EQ(s.param("objectType"), name == "bowl" ? "Hollow" : "Solid");
    for (const char* key : {"horizon", "floor", "fieldOfView", "objectHeight", "thickness",
                            "frontCellCount", "backCellCount", "crackSpeed", "crackWidth"}) {
      EXPECT_FALSE(s.param(key).empty()) << key;
    }
    EXPECT_EQ(s.param("impact1"), "true");
    const auto [x, y] = parsePoint(s.param("impact1Position"));
    ASSERT_TRUE(x >= 0 && y >= 0 && x < 960 && y < 540);
    EXPECT_EQ(value(s.frontMatte, int(x), int(y)), 1.0f) << "impact1 hits the front half";
    if (s.param("impact2") == "true") {
      const auto [x2, y2] = parsePoint(s.param("impact2Position"));
      EXPECT_EQ(value(s.backMatte, int(x2), int(y2)), 1.0f) << "impact2 hits the back half";
    }
  }
}

// The contact sheet's frames: 8 or 9 like the paper's strips, in order, from the intact plate
// to the last frame (the pile at rest).
TEST(DemoScenes, KeyFramesSpanTheShotInOrder) {
  for (const std::string& name : demoSceneNames()) {
    SCOPED_TRACE(name);
    const DemoScene s = make(name, 320, 180);
    ASSERT_GE(s.keyFrames.size(), 8u);
    ASSERT_LE(s.keyFrames.size(), 9u);
    EXPECT_EQ(s.keyFrames.front(), s.firstFrame);
    EXPECT_EQ(s.keyFrames.back(), s.lastFrame);
    EXPECT_TRUE(std::is_sorted(s.keyFrames.begin(), s.keyFrames.end()));
    EXPECT_EQ(std::adjacent_find(s.keyFrames.begin(), s.keyFrames.end()), s.keyFrames.end());
  }
}

TEST(DemoScenes, GeometryScalesWithTheFrame) {
  for (const std::string& name : demoSceneNames()) {
    const DemoScene small = make(name, 480, 270), large = make(name, 1920, 1080);
    double a = 0, b = 0;
    for (float v : small.frontMatte.pixels) a += v;
    for (float v : large.frontMatte.pixels) b += v;
    EXPECT_NEAR(a / (480.0 * 270), b / (1920.0 * 1080), 0.002) << name;
  }
}

TEST(DemoScenes, UnknownNameAndAbsurdSizesAreErrors) {
  DemoScene s;
  std::string error;
  EXPECT_FALSE(makeDemoScene("teapot", 960, 540, s, error));
  EXPECT_NE(error.find("teapot"), std::string::npos) << error;
  EXPECT_NE(error.find("bowl"), std::string::npos) << "names the choices: " << error;
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{0, 540}, {960, -1}, {20000, 540}}) {
    error.clear();
    EXPECT_FALSE(makeDemoScene("bowl", w, h, s, error));
    EXPECT_NE(error.find("16384"), std::string::npos) << error;
  }
}

void expectIdentical(const DemoScene& a, const DemoScene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  for (auto image : {&DemoScene::plate, &DemoScene::frontMatte, &DemoScene::backMatte,
                     &DemoScene::shadowMatte, &DemoScene::background}) {
    const DemoImage& ia = a.*image;
    const DemoImage& ib = b.*image;
    ASSERT_EQ(ia.width, ib.width);
    ASSERT_EQ(ia.height, ib.height);
    ASSERT_EQ(ia.channels, ib.channels);
    ASSERT_EQ(ia.pixels.size(), ib.pixels.size());
    EXPECT_EQ(std::memcmp(ia.pixels.data(), ib.pixels.data(), ia.pixels.size() * sizeof(float)), 0)
        << a.name;
  }
  ASSERT_EQ(a.params.size(), b.params.size());
  for (std::size_t i = 0; i < a.params.size(); ++i) {
    EXPECT_EQ(a.params[i].name, b.params[i].name);
    EXPECT_EQ(a.params[i].value, b.params[i].value);
  }
}

// Each scene drawn in another process (demo_scene_digest) has the same bits as here.
TEST(DemoScenes, AnotherProcessDrawsTheSameBits) {
  for (const std::string& name : demoSceneNames()) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "%016llx\n",
                  static_cast<unsigned long long>(sceneDigest(make(name, 640, 360))));
    const std::string command = std::string(CRACKFX_SCENE_DIGEST) + " " + name + " 640 360";
    std::FILE* child = ::popen(command.c_str(), "r");
    ASSERT_NE(child, nullptr) << command;
    char printed[32] = {0};
    const bool read = std::fgets(printed, sizeof printed, child) != nullptr;
    EXPECT_EQ(::pclose(child), 0) << command;
    ASSERT_TRUE(read) << command;
    EXPECT_STREQ(printed, expected) << name;
  }
}

// A DemoScene drawn into again (another scene, another size) ends up as if fresh.
TEST(DemoScenes, ReusedSceneEqualsFreshScene) {
  DemoScene reused;
  std::string error;
  ASSERT_TRUE(makeDemoScene("statue", 800, 450, reused, error));
  for (const std::string name : {"house", "bowl", "statue"}) {
    ASSERT_TRUE(makeDemoScene(name, 640, 360, reused, error)) << error;
    expectIdentical(reused, make(name, 640, 360));
  }
}

TEST(DemoScenes, FailedCallLeavesTheSceneUntouched) {
  DemoScene s = make("bowl", 320, 180);
  const DemoScene before = s;
  std::string error;
  EXPECT_FALSE(makeDemoScene("vase", 320, 180, s, error));
  EXPECT_FALSE(makeDemoScene("house", 8, 180, s, error));
  expectIdentical(s, before);
}

}  // namespace
}  // namespace crackfx::demo
