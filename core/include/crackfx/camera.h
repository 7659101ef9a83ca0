// Stage 8 (paper §6): a pinhole camera whose picture is the plate, and the virtual ground plane,
// both from handles a user sees on the image. World space: metres, y up, ground plane y = 0,
// camera looking towards -z (pitched about x, no roll, no yaw).
#pragma once

#include "crackfx/geometry.h"
#include "crackfx/image.h"
#include "crackfx/key.h"
#include "crackfx/status.h"

namespace crackfx {

struct CameraParams {
  // Find the horizon painted in the plate (where a sky meets the ground: camera/horizon_find.h);
  // where none is found, or when off, horizonY is the horizon. The effect resolves it before
  // the camera is built (buildCamera takes horizonY as it is).
  bool horizonFromPlate = true;
  double horizonY = 0.0;  // canonical pixels (y up): the image row of the horizon
  // The floor line at the bottom of the mattes; when that is on or above the horizon, the
  // object hangs (a banner, a lamp, a bird) and its pieces fall to a floor line a quarter of
  // the way from the frame's bottom up to the horizon.
  bool floorFromMattes = true;
  double floorY = 0.0;       // canonical pixels: the image row where the object stands
  double fovDegrees = 40.0;  // horizontal field of view, degrees, in (1, 170)
  // metres: real height of the object, from where it stands (the floor line) to its top, or
  // of its mattes when it hangs
  double objectHeight = 0.3;
};
CameraParams defaultCameraParams();
Status validate(const CameraParams& params);
inline void hashFields(KeyBuilder& key, const CameraParams& p) {
  key.add(p.horizonFromPlate)
      .add(p.horizonY)
      .add(p.floorFromMattes)
      .add(p.floorY)
      .add(p.fovDegrees)
      .add(p.objectHeight);
}

struct Ray {
  Vec3 origin;
  Vec3 direction;  // unit length
};

struct Camera {
  int frameWidth = 0, frameHeight = 0;  // canonical pixels
  double focal = 1.0;                   // canonical pixels
  Vec3 position;                        // metres: (0, camera height, 0)
  Vec3 right, up, forward;              // orthonormal world-space basis; forward = view axis
  double metresPerPixelAtObject = 0.0;  // world scale on the floor depth plane at the floor row

  // The set-up the camera was solved from (filled by buildCamera).
  double horizonY = 0.0;      // canonical pixels: image row of the horizon
  double floorY = 0.0;        // canonical pixels: image row where the object stands
  double floorDepth = 0.0;    // metres: -z of the vertical plane where the floor row meets y = 0
  double objectHeight = 0.0;  // metres
  Box2 objectBounds;          // canonical pixels: bounds of all mattes
  bool hangs = false;         // the mattes' bottom is on or above the horizon (floorFromMattes)

  Vec2 project(Vec3 world) const;  // canonical pixels; undefined behind the camera
  double depth(Vec3 world) const;  // distance along `forward`, metres
  Ray ray(Vec2 canonical) const;   // through a canonical image point
  // Where the ray through `canonical` meets the vertical plane z = -planeDepth (metres).
  Vec3 onDepthPlane(Vec2 canonical, double planeDepth) const;
  // Distance (metres, along -z) at which the ray of image row `y` meets the ground; +infinity for
  // rows on or above the horizon.
  double groundDepthOfRow(double y) const;
};

struct Ground {
  double height = 0.0;  // world y of the plane (always 0 here; kept for clarity)
};

// `objectBounds`: bounds of all mattes, canonical pixels. The horizon handle sets the pitch, the
// field of view the focal length, and the object's height (metres over its matte height in
// pixels) the world scale: the camera height follows from the angles of the floor row and of the
// object's top row (and of its bottom row, when it hangs). Fails when a Floor Line set by hand
// is not below the horizon, or the sizes are absurd, naming the handle to move. An object whose
// top is above the horizon is fine (tall objects), and so is one wholly above it (it hangs).
Status buildCamera(const CameraParams& params, int frameWidth, int frameHeight,
                   const Box2& objectBounds, Camera& camera);

// ViewMode::Ground: the plate with the ground grid (1 m lines, perspective-correct, antialiased,
// fading out where the lines get denser than the pixels), the horizon (cyan), the floor line
// (yellow) and the object's top row (magenta, thin) drawn over it. `plate` and `out` are in image
// pixels at `scale` image px per canonical px; pixels of `window` are written, those outside the
// plate get a transparent background. Thread safe (pure).
void drawGroundView(const Camera& camera, const Image& plate, double scale, const PixelRect& window,
                    const ImageView& out);

}  // namespace crackfx
