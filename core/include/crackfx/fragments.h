// Stage 6 (paper §6, Fig. 7): each cell extruded into a thick 3D fragment, each layer on its own
// depth plane so that at rest its projection is exactly the plate.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "crackfx/camera.h"
#include "crackfx/cells.h"
#include "crackfx/geometry.h"
#include "crackfx/image.h"
#include "crackfx/key.h"
#include "crackfx/status.h"

namespace crackfx {

enum class ObjectType { Hollow, Solid };  // thickness d, or 1.5 d (paper §6)

// The colour of the sides and backs of one half's pieces (paper §6: "faces other than the
// front one are assigned by the user"); cel bands and outlines shade it as any side.
enum class SideTone {
  Auto,     // the side texture when there is one (EffectInputs::sideTexture), else a darker
            // tone of each cell's own colour
  Colour,   // `colour`, for every piece of the half (e.g. the terracotta inside of a vase)
  Texture,  // the side texture (required), over the darker tone where it is transparent
};
struct SideFaces {
  SideTone tone = SideTone::Auto;
  float colour[3] = {0.55f, 0.3f, 0.18f};  // scene-linear RGB, >= 0
};

inline void hashFields(KeyBuilder& key, const SideFaces& s) {
  key.add(s.tone).add(s.colour);
}

struct FragmentParams {
  ObjectType type = ObjectType::Hollow;
  double thickness = 0.05;  // d, as a fraction of the object's height, in (0, 1]
  double backDepth = 0.5;   // BH plane behind the FH plane, as a fraction of the object's width
  SideFaces sides[2];       // [kFrontLayer], [kBackLayer]
};
FragmentParams defaultFragmentParams();
Status validate(const FragmentParams& params);
inline void hashFields(KeyBuilder& key, const FragmentParams& p) {
  key.add(p.type).add(p.thickness).add(p.backDepth).add(p.sides);
}

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
Vec3 rotate(const Quat& q, Vec3 v);
Quat multiply(const Quat& a, const Quat& b);
Quat conjugate(const Quat& q);  // the inverse rotation of a unit quaternion

// Body to world: world = rotate(rotation, local) + translation.
struct Pose {
  Quat rotation;
  Vec3 translation;  // metres: the centre of mass in world space
};

enum FaceKind : std::uint8_t { kFaceFront = 0, kFaceBack = 1, kFaceSide = 2 };

// A closed, outward-facing, watertight triangle mesh: vertices [0, n) are the front face (on the
// layer's vertical depth plane, in the order of the cell's rings: outer, then holes), [n, 2n) the
// back face, each back vertex on its front vertex's camera ray, so at rest the fragment projects
// exactly onto its cell and no side face is seen.
struct Fragment {
  int id = -1;                // = cell id; creation order of the rigid bodies
  std::uint32_t pieceId = 0;  // = the cell's piece id: what names the piece in the outputs
  int layer = 0;
  Pose rest;                                  // pose at t = 0
  std::vector<Vec3> vertices;                 // body space, metres, relative to the centre of mass
  std::vector<std::array<int, 3>> triangles;  // outward facing (counter-clockwise seen outside)
  std::vector<FaceKind> faceKinds;            // one per triangle
  double volume = 0;                          // cubic metres
  double thickness = 0;                       // metres between the front and back planes
  double planeDepth = 0;  // metres: the front face lies on the vertical plane z = -planeDepth
  // Scene-linear: a darker tone of the cell's own colour (also under a side texture), or its
  // half's SideFaces colour.
  float sideColour[3] = {0, 0, 0};
};

// At most this many fragments are built, the most the simulation takes (a clear error above
// it; the site counts set it): what one core of the 2-core build machine does in a time a farm
// takes. The demo house at 1080p falls to rest in 5002 pieces in 82 to 90 s of CPU time and
// 0.75 GB (2002 pieces: 20 s, 0.41 GB; the time grows as the count to the power 1.5), writes a
// 55 MB cache file (11 KB a piece) and renders a frame in 0.52 s of CPU; see the README's "How
// many pieces". Here 5000 pieces and a tenth more for the cells a concave outline cuts.
constexpr int kMaxFragments = 5500;
static_assert(2 * kMaxSitesPerLayer * 11 <= kMaxFragments * 10, "room for cut cells");

// Layer planes, one per island of a half (Cell::island): FH where the floor row meets the
// ground, BH `backDepth` x object width behind it; an island with no other island below it
// across its width stands where its own lowest row meets the ground (farther than the lowest
// island, as the ground's depth at that row), one above another stands on that one's plane (a
// figure on its pedestal); a plane moves towards the camera as far as needed for its island's
// lowest back edge to stand on (never under) the ground, and a BH island never reaches into a FH
// island's slab it overlaps on the image. `textures[layer]`: premultiplied RGBA layer textures in
// image pixels at `scale` image px per canonical px (either may be null: a neutral side colour),
// for the side colour; each covers its own rectangle of the frame (Image::rect). Output in cell
// order; degenerate cells (no area) are skipped. Each fragment is built from its cell alone, on up
// to `threads` threads: the result does not depend on them.
Status buildFragments(const std::vector<Cell>& cells, const Camera& camera,
                      const FragmentParams& params, const Image* const textures[2], double scale,
                      std::vector<Fragment>& out, int threads = 1);

// World-space position of a body-space point under a pose.
inline Vec3 transform(const Pose& pose, Vec3 local) {
  return rotate(pose.rotation, local) + pose.translation;
}

}  // namespace crackfx
