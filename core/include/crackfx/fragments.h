// Stage 6 (paper §6, Fig. 7): each cell extruded into a thick 3D fragment, each layer on its own
// depth plane so that at rest its projection is exactly the plate.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "crackfx/camera.h"
#include "crackfx/cells.h"
#include "crackfx/geometry.h"
#include "crackfx/status.h"

namespace crackfx {

enum class ObjectType { Hollow, Solid };  // thickness d, or 1.5 d (paper §6)

struct FragmentParams {
  ObjectType type = ObjectType::Hollow;
  double thickness = 0.05;  // d, as a fraction of the object's height
  double backDepth = 0.5;   // BH plane behind the FH plane, as a fraction of the object's width
};
FragmentParams defaultFragmentParams();
Status validate(const FragmentParams& params);

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
Vec3 rotate(const Quat& q, Vec3 v);
Quat multiply(const Quat& a, const Quat& b);

// Body to world: world = rotate(rotation, local) + translation.
struct Pose {
  Quat rotation;
  Vec3 translation;  // metres: the centre of mass in world space
};

enum FaceKind : std::uint8_t { kFaceFront = 0, kFaceBack = 1, kFaceSide = 2 };

struct Fragment {
  int id = -1;  // = cell id; creation order of the rigid bodies
  int layer = 0;
  Pose rest;                               // pose at t = 0
  std::vector<Vec3> vertices;              // body space, metres, relative to the centre of mass
  std::vector<std::array<int, 3>> triangles;  // outward facing
  std::vector<FaceKind> faceKinds;            // one per triangle
  double volume = 0;                          // cubic metres
  float sideColour[3] = {0, 0, 0};  // scene-linear: a darker tone of the cell's own colour
};

Status buildFragments(const std::vector<Cell>& cells, const Camera& camera,
                      const FragmentParams& params, std::vector<Fragment>& out);

}  // namespace crackfx
