#include "measures.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>

namespace crackfx::art {
namespace {

bool coveredAt(const Plane& front, const Plane& back, int x, int y) {
  return *front.at(x, y) > 0 || *back.at(x, y) > 0;
}

// Covered pixels with an uncovered 4-neighbour: the nearest covered pixel to any uncovered one
// is one of these (a step from an inner pixel towards it would be nearer), so growing these
// alone grows the whole matte.
std::vector<std::pair<int, int>> borderPixels(const Plane& front, const Plane& back) {
  std::vector<std::pair<int, int>> border;
  const int w = front.width, h = front.height;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!coveredAt(front, back, x, y)) continue;
      const bool edge = (x > 0 && !coveredAt(front, back, x - 1, y)) ||
                        (x + 1 < w && !coveredAt(front, back, x + 1, y)) ||
                        (y > 0 && !coveredAt(front, back, x, y - 1)) ||
                        (y + 1 < h && !coveredAt(front, back, x, y + 1));
      if (edge) border.emplace_back(x, y);
    }
  }
  return border;
}

long long pieceId(float v) {
  return std::llround(double(v));
}

}  // namespace

double holeRadius(int height) {
  return 6.0 * height / 512.0;
}

Plane holeMask(const Plane& front, const Plane& back, double radius, const Plane* extra) {
  assert(front.sameSize(back) && front.channels == 1 && back.channels == 1);
  const int w = front.width, h = front.height;
  Plane mask(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) *mask.at(x, y) = coveredAt(front, back, x, y) ? 1.0f : 0.0f;
  }
  const int reach = int(std::floor(radius));
  std::vector<std::pair<int, int>> disc;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx * dx + dy * dy <= radius * radius) disc.emplace_back(dx, dy);
    }
  }
  for (const auto& [bx, by] : borderPixels(front, back)) {
    for (const auto& [dx, dy] : disc) {
      const int x = bx + dx, y = by + dy;
      if (x >= 0 && x < w && y >= 0 && y < h) *mask.at(x, y) = 1.0f;
    }
  }
  if (extra != nullptr) {
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (*extra->at(x, y) > 0) *mask.at(x, y) = 1.0f;
      }
    }
  }
  return mask;
}

HoleShare holeShare(const Plane& hole, const Plane& beauty, const Plane& clean,
                    const Plane& fragmentsAlpha, const Plane& shadow, double threshold) {
  HoleShare s;
  for (int y = 0; y < hole.height; ++y) {
    for (int x = 0; x < hole.width; ++x) {
      if (*hole.at(x, y) <= 0) continue;
      ++s.hole;
      const bool underPiece = !fragmentsAlpha.empty() && *fragmentsAlpha.at(x, y) > 0;
      const bool inShadow = !shadow.empty() && *shadow.at(x, y) > 0;
      if (underPiece || inShadow) continue;
      ++s.counted;
      const float* b = beauty.at(x, y);
      const float* c = clean.at(x, y);
      const double off = std::abs(double(b[0]) - c[0]) + std::abs(double(b[1]) - c[1]) +
                         std::abs(double(b[2]) - c[2]);
      if (off > threshold) ++s.differing;
    }
  }
  return s;
}

bool differs(const Plane& a, const Plane& b) {
  const int channels = std::min(a.channels, b.channels);
  for (std::size_t i = 0; i < a.pixelCount(); ++i) {
    for (int c = 0; c < channels; ++c) {
      if (a.samples[i * a.channels + c] != b.samples[i * b.channels + c]) return true;
    }
  }
  return false;
}

float largestMotion(const Plane& motion) {
  float largest = 0;
  for (std::size_t i = 0; i < motion.pixelCount(); ++i) {
    const float* m = motion.samples.data() + i * motion.channels;
    largest = std::max(largest, std::hypot(m[0], m[1]));
  }
  return largest;
}

Plane boxDownsize2(const Plane& p) {
  Plane out(p.width / 2, p.height / 2, p.channels);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      for (int c = 0; c < p.channels; ++c) {
        const double sum = double(p.at(2 * x, 2 * y)[c]) + p.at(2 * x + 1, 2 * y)[c] +
                           p.at(2 * x, 2 * y + 1)[c] + p.at(2 * x + 1, 2 * y + 1)[c];
        out.at(x, y)[c] = float(0.25 * sum);
      }
    }
  }
  return out;
}

Plane crop(const Plane& p, int width, int height) {
  assert(width <= p.width && height <= p.height);
  Plane out(width, height, p.channels);
  for (int y = 0; y < height; ++y) {
    std::copy_n(p.at(0, y), std::size_t(width) * p.channels, out.at(0, y));
  }
  return out;
}

PictureDifference comparePictures(const Plane& a, const Plane& b, double threshold) {
  assert(a.sameSize(b));
  double total = 0;
  long long over = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      double off = 0;
      for (int c = 0; c < 3; ++c) off += std::abs(double(a.at(x, y)[c]) - b.at(x, y)[c]);
      total += off;
      if (off > threshold) ++over;
    }
  }
  const double n = double(a.pixelCount());
  return {n > 0 ? total / (3 * n) : 0.0, n > 0 ? double(over) / n : 0.0};
}

CellAgreement compareCells(const Plane& smallIds, const Plane& largeIds) {
  assert(largeIds.width >= 2 * smallIds.width && largeIds.height >= 2 * smallIds.height);
  std::vector<std::pair<long long, long long>> pairs;  // (small id, large id) per compared pixel
  for (int y = 0; y < smallIds.height; ++y) {
    for (int x = 0; x < smallIds.width; ++x) {
      const long long l = pieceId(*largeIds.at(2 * x, 2 * y));
      if (pieceId(*largeIds.at(2 * x + 1, 2 * y)) != l ||
          pieceId(*largeIds.at(2 * x, 2 * y + 1)) != l ||
          pieceId(*largeIds.at(2 * x + 1, 2 * y + 1)) != l) {
        continue;  // a cell's border runs through the block
      }
      const long long s = pieceId(*smallIds.at(x, y));
      if (s < 0 && l < 0) continue;  // no piece on either side
      pairs.emplace_back(s, l);
    }
  }
  CellAgreement a;
  a.compared = static_cast<long long>(pairs.size());
  if (pairs.empty()) return a;
  std::map<long long, std::map<long long, long long>> overlap;
  long long same = 0;
  for (const auto& [s, l] : pairs) {
    if (s == l) ++same;
    if (s >= 0 && l >= 0) ++overlap[s][l];
  }
  long long matched = 0;
  for (const auto& entry : overlap) {
    long long best = 0;
    for (const auto& count : entry.second) best = std::max(best, count.second);
    matched += best;
  }
  a.sameIds = double(same) / double(a.compared);
  a.matched = double(matched) / double(a.compared);
  return a;
}

}  // namespace crackfx::art
