// prepareFractureFrame: validation, posing, face groups and outlines, projection, BVH.
#include "render/render_frame.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "common/number_text.h"
#include "render/render_shade.h"
#include "render/render_shadow.h"

namespace crackfx {

RenderParams defaultRenderParams() {
  return RenderParams{};
}

Status validate(const RenderParams& s) {
  const LightParams& l = s.light;
  if (!std::isfinite(l.azimuthDegrees)) {
    return Status::error("Light Azimuth is not a number: set it in degrees (0 = from the camera)");
  }
  if (!(l.elevationDegrees > 0.0 && l.elevationDegrees <= 90.0)) {
    return Status::error("Light Elevation is " + numberText(l.elevationDegrees) +
                         " degrees: the light must be above the horizon to light the pieces and "
                         "cast their shadows, set it above 0 and at most 90 (overhead)");
  }
  if (l.bands < 1 || l.bands > 8) {
    return Status::error("Light Bands is " + numberText(l.bands) +
                         ": set it between 1 and 8 (3 gives the usual cartoon look)");
  }
  if (!(l.bandContrast >= 0.0 && l.bandContrast <= 1.0)) {
    return Status::error("Band Contrast is " + numberText(l.bandContrast) +
                         ": set it between 0 (flat) and 1 (darkest band black)");
  }
  if (!(l.softnessDegrees >= 0.0 && l.softnessDegrees <= 20.0)) {
    return Status::error("Shadow Softness is " + numberText(l.softnessDegrees) +
                         " degrees: set it between 0 (hard edges) and 20");
  }
  if (l.shadowDarkness > 0 && !(0.5 * l.softnessDegrees < l.elevationDegrees)) {
    return Status::error("Shadow Softness is " + numberText(l.softnessDegrees) +
                         " degrees with the light " + numberText(l.elevationDegrees) +
                         " degrees up: part of the light would be under the horizon, lower the "
                         "softness below twice the elevation or raise the light");
  }
  if (!(l.shadowDarkness >= 0.0 && l.shadowDarkness <= 1.0)) {
    return Status::error("Shadow Darkness is " + numberText(l.shadowDarkness) +
                         ": set it between 0 (no shadows) and 1 (black)");
  }
  if (l.shadowBands < 1 || l.shadowBands > 8) {
    return Status::error("Shadow Bands is " + numberText(l.shadowBands) +
                         ": set it between 1 (one flat tone) and 8");
  }
  if (!(s.outline.width >= 0.0 && s.outline.width <= 50.0)) {
    return Status::error("Outline Width is " + numberText(s.outline.width) +
                         " pixels: set it between 0 (no ink) and 50");
  }
  for (float c : s.outline.colour) {
    if (!std::isfinite(c)) return Status::error("Outline Colour is not a number: pick a colour");
  }
  if (s.edgeSamples != 0 && s.edgeSamples != 4 && s.edgeSamples != 8 && s.edgeSamples != 16) {
    return Status::error("Edge Samples is " + numberText(s.edgeSamples) + ": use 0, 4, 8 or 16");
  }
  if (s.shadowSamples != 1 && s.shadowSamples != 4 && s.shadowSamples != 8) {
    return Status::error("Shadow Samples is " + numberText(s.shadowSamples) + ": use 1, 4 or 8");
  }
  return Status::success();
}

namespace {

using render::Edge;
using render::FaceGroup;
using render::FragmentState;
using render::PosedScene;

bool finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool validImage(const Image* image) {
  return image != nullptr && !image->empty() && image->channels == 4 &&
         (image->borrowed() || image->pixels.size() == image->sampleCount());
}

Status validateScene(const FractureScene& scene) {
  if (scene.camera == nullptr || scene.fragments == nullptr) {
    return Status::error("fracture render: no camera or no fragments were given");
  }
  const Camera& c = *scene.camera;
  if (c.frameWidth <= 0 || c.frameHeight <= 0 || !(c.focal > 0) || !std::isfinite(c.focal) ||
      !finite(c.position) || !finite(c.right) || !finite(c.up) || !finite(c.forward)) {
    return Status::error("fracture render: the camera is not set up; check the ground handles");
  }
  if (!validImage(scene.background)) {
    return Status::error("fracture render: no background image (RGBA) was given");
  }
  if (scene.background->x0 != 0 || scene.background->y0 != 0) {
    return Status::error(
        "fracture render: the background must cover the frame from pixel (0, 0); give a part of "
        "it as the background patch");
  }
  if (scene.paintedBackground != nullptr &&
      (!validImage(scene.paintedBackground) ||
       scene.paintedBackground->width != scene.background->width ||
       scene.paintedBackground->height != scene.background->height)) {
    return Status::error(
        "fracture render: the painted background is not an RGBA image of the background's size");
  }
  if (!(scene.backgroundFade >= 0.0f && scene.backgroundFade <= 1.0f)) {
    return Status::error("fracture render: the background fade must be between 0 and 1");
  }
  struct Patch {
    const Image* image;
    const Image* over;
    const char* name;
  };
  for (const Patch& p :
       {Patch{scene.backgroundPatch, scene.background, "background"},
        Patch{scene.paintedPatch, scene.paintedBackground, "painted background"}}) {
    if (p.image == nullptr) continue;
    if (p.over == nullptr || !validImage(p.image) ||
        !(p.image->rect().intersect(p.over->rect()) == p.image->rect())) {
      return Status::error(std::string("fracture render: the ") + p.name +
                           " patch is not an RGBA window inside the " + p.name);
    }
  }
  for (int l = 0; l < kLayerCount; ++l) {
    if (scene.sideTexture[l] != nullptr && !validImage(scene.sideTexture[l])) {
      return Status::error("fracture render: the " + std::string(layerName(l)) +
                           " side texture is not an RGBA image");
    }
  }
  for (const Fragment& f : *scene.fragments) {
    const std::string name = "fracture render: fragment " + std::to_string(f.id);
    if (f.layer < 0 || f.layer >= kLayerCount || !validImage(scene.texture[f.layer])) {
      return Status::error(name + " has no layer texture (RGBA)");
    }
    if (f.faceKinds.size() != f.triangles.size()) {
      return Status::error(name + " has a face kind count unlike its triangle count");
    }
    for (const Vec3& v : f.vertices) {
      if (!finite(v)) return Status::error(name + " has a vertex that is not a number");
    }
    for (const auto& t : f.triangles) {
      for (int k : t) {
        if (k < 0 || std::size_t(k) >= f.vertices.size()) {
          return Status::error(name + " has a triangle with a vertex out of range");
        }
      }
    }
    if (!finite(f.rest.translation)) {
      return Status::error(name + " has a rest pose that is not a number");
    }
  }
  return Status::success();
}

// One pose set; `what` names it in messages ("poses", "later poses", ...).
Status validatePoses(const std::vector<Fragment>& fragments, const std::vector<Pose>& poses,
                     const std::string& what) {
  if (poses.size() != fragments.size()) {
    return Status::error("fracture render: " + std::to_string(poses.size()) + " " + what + " for " +
                         std::to_string(fragments.size()) + " fragments");
  }
  for (std::size_t i = 0; i < fragments.size(); ++i) {
    const Pose& p = poses[i];
    const Quat& q = p.rotation;
    const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!finite(p.translation) || !std::isfinite(norm) || norm < 1e-9) {
      return Status::error("fracture render: fragment " + std::to_string(fragments[i].id) +
                           " has " + what +
                           " that are not numbers; the simulation diverged, try a smaller "
                           "burst or spin");
    }
  }
  return Status::success();
}

Status validateFramePoses(const FractureScene& scene, const FramePoses& poses) {
  const auto& fragments = *scene.fragments;
  if (Status s = validatePoses(fragments, poses.poses, "poses"); !s) return s;
  if (!poses.motionEndPoses.empty()) {
    if (Status s = validatePoses(fragments, poses.motionEndPoses, "motion end poses"); !s) return s;
    if (!std::isfinite(poses.motionFrames) || poses.motionFrames == 0.0) {
      return Status::error("fracture render: the motion end poses are " +
                           numberText(poses.motionFrames) +
                           " frames on: give them a time other than the frame's own");
    }
  }
  if (poses.shutter.size() > 64) {
    return Status::error("fracture render: " + std::to_string(poses.shutter.size()) +
                         " motion blur samples: use at most 64");
  }
  for (std::size_t k = 0; k < poses.shutter.size(); ++k) {
    const std::string what = "poses in motion blur sample " + std::to_string(k + 1);
    if (Status s = validatePoses(fragments, poses.shutter[k], what); !s) return s;
  }
  return Status::success();
}

Quat normalized(const Quat& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

// Welded vertex ids of one fragment: equal body-space positions share an id (the mesh may
// repeat a vertex per face), so that faces meet along shared edges.
std::vector<int> weldVertices(const std::vector<Vec3>& v) {
  std::vector<int> order(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) order[i] = int(i);
  auto less = [&](int a, int b) {
    if (v[a].x != v[b].x) return v[a].x < v[b].x;
    if (v[a].y != v[b].y) return v[a].y < v[b].y;
    if (v[a].z != v[b].z) return v[a].z < v[b].z;
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> id(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    const bool same = k > 0 && v[i].x == v[order[k - 1]].x && v[i].y == v[order[k - 1]].y &&
                      v[i].z == v[order[k - 1]].z;
    id[i] = same ? id[order[k - 1]] : i;
  }
  return id;
}

Vec3 triangleNormal(const std::vector<Vec3>& v, const std::array<int, 3>& t) {
  return normalize(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]));
}

// Face group of each triangle of one fragment (indices local to the fragment): one front group,
// one back group, and one group per plane among the sides.
std::vector<int> groupTriangles(const Fragment& f, std::vector<int>& groupFirstTriangle) {
  std::vector<int> group(f.triangles.size());
  groupFirstTriangle.clear();
  std::vector<Vec3> normal(f.triangles.size());
  for (std::size_t t = 0; t < f.triangles.size(); ++t) {
    normal[t] = triangleNormal(f.vertices, f.triangles[t]);
    const FaceKind kind = f.faceKinds[t];
    int found = -1;
    for (std::size_t g = 0; g < groupFirstTriangle.size() && found < 0; ++g) {
      const int first = groupFirstTriangle[g];
      if (f.faceKinds[first] != kind) continue;
      if (kind != kFaceSide) {
        found = int(g);
        continue;
      }
      const Vec3 n = normal[first];
      const double offsetHere = dot(n, f.vertices[f.triangles[t][0]]);
      const double offsetFirst = dot(n, f.vertices[f.triangles[first][0]]);
      if (dot(n, normal[t]) > 1.0 - 1e-9 && std::fabs(offsetHere - offsetFirst) < 1e-9) {
        found = int(g);
      }
    }
    if (found < 0) {
      found = int(groupFirstTriangle.size());
      groupFirstTriangle.push_back(int(t));
    }
    group[t] = found;
  }
  return group;
}

// Side faces meeting at less than this angle are one smooth surface: no ink between them. A
// cell's corners turn by more; the many short edges of a traced curve (a bowl's rim, a ring)
// turn by less, and inked they would stripe the side like a barcode.
constexpr double kCreaseDegrees = 30.0;

// The welded edges (low, high) between two side triangles of different groups that meet at
// less than kCreaseDegrees, sorted.
std::vector<std::array<int, 2>> smoothSideEdges(const Fragment& f, const std::vector<int>& weld,
                                                const std::vector<int>& group) {
  std::vector<std::array<int, 3>> uses;  // (low vertex, high vertex, triangle)
  for (std::size_t t = 0; t < f.triangles.size(); ++t) {
    if (f.faceKinds[t] == kFaceFront) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = weld[f.triangles[t][k]], b = weld[f.triangles[t][(k + 1) % 3]];
      if (a != b) uses.push_back({std::min(a, b), std::max(a, b), int(t)});
    }
  }
  std::sort(uses.begin(), uses.end());
  const double minCos = std::cos(kCreaseDegrees * 3.14159265358979323846 / 180.0);
  std::vector<std::array<int, 2>> smooth;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j][0] == uses[i][0] && uses[j][1] == uses[i][1]) ++j;
    if (j - i == 2) {
      const int t0 = uses[i][2], t1 = uses[i + 1][2];
      if (f.faceKinds[t0] == kFaceSide && f.faceKinds[t1] == kFaceSide && group[t0] != group[t1] &&
          dot(triangleNormal(f.vertices, f.triangles[t0]),
              triangleNormal(f.vertices, f.triangles[t1])) >= minCos) {
        smooth.push_back({uses[i][0], uses[i][1]});
      }
    }
    i = j;
  }
  return smooth;
}

// Outline of each side and back group: the edges used by exactly one of its triangles, but for
// the smooth joints between sides.
void outlineEdges(const Fragment& f, const std::vector<int>& weld, const std::vector<int>& group,
                  int groupCount, int vertexBase, int groupBase, std::vector<FaceGroup>& groups,
                  std::vector<Edge>& edges) {
  const std::vector<std::array<int, 2>> smooth = smoothSideEdges(f, weld, group);
  std::vector<std::array<int, 3>> all;  // (group, low vertex, high vertex)
  for (std::size_t t = 0; t < f.triangles.size(); ++t) {
    if (f.faceKinds[t] == kFaceFront) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = weld[f.triangles[t][k]], b = weld[f.triangles[t][(k + 1) % 3]];
      if (a != b) all.push_back({group[t], std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(all.begin(), all.end());
  std::size_t i = 0;
  for (int g = 0; g < groupCount; ++g) {
    FaceGroup& fg = groups[groupBase + g];
    fg.edgeBegin = int(edges.size());
    for (; i < all.size() && all[i][0] == g;) {
      std::size_t j = i;
      while (j < all.size() && all[j] == all[i]) ++j;
      const std::array<int, 2> key{all[i][1], all[i][2]};
      if (j - i == 1 && !std::binary_search(smooth.begin(), smooth.end(), key)) {
        edges.push_back({vertexBase + all[i][1], vertexBase + all[i][2]});
      }
      i = j;
    }
    fg.edgeEnd = int(edges.size());
  }
}

using Mat3 = std::array<double, 9>;  // row major

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      m[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
    }
  }
  return m;
}

Mat3 rotationMatrix(const Quat& q) {
  const Vec3 x = rotate(q, {1, 0, 0}), y = rotate(q, {0, 1, 0}), z = rotate(q, {0, 0, 1});
  return {x.x, y.x, z.x, x.y, y.y, z.y, x.z, y.z, z.z};
}

// The homography from a canonical screen point to where the same point of a front face was at
// rest, on screen. With D(c) = M (u, v, 1) the camera ray, the face point is O + D t with
// t = k / (n.D), k = offset - n.O; at rest it is O + A + Rq D t, A = Rq (O - T) + T_rest - O.
// Scaled by (n.D) / k that is G D with G = Rq + A n^T / k; projecting is K (G M (u, v, 1)).
void restMapping(const Camera& cam, const FragmentState& f, FaceGroup& g) {
  const Vec3 o = cam.position;
  const double k = g.offset - dot(g.normal, o);
  if (!(std::fabs(k) > 1e-12)) return;  // the plane passes through the camera: seen edge-on
  const Vec3 a = rotate(f.toRest, o - f.translation) + f.restTranslation - o;
  Mat3 gm = rotationMatrix(f.toRest);
  const double an[3] = {a.x / k, a.y / k, a.z / k}, n[3] = {g.normal.x, g.normal.y, g.normal.z};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) gm[3 * r + c] += an[r] * n[c];
  }
  const Vec3 R = cam.right, U = cam.up, F = cam.forward;
  const double w2 = 0.5 * cam.frameWidth, h2 = 0.5 * cam.frameHeight, fl = cam.focal;
  const Vec3 c3 = F * fl - R * w2 - U * h2;
  const Mat3 m{R.x, U.x, c3.x, R.y, U.y, c3.y, R.z, U.z, c3.z};
  const Vec3 k0 = R * fl + F * w2, k1 = U * fl + F * h2;
  const Mat3 kk{k0.x, k0.y, k0.z, k1.x, k1.y, k1.z, F.x, F.y, F.z};
  const Mat3 h = mul(kk, mul(gm, m));
  std::copy(h.begin(), h.end(), g.toRest);
  g.mapped = true;
}

constexpr double kNearDepth = 1e-4;  // metres: closer than this counts as behind the camera

// A triangle whose plane passes through the camera (to 1e-6 radians) covers no pixel: the side
// faces of a fragment at rest lie along camera rays. Left out of the BVH, rounding in the float
// vertices cannot turn them into stray samples.
bool edgeOn(const Vec3& camera, const std::vector<Vec3>& v, const std::array<int, 3>& t) {
  const Vec3 n = cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]);
  const Vec3 toCamera = camera - v[t[0]];
  return std::fabs(dot(n, toCamera)) <= 1e-6 * length(n) * length(toCamera);
}

// The triangles of a scene as Embree takes them: the camera's BVH (faces seen edge-on left out)
// and the shadow BVH (every face).
struct Meshes {
  std::vector<float> xyz;
  std::vector<std::uint32_t> seen, all;
};

std::vector<Vec3> posedVertices(const Fragment& f, const Quat& q, const Vec3& translation) {
  std::vector<Vec3> posed;
  posed.reserve(f.vertices.size());
  for (const Vec3& v : f.vertices) posed.push_back(rotate(q, v) + translation);
  return posed;
}

void poseFragment(const Fragment& f, const Pose& pose, const Vec3& toLight, PosedScene& scene,
                  Meshes& meshes, std::vector<Vec3>& posed) {
  const Quat q = normalized(pose.rotation);
  FragmentState state;
  state.id = f.id;
  state.pieceId = f.pieceId;
  state.layer = f.layer;
  state.toRest = multiply(normalized(f.rest.rotation), conjugate(q));
  state.translation = pose.translation;
  state.restTranslation = f.rest.translation;

  const int vertexBase = int(scene.screen.size());
  posed = posedVertices(f, q, pose.translation);
  const std::vector<Vec3> rest = posedVertices(f, normalized(f.rest.rotation), f.rest.translation);
  Box2 xz, yBox;
  for (std::size_t i = 0; i < posed.size(); ++i) {
    const Vec3 w = posed[i];
    meshes.xyz.insert(meshes.xyz.end(), {float(w.x), float(w.y), float(w.z)});
    const bool front = scene.camera.depth(w) > kNearDepth;
    state.behindCamera = state.behindCamera || !front;
    const Vec2 s = front ? scene.camera.project(w) : Vec2{};
    if (front) state.screen.extend(s);
    scene.screen.push_back(s);
    scene.inFront.push_back(front ? 1 : 0);
    state.moved = state.moved || length(w - rest[i]) > render::kRestTolerance;
    xz.extend({w.x, w.z});
    yBox.extend({w.y, w.y});
  }
  if (!posed.empty()) {
    const Vec3 lo{xz.min.x, yBox.min.x, xz.min.y}, hi{xz.max.x, yBox.max.x, xz.max.y};
    state.centre = (lo + hi) * 0.5;
    state.radius = 0.5 * length(hi - lo);
  }

  std::vector<int> firstTriangle;
  const std::vector<int> group = groupTriangles(f, firstTriangle);
  const int groupBase = int(scene.groups.size());
  const int fragmentIndex = int(scene.fragments.size());
  for (int first : firstTriangle) {
    FaceGroup g;
    g.fragment = fragmentIndex;
    g.kind = f.faceKinds[first];
    g.normal = rotate(q, triangleNormal(f.vertices, f.triangles[first]));
    g.offset = dot(g.normal, rotate(q, f.vertices[f.triangles[first][0]]) + pose.translation);
    const double band = render::bandFactor(dot(g.normal, toLight), scene.settings.light);
    for (int c = 0; c < 3; ++c) g.tone[c] = float(f.sideColour[c] * band);
    g.light = float(band);
    if (g.kind == kFaceFront || scene.sideTexture[f.layer] != nullptr) {
      restMapping(scene.camera, state, g);
    }
    scene.groups.push_back(g);
  }
  outlineEdges(f, weldVertices(f.vertices), group, int(firstTriangle.size()), vertexBase, groupBase,
               scene.groups, scene.edges);
  for (std::size_t t = 0; t < f.triangles.size(); ++t) {
    for (int k : f.triangles[t]) meshes.all.push_back(std::uint32_t(vertexBase + k));
    scene.triangleFragment.push_back(fragmentIndex);
    if (edgeOn(scene.camera.position, posed, f.triangles[t])) continue;
    for (int k : f.triangles[t]) meshes.seen.push_back(std::uint32_t(vertexBase + k));
    scene.triangleGroup.push_back(groupBase + group[t]);
  }
  scene.fragments.push_back(state);
}

Status buildPosedScene(const FractureScene& input, const std::vector<Pose>& poses,
                       const RenderParams& settings, PosedScene& scene) {
  scene.camera = *input.camera;
  for (int l = 0; l < kLayerCount; ++l) {
    scene.texture[l] = validImage(input.texture[l]) ? input.texture[l] : nullptr;
    const Image* coverage = input.coverageTexture[l];
    scene.coverageTexture[l] = validImage(coverage) ? coverage : nullptr;
    scene.sideTexture[l] = validImage(input.sideTexture[l]) ? input.sideTexture[l] : nullptr;
  }
  scene.background = input.background;
  scene.paintedBackground = input.backgroundFade < 1.0f ? input.paintedBackground : nullptr;
  scene.backgroundFade = input.backgroundFade;
  scene.backgroundPatch = input.backgroundPatch;
  scene.paintedPatch = scene.paintedBackground != nullptr ? input.paintedPatch : nullptr;
  scene.settings = settings;

  const Vec3 toLight = render::towardLight(settings.light);
  const auto& fragments = *input.fragments;
  Meshes meshes;
  std::vector<std::vector<Vec3>> posed(fragments.size());
  for (std::size_t i = 0; i < fragments.size(); ++i) {
    poseFragment(fragments[i], poses[i], toLight, scene, meshes, posed[i]);
  }
  if (Status s = scene.bvh.build(meshes.xyz, meshes.seen, settings.isa); !s) return s;
  render::prepareShadows(posed, scene);
  if (!scene.shadow.enabled) {
    scene.triangleFragment.clear();
    return Status::success();
  }
  return scene.shadowBvh.build(meshes.xyz, meshes.all, settings.isa, &scene.triangleFragment);
}

std::vector<render::FragmentMotion> fragmentMotion(const std::vector<Pose>& poses,
                                                   const std::vector<Pose>& motionEnd) {
  std::vector<render::FragmentMotion> motion;
  for (std::size_t i = 0; i < motionEnd.size(); ++i) {
    const Quat now = normalized(poses[i].rotation), next = normalized(motionEnd[i].rotation);
    motion.push_back(
        {multiply(next, conjugate(now)), poses[i].translation, motionEnd[i].translation});
  }
  return motion;
}

}  // namespace

Status prepareFractureFrame(const FractureScene& scene, const FramePoses& poses,
                            const RenderParams& settings,
                            std::shared_ptr<const FractureFrame>& out) {
  if (Status s = validate(settings); !s) return s;
  if (Status s = validateScene(scene); !s) return s;
  if (Status s = validateFramePoses(scene, poses); !s) return s;
  auto frame = std::make_shared<FractureFrame>();
  if (Status s = buildPosedScene(scene, poses.poses, settings, frame->atFrameTime); !s) return s;
  for (const std::vector<Pose>& set : poses.shutter) {
    frame->shutter.push_back(std::make_unique<PosedScene>());
    if (Status s = buildPosedScene(scene, set, settings, *frame->shutter.back()); !s) return s;
  }
  frame->motion = fragmentMotion(poses.poses, poses.motionEndPoses);
  frame->motionFrames = poses.motionFrames;
  out = std::move(frame);
  return Status::success();
}

Status prepareFractureFrame(const FractureScene& scene, const std::vector<Pose>& poses,
                            const RenderParams& settings,
                            std::shared_ptr<const FractureFrame>& out) {
  FramePoses framePoses;
  framePoses.poses = poses;
  return prepareFractureFrame(scene, framePoses, settings, out);
}

std::vector<Pose> restPoses(const std::vector<Fragment>& fragments) {
  std::vector<Pose> poses;
  poses.reserve(fragments.size());
  for (const Fragment& f : fragments) poses.push_back(f.rest);
  return poses;
}

}  // namespace crackfx
