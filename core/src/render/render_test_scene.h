// Synthetic fracture scenes with known geometry, for the render's tests and benchmark: a level
// or pitched camera, polygons extruded into prisms that at rest project exactly onto their
// canonical polygon, a Voronoi slab of prisms, and scattered "mid-fall" poses.
#pragma once

#include <cstdint>
#include <vector>

#include "crackfx/camera.h"
#include "crackfx/fragments.h"
#include "crackfx/geometry.h"
#include "crackfx/image.h"
#include "crackfx/render.h"

namespace crackfx::render {

// The default settings with shadows on at the given darkness.
RenderParams renderParamsWithShadows(double darkness = 0.5);

// A camera `height` metres above the ground looking towards -z, pitched down by `pitchDegrees`,
// with the given horizontal field of view.
Camera makeTestCamera(int frameWidth, int frameHeight, double fovDegrees, double height,
                      double pitchDegrees);

// The canonical polygon `outline` (convex or not, counter-clockwise) placed at `depth` metres
// in front of the camera and extruded away from it by `thickness` metres along the camera rays,
// so that at rest it covers exactly `outline` on screen and its sides are edge-on. Body space
// is relative to the vertex centroid; the rest pose is that centroid, unrotated.
Fragment extrudeOutline(const Camera& camera, const Ring& outline, double depth, double thickness,
                        int id, int layer);

// Voronoi cells of about `count` jittered sites inside the convex `outline`, each extruded as
// above; fragment i is cell i, side colours vary per cell.
// `cells`, when given, receives each fragment's canonical polygon.
std::vector<Fragment> voronoiSlab(const Camera& camera, const Ring& outline, int count,
                                  double depth, double thickness, std::uint64_t seed,
                                  std::vector<Ring>* cells = nullptr);

// Poses part-way through a fall: each fragment turned about a random axis by up to
// `progress` x 180 degrees, dropped towards the ground and spread sideways.
std::vector<Pose> scatteredPoses(const std::vector<Fragment>& fragments, double progress,
                                 std::uint64_t seed);

// An axis-aligned box of half extents `half` (metres) around its centre: the +z face is the
// front, the -z face the back, the others sides. The rest pose is left at the origin.
Fragment makeBox(Vec3 half, int id, int layer);

// A regular polygon of `sides` vertices, counter-clockwise (canonical pixels).
Ring regularPolygon(Vec2 centre, double radius, int sides, double startDegrees = 0.0);

// A whole frame: a painted object (colour bands, ink cracks along the cells) of about `count`
// fragments covering about a quarter of the frame, over a sky-and-ground background.
struct TestShatter {
  Camera camera;
  std::vector<Fragment> fragments;
  Image texture;     // image pixels at scale 1
  Image background;  // image pixels at scale 1

  FractureScene view() const;
};
TestShatter makeTestShatter(int frameWidth, int frameHeight, int count, std::uint64_t seed);

}  // namespace crackfx::render
