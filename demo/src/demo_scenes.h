// Built-in demo scenes for `crackfx demo`: three flat cartoon drawings made by our own code (no
// downloaded art), after the paper's Figs. 8-10, each with the inputs the effect needs.
//
//   "bowl"   - a hollow bowl seen slightly from above (Fig. 8)
//   "house"  - a solid cartoon house in two-point perspective (Fig. 9)
//   "statue" - a solid statue of a cartoon figure, arms on hips, on a plinth (Fig. 10)
//
// Plain C++17: no OFX, no crackfx::core, no file I/O. Every scene is a pure function of
// (name, width, height): the same bits on every call, in every process.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace crackfx::demo {

// A float image, rows bottom to top (pixel (0, 0) is the bottom-left pixel, y up), channels
// interleaved. RGBA images are premultiplied scene-linear (Rec.709 primaries, linear light).
struct DemoImage {
  int width = 0;     // pixels
  int height = 0;    // pixels
  int channels = 0;  // 1 (a matte) or 4 (RGBA)
  std::vector<float> pixels;

  DemoImage() = default;
  DemoImage(int w, int h, int c, float fill = 0.0f)
      : width(w), height(h), channels(c), pixels(std::size_t(w) * std::size_t(h) * c, fill) {}

  bool empty() const { return width <= 0 || height <= 0 || channels <= 0; }
  float* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * channels; }
  const float* at(int x, int y) const {
    return pixels.data() + (std::size_t(y) * width + x) * channels;
  }
};

// One tuned parameter value for the plugin, as text.
struct DemoParam {
  std::string name;
  std::string value;
};

struct DemoScene {
  std::string name;         // "bowl", "house", "statue"
  std::string description;  // one or two sentences for people: what the scene shows

  DemoImage plate;        // RGBA: the drawing, object over its background, painted shadow
  DemoImage frontMatte;   // 1 channel: FH, the object's front half (edge = ink's outer edge)
  DemoImage backMatte;    // 1 channel: BH, the back half, including where FH hides it
  DemoImage shadowMatte;  // 1 channel: the painted shadow on the floor, whole shape
  DemoImage background;   // RGBA: the plate without object and painted shadow (for tests)

  int firstFrame = 0;  // frame range to render, inclusive
  int lastFrame = 108;
  double framesPerSecond = 24.0;
  // The frames a contact sheet shows, in order, like the strips of the paper's figures: the
  // crack phase, the release, the fall, the pile, the rest (tuned with the parameters below).
  std::vector<int> keyFrames;

  // Tuned values for the effect, by the plugin's parameter names (plugin/src/param_table.cpp
  // when these scenes were made; the demo command should check each name against the plugin
  // and fail loudly on one it does not know). Points are "x,y" in canonical pixels of this
  // plate (origin bottom-left, y up; of the horizon and floor handles only y counts, x is
  // mid-frame); lengths in pixels; times in seconds of effect time (0 is the start frame);
  // flags "true" / "false"; choices by their label.
  //
  //   objectType                        "Hollow" | "Solid" (thickness d or 1.5 d, paper §6)
  //   impact1, impact1Position, impact1Start    the first impact (impact2... in some scenes)
  //   horizonFromPlate, horizon         "false": the image row of the horizon as given (the
  //                                     painter's eye level), not one found in the plate
  //   floorFromMattes, floor            the object stands at the bottom of its mattes (row given)
  //   fieldOfView                       degrees, horizontal, of the camera that drew the plate
  //   objectHeight                      metres: the real height of the object (mattes' height)
  //   thickness                         fragment thickness d, as a fraction of object height
  //   backDepth                         BH behind FH, as a fraction of the object's width
  //   frontCellCount, backCellCount     Voronoi cells (pieces) in FH and in BH
  //   frontDistribution, backDistribution   "Even" | "Central" (small pieces near impacts)
  //   frontSeed, backSeed               integers: crack patterns
  //   crackInitialLength, crackSpeed    L0 (pixels) and dL (pixels per second)
  //   crackWidth, crackWidening, crackMaxWidth   W0, dW, the widest: matched to the ink lines
  //   zigAmplitude, zigWavelength       pixels
  //   inkColour                         "r,g,b" scene-linear: the drawing's own ink
  std::vector<DemoParam> params;

  // The value of a named parameter, or "" when the scene does not set it.
  std::string param(const std::string& name) const;
};

// The scene names, in the order the demo renders them.
std::vector<std::string> demoSceneNames();

// Draws scene `name` at width x height pixels (16 to 16384 each; 960x540 is the demo's size).
// Returns false with a one-sentence `error` for an unknown name or an absurd size, leaving `out`
// untouched. `out` is overwritten whole; its images' storage is reused when large enough.
// Thread safety: safe to call concurrently on different `out` (no shared state).
bool makeDemoScene(const std::string& name, int width, int height, DemoScene& out,
                   std::string& error);

}  // namespace crackfx::demo
