// Stage 8 (paper §6): a pinhole camera whose picture is the plate, and the virtual ground plane,
// both from handles a user sees on the image. World space: metres, y up, ground plane y = 0,
// camera looking towards -z.
#pragma once

#include "crackfx/geometry.h"
#include "crackfx/status.h"

namespace crackfx {

struct CameraParams {
  double horizonY = 0.0;      // canonical pixels (y up): the image row of the horizon
  bool floorFromMattes = true;  // floor line at the bottom of the mattes
  double floorY = 0.0;        // canonical pixels: the image row where the object stands
  double fovDegrees = 40.0;   // horizontal field of view
  double objectHeight = 0.3;  // metres: real height of the object (the mattes' height)
};
CameraParams defaultCameraParams();
Status validate(const CameraParams& params);

struct Ray {
  Vec3 origin;
  Vec3 direction;  // unit length
};

struct Camera {
  int frameWidth = 0, frameHeight = 0;  // canonical pixels
  double focal = 1.0;                    // canonical pixels
  Vec3 position;                         // metres
  Vec3 right, up, forward;               // orthonormal world-space basis; forward = view axis
  double metresPerPixelAtObject = 0.0;   // world scale at the object's depth

  Vec2 project(Vec3 world) const;  // canonical pixels; undefined behind the camera
  double depth(Vec3 world) const;  // distance along `forward`, metres
  Ray ray(Vec2 canonical) const;   // through a canonical image point
};

struct Ground {
  double height = 0.0;  // world y of the plane (always 0 here; kept for clarity)
};

// `objectBounds`: bounds of all mattes, canonical pixels. Fails when the floor line is not below
// the horizon, or the sizes are absurd, naming the handle to move.
Status buildCamera(const CameraParams& params, int frameWidth, int frameHeight,
                   const Box2& objectBounds, Camera& camera);

}  // namespace crackfx
