// Keyframed parameter values, the host side of OFX parameter animation. No OFX types here: a
// curve holds keys of plain values and answers the value, slope and integral at any time.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace crackfx::host {

// One parameter value: numeric components (1 to 4; booleans, choices and integers are stored
// as whole numbers) or a text value (string and custom parameters).
struct ParamValue {
  std::vector<double> numbers;
  std::string text;

  bool operator==(const ParamValue& o) const { return numbers == o.numbers && text == o.text; }
};

// How values between keys are found. Linear interpolation is predictable on a command line and
// has an exact slope and integral; booleans, choices and strings step (hold the previous key).
enum class Interpolation {
  Linear,         // doubles, 2D/3D, colours
  LinearRounded,  // integers: interpolate, then round to the nearest whole number
  Step,           // booleans, choices, strings, custom
};

class AnimationCurve {
 public:
  bool empty() const { return keys_.empty(); }
  int numKeys() const { return int(keys_.size()); }

  // Adds a key, or replaces the value of the key at the same time.
  void setKey(double time, ParamValue value);
  // False when no key is at `time`.
  bool deleteKey(double time);
  void clear() { keys_.clear(); }

  // Time of the key number `index` (0 = earliest); false when out of range.
  bool keyTime(int index, double* time) const;
  // direction 0: the key exactly at `time`; < 0: the last key before it; > 0: the first key
  // after it (OFX paramGetKeyIndex). False when there is none.
  bool keyIndex(double time, int direction, int* index) const;

  // The value at `time`. Before the first key and after the last, the end keys hold.
  // Precondition: !empty().
  ParamValue valueAt(double time, Interpolation interpolation) const;
  // The stepped value at `time` by reference (valid until the keys change). !empty().
  const ParamValue& stepValueAt(double time) const;
  // d(value)/d(time) per component: zero for Step, outside the keys, and for text values.
  std::vector<double> derivativeAt(double time, Interpolation interpolation) const;
  // Integral of the value over [time1, time2] per component (negative when time2 < time1).
  std::vector<double> integral(double time1, double time2, Interpolation interpolation) const;

 private:
  std::map<double, ParamValue> keys_;
};

}  // namespace crackfx::host
