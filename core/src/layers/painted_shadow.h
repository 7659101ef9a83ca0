// The light of a plate, estimated from its painted shadow (the ShadowMatte), so that the computed
// shadows that replace the painted one fall the same way and are as dark.
//
// Direction: the object's centroid (its mattes' centroid on screen, on the front half's plane)
// stands above its foot on the ground; the painted shadow's centroid (its pixels back-projected
// onto the ground plane, each weighted by its matte value and its area on the ground) lies away
// from the light: the azimuth is the way from the shadow's centroid back to the foot, and the
// elevation the angle under which the centroid's height is seen from the shadow's centroid
// (exact for a flat object under a directional light), clamped to [15, 80] degrees.
// Darkness: the least-squares d of plate = clean x (1 - d x matte) over the painted shadow
// outside the object (and a pixel around it), on luminance.
#pragma once

#include <string>

#include "crackfx/camera.h"
#include "crackfx/image.h"
#include "crackfx/layers.h"

namespace crackfx::shadow {

constexpr double kMinElevation = 15.0;  // degrees: below, a painted shadow is too long to trust
constexpr double kMaxElevation = 80.0;  // degrees: a shadow right under the object

struct PaintedLight {
  bool hasDirection = false;  // azimuth and elevation below are the estimate
  double azimuthDegrees = 0, elevationDegrees = 0;
  bool hasDarkness = false;
  double darkness = 0;
  // Why something could not be estimated (the parameters then rule): one sentence, or empty.
  std::string warning;
};

// `layers` with textures (the clean background) and a ShadowMatte, `plate` the Source at the
// layers' size (RGBA), `background` the Background clip they were built from (or null).
// Deterministic: sums in a fixed order, independent of any thread count.
PaintedLight estimateLight(const Camera& camera, const Layers& layers, const Image& plate,
                           const Image* background);

}  // namespace crackfx::shadow
