// The art-direction views (ViewMode Cells, CrackGraph, Mattes): what the crack model built, drawn
// over the dimmed plate. Each is a pure function of the scene, parameters, time and pixel
// position, so tiles and threads agree bit for bit like the final render.
#pragma once

#include "crackfx/effect.h"
#include "scene/scene.h"

namespace crackfx::views {

struct ViewInputs {
  const scene::Scene* scene = nullptr;
  const scene::Cracks* cracks = nullptr;
  const EffectParams* params = nullptr;
  const Image* plate = nullptr;  // image pixels
  double t = 0;                  // seconds
};

// Cells: flat colour per cell (stable per cell id), back cells where the back half shows, cell
// borders, outline and sites.
void renderCells(const ViewInputs& in, const PixelRect& window, int threads, const ImageView& out);

// Crack graph: edges coloured by arrival time (blue early ... red late), bright and wide where
// cracked at t, dim where still to come; activating seeds as dots (impacts: white ring on red,
// joined to where the impact was; yellow: a part lit by a crack running along the outline),
// outline in grey.
void renderCrackGraph(const ViewInputs& in, const PixelRect& window, int threads,
                      const ImageView& out);

// Mattes: FH red, BH green where it shows and hatched where FH hides it, shadow blue, outlines
// and impact marks.
void renderMattes(const ViewInputs& in, const PixelRect& window, int threads, const ImageView& out);

}  // namespace crackfx::views
