// The clean background's fill over a repeating background: a brick wall is rebuilt exactly behind
// the object, the object and an antialiased outline around it are never copied, a pattern whose
// period is not a whole number of pixels comes back close, bands, gradients and noise keep the
// row fill bit for bit, and threads and windows change no bit.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "layers/row_fill.h"
#include "layers/texture_fill.h"

namespace crackfx::detail {
namespace {

using Rgba = std::array<float, 4>;

const Rgba kMortar = {0.55f, 0.52f, 0.48f, 1.0f};
const Rgba kObject = {0.1f, 0.3f, 0.9f, 1.0f};
const Rgba kInk = {0.02f, 0.02f, 0.03f, 1.0f};

constexpr int kBrickW = 26, kBrickH = 11;  // pixels; rows shifted by half a brick

// A brick wall: mortar lines one pixel wide, each brick a red shaded across its width.
Rgba brick(int x, int y) {
  const int row = y / kBrickH;
  const int across = (x + (row % 2) * (kBrickW / 2)) % kBrickW;
  if (y % kBrickH == 0 || across == 0) return kMortar;
  return {0.5f + 0.012f * float(across), 0.18f, 0.12f + 0.004f * float(y % kBrickH), 1.0f};
}

void paint(Image& image, int x, int y, const Rgba& c) {
  std::copy(c.begin(), c.end(), image.at(x, y));
}

template <class Colour>
Image painted(int w, int h, const Colour& colour) {
  Image image(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) paint(image, x, y, colour(x, y));
  }
  return image;
}

bool insideDisc(int x, int y, double cx, double cy, double r) {
  return std::hypot(x + 0.5 - cx, y + 0.5 - cy) < r;
}

// A disc of object (weight 0) with an antialiased ring of ink around it at weight 0.5: what the
// fill sees of an object with its outline band.
struct Scene {
  Image clean, plate, weight;
};

template <class Colour>
Scene objectOver(int w, int h, const Colour& background, double cx, double cy, double r) {
  Scene s{painted(w, h, background), painted(w, h, background), Image(w, h, 1, 1.0f)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (insideDisc(x, y, cx, cy, r)) {
        paint(s.plate, x, y, kObject);
        s.weight.at(x, y)[0] = 0.0f;
      } else if (insideDisc(x, y, cx, cy, r + 2)) {
        paint(s.plate, x, y, kInk);
        s.weight.at(x, y)[0] = 0.5f;
      }
    }
  }
  return s;
}

Image filled(const Scene& s, int threads) {
  Image out;
  backgroundFill(out, s.plate, s.weight, s.plate.rect(), threads);
  return out;
}

bool same(const float* a, const float* b) {
  return std::memcmp(a, b, sizeof(float) * 4) == 0;
}

TEST(TextureFill, ABrickWallIsRebuiltExactlyBehindTheObject) {
  const Scene s = objectOver(200, 150, brick, 95, 70, 30);
  const TextureStep step = findTextureStep(s.plate, s.weight, unknownBox(s.weight), 1);
  ASSERT_TRUE(step.found);
  EXPECT_LT(step.stepError, 1e-6);
  EXPECT_GT(step.rowError, 0.05);
  const Image out = filled(s, 1);
  int hole = 0;
  for (int y = 0; y < 150; ++y) {
    for (int x = 0; x < 200; ++x) {
      if (s.weight.at(x, y)[0] > 0.0f) continue;
      ++hole;
      EXPECT_TRUE(same(out.at(x, y), s.clean.at(x, y))) << x << "," << y;
    }
  }
  EXPECT_GT(hole, 2500);
}

// Where the outline's pixels are half known, the fill is half the plate (the ink) and half the
// wall, and the wall part is the wall's own pixel, not ink carried from the ring.
TEST(TextureFill, NeitherTheObjectNorItsOutlineIsCopied) {
  const Scene s = objectOver(200, 150, brick, 95, 70, 30);
  const Image out = filled(s, 1);
  for (int y = 0; y < 150; ++y) {
    for (int x = 0; x < 200; ++x) {
      const float w = s.weight.at(x, y)[0];
      if (w >= 1.0f) {
        ASSERT_TRUE(same(out.at(x, y), s.plate.at(x, y))) << x << "," << y;  // known: its bits
        continue;
      }
      for (int c = 0; c < 4; ++c) {
        const float expected = s.plate.at(x, y)[c] * w + (1.0f - w) * s.clean.at(x, y)[c];
        ASSERT_FLOAT_EQ(out.at(x, y)[c], expected) << x << "," << y << " channel " << c;
      }
    }
  }
}

// Vertical boards 10.4 pixels apart, their antialiased dark edges included: no whole-pixel step
// repeats them, yet the boards come back within a small error, far better than the rows.
TEST(TextureFill, APatternOfFractionalPeriodComesBackClose) {
  auto boards = [](int x, int) {
    const double phase = std::fmod((x + 0.5) / 10.4, 1.0);  // a 2-pixel dark edge per board
    const float dark = float(std::clamp(2.0 - std::fabs(phase - 0.5) * 10.4, 0.0, 1.0));
    const float wood = 0.6f - 0.5f * dark;
    return Rgba{wood, wood * 0.8f, wood * 0.5f, 1.0f};
  };
  const Scene s = objectOver(240, 160, boards, 120, 80, 35);
  Image rows;
  rowFill(rows, s.plate, s.weight, s.plate.rect(), 1);
  const Image out = filled(s, 1);
  double error = 0, rowsError = 0;
  int hole = 0;
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 240; ++x) {
      if (s.weight.at(x, y)[0] > 0.0f) continue;
      ++hole;
      for (int c = 0; c < 3; ++c) {
        error += std::fabs(out.at(x, y)[c] - s.clean.at(x, y)[c]);
        rowsError += std::fabs(rows.at(x, y)[c] - s.clean.at(x, y)[c]);
      }
    }
  }
  EXPECT_LT(error / hole, 0.02);
  EXPECT_GT(rowsError / hole, 5 * error / hole);
}

// Diagonal stripes on a wall over a flat floor, an object across the floor line: the stripes
// repeat along themselves, a step that slants down across the floor line, yet no wall pixel of
// the hole takes the floor's colour (and no floor pixel the wall's).
TEST(TextureFill, ASlantedStepCopiesNoFloorIntoTheWall) {
  const Rgba floor = {0.25f, 0.14f, 0.07f, 1.0f}, cream = {0.80f, 0.72f, 0.52f, 1.0f},
             green = {0.48f, 0.63f, 0.35f, 1.0f};
  constexpr int kFloorRow = 90;  // rows from it on are floor
  auto wall = [&](int x, int y) {
    if (y >= kFloorRow) return floor;
    return std::fmod((x + y + 1.0) / 17.3, 1.0) < 0.35 ? green : cream;
  };
  const Scene s = objectOver(240, 150, wall, 120, 85, 32);
  const TextureStep step = findTextureStep(s.plate, s.weight, unknownBox(s.weight), 1);
  ASSERT_TRUE(step.found);
  EXPECT_NE(step.dy, 0.0);  // the step runs along the stripes, across the floor line
  const Image out = filled(s, 1);
  int wallHole = 0, floorInWall = 0, wallInFloor = 0;
  for (int y = 0; y < 150; ++y) {
    for (int x = 0; x < 240; ++x) {
      if (s.weight.at(x, y)[0] > 0.0f) continue;
      const bool isFloor = std::fabs(out.at(x, y)[0] - floor[0]) < 0.05f &&
                           std::fabs(out.at(x, y)[1] - floor[1]) < 0.05f;
      if (y < kFloorRow) {
        ++wallHole;
        floorInWall += isFloor;
      } else {
        wallInFloor += !isFloor;
      }
    }
  }
  EXPECT_GT(wallHole, 1500);
  EXPECT_EQ(floorInWall, 0);
  EXPECT_EQ(wallInFloor, 0);
}

// The object cut by the frame's top edge, the stripes' step slanting off the frame one way from
// the hole's top rows: the fill ends, and every hole pixel takes the wall's colours.
TEST(TextureFill, ASlantedStepThatLeavesTheFrameOneWayStillFills) {
  const Rgba cream = {0.80f, 0.72f, 0.52f, 1.0f}, green = {0.48f, 0.63f, 0.35f, 1.0f};
  auto wall = [&](int x, int y) {
    return std::fmod((x + y + 1.0) / 17.3, 1.0) < 0.35 ? green : cream;
  };
  const Scene s = objectOver(240, 150, wall, 120, 10, 32);
  const Image out = filled(s, 1);
  int hole = 0, walled = 0;
  for (int y = 0; y < 150; ++y) {
    for (int x = 0; x < 240; ++x) {
      if (s.weight.at(x, y)[0] > 0.0f) continue;
      ++hole;
      const float* o = out.at(x, y);
      walled += (std::fabs(o[1] - cream[1]) < 0.1f || std::fabs(o[1] - green[1]) < 0.1f);
    }
  }
  EXPECT_GT(hole, 1000);
  EXPECT_EQ(walled, hole);
}

// Sky, a horizon line and grass; a diagonal gradient: the row fill's exact answers stay.
TEST(TextureFill, BandsAndGradientsKeepTheRowFillBitForBit) {
  auto landscape = [](int, int y) {
    return y > 70 ? Rgba{0.4f, 0.6f, 0.9f, 1.0f} : y == 70 ? kInk : Rgba{0.2f, 0.55f, 0.15f, 1.0f};
  };
  auto gradient = [](int x, int y) {
    return Rgba{0.1f + 0.003f * float(x), 0.2f + 0.002f * float(y), 0.5f, 1.0f};
  };
  for (const Scene& s :
       {objectOver(200, 150, landscape, 95, 70, 30), objectOver(200, 150, gradient, 95, 70, 30)}) {
    EXPECT_FALSE(findTextureStep(s.plate, s.weight, unknownBox(s.weight), 1).found);
    Image rows;
    rowFill(rows, s.plate, s.weight, s.plate.rect(), 1);
    const Image out = filled(s, 1);
    EXPECT_EQ(std::memcmp(out.pixels.data(), rows.pixels.data(), out.pixels.size() * 4), 0);
  }
}

// Noise repeats at no step: no step predicts it as well as twice better than its rows, and the
// row fill stays, bit for bit.
TEST(TextureFill, ABackgroundThatDoesNotRepeatKeepsTheRowFill) {
  auto noise = [](int x, int y) {
    std::uint32_t h = std::uint32_t(x) * 73856093u ^ std::uint32_t(y) * 19349663u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    const float v = 0.2f + 0.6f * float(h & 0xffffu) / 65535.0f;
    return Rgba{v, 0.5f * v, 0.3f, 1.0f};
  };
  const Scene s = objectOver(200, 150, noise, 95, 70, 30);
  const TextureStep step = findTextureStep(s.plate, s.weight, unknownBox(s.weight), 1);
  EXPECT_GT(step.rowError, 0.05);  // textured enough to be searched
  EXPECT_FALSE(step.found);
  Image rows;
  rowFill(rows, s.plate, s.weight, s.plate.rect(), 1);
  const Image out = filled(s, 1);
  EXPECT_EQ(std::memcmp(out.pixels.data(), rows.pixels.data(), out.pixels.size() * 4), 0);
}

// Any window holding the hole gives the same pixels there, on any number of threads.
TEST(TextureFill, ThreadsAndWindowsChangeNoBit) {
  const Scene s = objectOver(200, 150, brick, 60, 80, 25);
  const Image whole = filled(s, 1);
  EXPECT_EQ(std::memcmp(whole.pixels.data(), filled(s, 3).pixels.data(), whole.pixels.size() * 4),
            0);
  const PixelRect box = unknownBox(s.weight);
  for (const PixelRect& w : {box, PixelRect{box.x1 - 3, box.y1, box.x2 + 5, box.y2 + 2}}) {
    Image window;
    backgroundFill(window, s.plate, s.weight, w, 2);
    ASSERT_TRUE(window.rect() == w);
    for (int y = w.y1; y < w.y2; ++y) {
      for (int x = w.x1; x < w.x2; ++x) {
        ASSERT_TRUE(same(window.atFrame(x, y), whole.at(x, y))) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace crackfx::detail
