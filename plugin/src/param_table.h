// The effect's parameters as one declarative table (no OFX calls here, so it is unit tested on
// its own). Each entry says what the user sees (name, label, hint, range, group) and, in one
// line, which field of crackfx::EffectParams it feeds. Defaults are never written here: they
// are read from core (crackfx::defaultEffectParams) through the same line.
//
// To add a parameter: add one entry to the table in param_table.cpp, e.g.
//   real("shadowSoftness", "Softness", "How blurred the shadow edge is, in pixels.",
//        kGroupShadows, {0, 100, 0, 10}, CRACKFX_FIELD(p.shadows.softness)),
// (and a group entry if it opens a new group). Describe, the render-time fetch and the tests
// pick it up from there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "crackfx/effect.h"

namespace crackfx::ofx {

// Everything the parameters set: the core's parameters plus the plug-in's own.
struct Settings {
  EffectParams effect;
  int startFrame = 0;       // host frame at which effect time is 0 seconds
  std::string cacheFolder;  // where simulation runs are kept (sim_store.h); empty: memory only
};

// Core's defaults for a frame of this size (canonical pixels), with all kMaxImpacts impact
// slots present (core's extra slots are disabled).
Settings defaultSettings(int frameWidth, int frameHeight);

// The frame size the describe actions take defaults at (a host has no frame then). Spatial
// defaults are handed to hosts normalised by this size, so they scale with any real frame.
inline constexpr int kReferenceWidth = 1920;
inline constexpr int kReferenceHeight = 1080;

// How a parameter appears in OFX, and which C++ field type it binds.
enum class ParamKind {
  Real,     // kOfxParamTypeDouble        <- double
  Integer,  // kOfxParamTypeInteger       <- int
  Seed,     // kOfxParamTypeInteger >= 0  <- std::uint64_t
  Flag,     // kOfxParamTypeBoolean       <- bool
  Choice,   // kOfxParamTypeChoice        <- an enum (option i = enumerator i), or IntChoice
  Point,    // kOfxParamTypeDouble2D, XYAbsolute, canonical pixels <- Vec2
  PointY,   // the same handle, of which only y is used            <- double (YOnly)
  Colour,   // kOfxParamTypeRGB, scene-linear <- float[3]
  Folder,   // kOfxParamTypeString, directory path <- std::string
};

// A 2D handle of which only the y coordinate feeds the effect (e.g. the horizon line).
struct YOnly {
  double& y;
};

// An int field that takes one of a few values, shown as a choice: option i is values[i].
struct IntChoice {
  int& value;
  const int* values;
  int count;
  template <std::size_t N>
  IntChoice(int& v, const int (&options)[N]) : value(v), values(options), count(int(N)) {}
};

// Visits the one field an entry binds; implemented by a reader (defaults) and a writer (values
// fetched at render time).
class FieldBinder {
 public:
  virtual ~FieldBinder() = default;
  virtual void field(double& value) = 0;
  virtual void field(int& value) = 0;
  virtual void field(std::uint64_t& value) = 0;
  virtual void field(bool& value) = 0;
  virtual void field(Vec2& value) = 0;
  virtual void field(YOnly value) = 0;
  virtual void field(float (&rgb)[3]) = 0;
  virtual void field(std::string& value) = 0;
  virtual void field(IntChoice value) = 0;
  virtual void choice(int& index) = 0;

  template <class Enum, class = std::enable_if_t<std::is_enum_v<Enum>>>
  void field(Enum& value) {
    int index = static_cast<int>(value);
    choice(index);
    value = static_cast<Enum>(index);
  }
};

using BindFn = void (*)(FieldBinder& binder, Settings& settings);

// The one line that maps an entry to a field: `p` is the EffectParams, `s` the Settings.
#define CRACKFX_FIELD(expression)                                   \
  [](::crackfx::ofx::FieldBinder& b, ::crackfx::ofx::Settings& s) { \
    [[maybe_unused]] ::crackfx::EffectParams& p = s.effect;         \
    b.field(expression);                                            \
  }

struct ParamRange {
  double min = -1e300, max = 1e300;                // hard limits
  double displayMin = -1e300, displayMax = 1e300;  // slider range
};

// What a Real entry's value is measured in, when it depends on the plate's size. Lengths are
// "pixels at 1080 lines": the effect works in canonical pixels = value x frameHeight / 1080, so a
// value means the same share of the frame on any plate and at any proxy scale.
enum class ParamUnit {
  Plain,   // no conversion (seconds, degrees, fractions, metres, counts)
  Length,  // pixels (or pixels per second) at 1080 lines
  Area,    // square pixels at 1080 lines
};

// The reference height of ParamUnit::Length and Area: a value is in pixels of a plate this tall.
inline constexpr double kLengthReferenceLines = 1080.0;

// Canonical pixels per "pixel at 1080 lines" on a frame `frameHeight` canonical pixels tall.
double lengthScale(double frameHeight);

// `value` in `unit` (at 1080 lines) as the effect's canonical pixels on a frame this tall, and
// back.
double toCanonical(ParamUnit unit, double value, double frameHeight);
double fromCanonical(ParamUnit unit, double value, double frameHeight);

struct ParamDef {
  const char* name = "";   // script name; never change it within a major version
  const char* label = "";  // what the user reads
  const char* hint = "";   // tooltip: what it does, in which unit
  ParamKind kind = ParamKind::Real;
  const char* group = "";            // name of the GroupDef it sits in
  ParamRange range;                  // numeric kinds
  std::vector<const char*> options;  // Choice: one label per enumerator, in enum order
  BindFn bind = nullptr;
  bool animates = true;  // false: a change rebuilds the scene (or the host cannot animate it)
  // Point kinds whose field has no meaningful core default (spare impact slots): where to put
  // the handle, normalised to the frame.
  std::optional<Vec2> normalisedSpot;
  int digits = 3;                     // decimals shown (Real, Point)
  ParamUnit unit = ParamUnit::Plain;  // Real: how the value follows the plate's size
};

struct GroupDef {
  const char* name;
  const char* label;
  bool open;  // initially unfolded
};

const std::vector<GroupDef>& paramGroups();
const std::vector<ParamDef>& paramTable();

// A parameter value in the units of its field: Real/Integer/Seed/Flag/Choice in v[0], Point in
// v[0..1] (canonical pixels), PointY in v[1], Colour in v[0..2], Folder in text.
struct ParamValue {
  double v[3] = {0, 0, 0};
  std::string text;
};

// The value of `def`'s field in `settings` (for defaults), and the C++ type it found there.
ParamValue readField(const ParamDef& def, Settings& settings, ParamKind* foundKind = nullptr);
// Stores `value` in `def`'s field (clamping choices and seeds into range).
void writeField(const ParamDef& def, const ParamValue& value, Settings& settings);

// A hash of every parameter's value in `settings` (as the table reads it) but the entry named
// `except`: with the inputs and the request, what a frame depends on besides that parameter.
std::uint64_t settingsKey(const Settings& settings, const char* except);

// Effect time of a host frame: seconds since `startFrame` at `framesPerSecond`.
double effectSeconds(double frame, double startFrame, double framesPerSecond);
// The frame rate to convert with: the effect instance's, else the output clip's, else 24
// (the first of them that is a positive finite number).
double chooseFrameRate(double instanceRate, double outputClipRate);

}  // namespace crackfx::ofx
