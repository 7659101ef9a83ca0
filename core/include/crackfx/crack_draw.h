// Stage 5, drawing (paper Figs. 5-6): crack lines that zig along their edges, widen with age
// (W = W0 + dW * age, clamped), taper at the growing tip, antialiased, in ink.
#pragma once

#include <cstdint>
#include <vector>

#include "crackfx/cells.h"
#include "crackfx/crack_timing.h"
#include "crackfx/image.h"
#include "crackfx/status.h"

namespace crackfx {

struct CrackStyle {
  double width0 = 1.2;       // W0, canonical pixels
  double widthSpeed = 4.0;   // dW, canonical pixels per second of age
  double widthMax = 4.0;     // canonical pixels
  double zigAmplitude = 1.5;   // canonical pixels, perpendicular to the edge
  double zigWavelength = 14.0;  // canonical pixels between zig corners
  double tipTaper = 10.0;      // canonical pixels over which the growing tip narrows to nothing
  float ink[3] = {0.015f, 0.012f, 0.01f};  // scene-linear RGB
  double opacity = 1.0;
  std::uint64_t seed = 1;
};
CrackStyle defaultCrackStyle();
Status validate(const CrackStyle& style);

// The zig polyline of one edge, with each point's arc length along the straight edge.
struct CrackPath {
  int edge = -1;
  std::vector<Vec2> points;   // canonical pixels, from node a to node b
  std::vector<double> along;  // arc length along the straight edge of each point
};
std::vector<CrackPath> buildCrackPaths(const CrackGraph& graph, const CrackStyle& style, int layer);

// Ink coverage in [0, 1] at time t of every pixel of `window` (image pixels at `scale` image px
// per canonical px), written into `coverage` (1 channel, window-sized, pixel (0,0) = window
// corner). Each pixel's value depends only on its own position: tiles agree with whole frames.
void rasterizeCracks(const CrackGraph& graph, const std::vector<CrackPath>& paths,
                     const CrackTiming& timing, const CrackStyle& style, double t, double scale,
                     const PixelRect& window, Image& coverage);

}  // namespace crackfx
