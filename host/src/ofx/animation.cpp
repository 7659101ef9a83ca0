#include "ofx/animation.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace crackfx::host {
namespace {

// Keys closer than this are the same key: frame numbers typed by people, parsed as doubles.
constexpr double kSameTime = 1e-9;

std::vector<double> lerp(const std::vector<double>& a, const std::vector<double>& b, double u) {
  std::vector<double> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    double bi = i < b.size() ? b[i] : a[i];
    out[i] = a[i] + (bi - a[i]) * u;
  }
  return out;
}

// Integral of a piecewise-constant or piecewise-linear curve from -inf-anchored origin is not
// finite, so integrate from the first key time and subtract: F(t) = integral from k0 to t.
std::vector<double> integralFromFirstKey(const std::map<double, ParamValue>& keys, double t,
                                         Interpolation interpolation) {
  auto first = keys.begin();
  std::vector<double> sum(first->second.numbers.size(), 0.0);
  if (t <= first->first) {  // constant extrapolation before the first key
    for (std::size_t i = 0; i < sum.size(); ++i)
      sum[i] = (t - first->first) * first->second.numbers[i];
    return sum;
  }
  for (auto it = first; it != keys.end(); ++it) {
    auto next = std::next(it);
    double t0 = it->first;
    double t1 = next == keys.end() ? t : std::min(t, next->first);
    if (t1 <= t0) break;
    const auto& a = it->second.numbers;
    const auto& b =
        (next == keys.end() || interpolation == Interpolation::Step) ? a : next->second.numbers;
    double span = next == keys.end() ? 1.0 : next->first - t0;
    double u1 = (t1 - t0) / span;  // fraction of the segment covered
    for (std::size_t i = 0; i < sum.size(); ++i) {
      double bi = i < b.size() ? b[i] : a[i];
      double end = a[i] + (bi - a[i]) * u1;
      sum[i] += 0.5 * (a[i] + end) * (t1 - t0);
    }
    if (next == keys.end() || t <= next->first) break;
  }
  return sum;
}

}  // namespace

void AnimationCurve::setKey(double time, ParamValue value) {
  auto it = keys_.lower_bound(time - kSameTime);
  if (it != keys_.end() && std::fabs(it->first - time) <= kSameTime) {
    it->second = std::move(value);
    return;
  }
  keys_.emplace(time, std::move(value));
}

bool AnimationCurve::deleteKey(double time) {
  auto it = keys_.lower_bound(time - kSameTime);
  if (it == keys_.end() || std::fabs(it->first - time) > kSameTime) return false;
  keys_.erase(it);
  return true;
}

bool AnimationCurve::keyTime(int index, double* time) const {
  if (index < 0 || index >= numKeys()) return false;
  *time = std::next(keys_.begin(), index)->first;
  return true;
}

bool AnimationCurve::keyIndex(double time, int direction, int* index) const {
  int i = 0;
  int found = -1;
  for (const auto& [t, value] : keys_) {
    bool same = std::fabs(t - time) <= kSameTime;
    if (direction == 0 && same) found = i;
    if (direction < 0 && !same && t < time) found = i;
    if (direction > 0 && !same && t > time) {
      found = i;
      break;
    }
    ++i;
  }
  if (found < 0) return false;
  *index = found;
  return true;
}

const ParamValue& AnimationCurve::stepValueAt(double time) const {
  auto after = keys_.upper_bound(time + kSameTime);
  return after == keys_.begin() ? after->second : std::prev(after)->second;
}

ParamValue AnimationCurve::valueAt(double time, Interpolation interpolation) const {
  auto after = keys_.upper_bound(time);  // first key strictly later than `time`
  if (after == keys_.begin()) return after->second;
  auto before = std::prev(after);
  if (after == keys_.end() || interpolation == Interpolation::Step ||
      !before->second.text.empty()) {
    return before->second;
  }
  double u = (time - before->first) / (after->first - before->first);
  ParamValue out;
  out.numbers = lerp(before->second.numbers, after->second.numbers, u);
  if (interpolation == Interpolation::LinearRounded) {
    for (double& v : out.numbers) v = std::floor(v + 0.5);
  }
  return out;
}

std::vector<double> AnimationCurve::derivativeAt(double time, Interpolation interpolation) const {
  std::vector<double> slope(keys_.begin()->second.numbers.size(), 0.0);
  if (interpolation == Interpolation::Step) return slope;
  auto after = keys_.upper_bound(time);
  if (after == keys_.begin() || after == keys_.end()) return slope;
  auto before = std::prev(after);
  double span = after->first - before->first;
  for (std::size_t i = 0; i < slope.size(); ++i) {
    double b = i < after->second.numbers.size() ? after->second.numbers[i] : 0.0;
    slope[i] = (b - before->second.numbers[i]) / span;
  }
  return slope;
}

std::vector<double> AnimationCurve::integral(double time1, double time2,
                                             Interpolation interpolation) const {
  std::vector<double> a = integralFromFirstKey(keys_, time1, interpolation);
  std::vector<double> b = integralFromFirstKey(keys_, time2, interpolation);
  for (std::size_t i = 0; i < a.size(); ++i) b[i] -= a[i];
  return b;
}

}  // namespace crackfx::host
