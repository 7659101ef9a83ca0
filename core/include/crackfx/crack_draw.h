// Stage 5, drawing (paper Figs. 5-6): crack lines that zig along their edges, widen with age
// (W = W0 + dW * age, clamped), taper at the growing tip, antialiased, in ink.
#pragma once

#include <cstdint>
#include <vector>

#include "crackfx/cells.h"
#include "crackfx/crack_timing.h"
#include "crackfx/image.h"
#include "crackfx/key.h"
#include "crackfx/status.h"

namespace crackfx {

struct CrackDrawParams {
  double width0 = 1.2;          // W0, canonical pixels
  double widthSpeed = 4.0;      // dW, canonical pixels per second of age
  double widthMax = 4.0;        // canonical pixels
  double zigAmplitude = 1.5;    // canonical pixels, perpendicular to the edge
  double zigWavelength = 14.0;  // canonical pixels between zig corners
  double tipTaper = 10.0;       // canonical pixels over which the growing tip narrows to nothing
  float ink[3] = {0.015f, 0.012f, 0.01f};  // scene-linear RGB
  double opacity = 1.0;
  std::uint64_t seed = 1;
};
CrackDrawParams defaultCrackDrawParams();
Status validate(const CrackDrawParams& style);
inline void hashFields(KeyBuilder& key, const CrackDrawParams& p) {
  key.add(p.width0).add(p.widthSpeed).add(p.widthMax).add(p.zigAmplitude).add(p.zigWavelength);
  key.add(p.tipTaper).add(p.ink).add(p.opacity).add(p.seed);
}

// The zig polyline of one edge, with each point's arc length along the straight edge.
struct CrackPath {
  int edge = -1;
  std::vector<Vec2> points;   // canonical pixels, from node a to node b (exactly the nodes)
  std::vector<double> along;  // arc length along the straight edge of each point
};
// Deterministic in (style.seed, layer, edge id): corners alternate sides, with keyed jitter.
std::vector<CrackPath> buildCrackPaths(const CrackGraph& graph, const CrackDrawParams& style,
                                       int layer);

// The stroke segments of one layer that have ink at time t, ready to rasterise any window.
// Holds pointers to its arguments: they must outlive it.
struct CrackStrokes {
  struct Segment {
    Vec2 p0, p1;            // image pixels
    double u0 = 0, u1 = 0;  // arc length along the edge at p0, p1 (canonical pixels)
    int edge = -1;
    PixelRect box;  // image pixels the stroke may touch
  };
  std::vector<Segment> segments;
  // Segments by 64-pixel bin of image space (bin (i, j) covers x in [64 i, 64 i + 64) and the
  // same in y), so a window visits only the segments near it.
  std::vector<std::vector<int>> bins;
  PixelRect binRange;  // bins covered, in bin units
  const CrackGraph* graph = nullptr;
  const CrackTiming* timing = nullptr;
  CrackDrawParams style;
  double t = 0, scale = 1;
};
CrackStrokes strokeCracks(const CrackGraph& graph, const std::vector<CrackPath>& paths,
                          const CrackTiming& timing, const CrackDrawParams& style, double t,
                          double scale);

// Ink coverage in [0, 1] of every pixel of `window` (image pixels), combined by max into
// `coverage` (1 channel, window-sized, pixel (0,0) = window corner; must be zeroed or hold an
// earlier coverage). Each pixel's value depends only on its own position: tiles agree with whole
// frames and threads with one thread, bit for bit.
// Returns whether any segment came near the window (false: coverage untouched).
bool rasterizeStrokes(const CrackStrokes& strokes, const PixelRect& window, Image& coverage);

// strokeCracks + rasterizeStrokes into a fresh window-sized coverage image.
void rasterizeCracks(const CrackGraph& graph, const std::vector<CrackPath>& paths,
                     const CrackTiming& timing, const CrackDrawParams& style, double t,
                     double scale, const PixelRect& window, Image& coverage);

// Width of the ink (canonical pixels) at a point of age `age` seconds: W0 + dW * age, clamped,
// narrowed over the last tipTaper pixels behind a moving front (`speed`, pixels per second).
double crackWidth(const CrackDrawParams& style, double age, double speed);

// A time from which the layer of `timing` is inked alike at every later time, to the bit: every
// edge cracked end to end and every point of it past its widening and its tip taper (with a
// margin over rounding). kNever when the layer never cracks through.
double inkSettledAt(const CrackTiming& timing, const CrackDrawParams& style);

}  // namespace crackfx
