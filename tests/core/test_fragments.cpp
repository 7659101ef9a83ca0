#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "crackfx/fragments.h"
#include "crackfx/layers.h"
#include "fragments/triangulate.h"
#include "sim_fixtures.h"

namespace crackfx {
namespace {

using fixtures::makeCell;

double triangleArea(Vec2 a, Vec2 b, Vec2 c) {
  return 0.5 * cross(b - a, c - a);
}

std::vector<Vec2> concatRings(const Polygon& p) {
  std::vector<Vec2> v(p.outer);
  for (const Ring& h : p.holes) v.insert(v.end(), h.begin(), h.end());
  return v;
}

double triangulatedArea(const Polygon& p) {
  std::vector<std::array<int, 3>> tris;
  triangulatePolygon(p, tris);
  const std::vector<Vec2> v = concatRings(p);
  double a = 0;
  for (const auto& t : tris) a += triangleArea(v[t[0]], v[t[1]], v[t[2]]);
  return a;
}

// Every directed edge appears once and its reverse once: closed, consistently oriented.
bool closedAndOriented(const Fragment& f) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : f.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, count] : edges) {
    if (count != 1) return false;
    const auto reverse = edges.find({e.second, e.first});
    if (reverse == edges.end() || reverse->second != 1) return false;
  }
  return true;
}

double signedVolume(const Fragment& f, Vec3* centre = nullptr) {
  double v = 0;
  Vec3 c;
  for (const auto& t : f.triangles) {
    const Vec3 a = f.vertices[t[0]], b = f.vertices[t[1]], d = f.vertices[t[2]];
    const double w = dot(a, cross(b, d)) / 6.0;
    v += w;
    c = c + (a + b + d) * (w / 4.0);
  }
  if (centre) *centre = c * (1.0 / v);
  return v;
}

struct Scene {
  std::vector<Cell> cells;
  Camera camera;
  std::vector<Fragment> fragments;
};

Scene build(std::vector<Cell> cells, double objectHeight = 0.3,
            FragmentParams params = defaultFragmentParams()) {
  Scene s;
  s.cells = std::move(cells);
  s.camera = fixtures::frameCamera(fixtures::cellBounds(s.cells), objectHeight);
  const Image* textures[2] = {nullptr, nullptr};
  const Status st = buildFragments(s.cells, s.camera, params, textures, 1.0, s.fragments);
  EXPECT_TRUE(st.ok()) << st.message();
  return s;
}

std::vector<Cell> mixedCells() {
  std::vector<Cell> cells = fixtures::voronoiCells(700, 150, 500, 400, 8, 6, kFrontLayer, 0, 7);
  const int n = int(cells.size());
  cells.push_back(makeCell(n, kFrontLayer, fixtures::hexagon({1300, 300}, 40)));
  // A concave L and a square with a square hole.
  cells.push_back(
      makeCell(n + 1, kFrontLayer,
               {{600, 150}, {680, 150}, {680, 180}, {630, 180}, {630, 260}, {600, 260}}));
  cells.push_back(makeCell(n + 2, kFrontLayer, {{1300, 400}, {1400, 400}, {1400, 500}, {1300, 500}},
                           {{{1330, 430}, {1330, 470}, {1370, 470}, {1370, 430}}}));
  return cells;
}

TEST(Triangulate, ConcaveAndHoledPolygonsCoverTheirArea) {
  Polygon star;
  for (int k = 0; k < 14; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / 14, r = k % 2 ? 40 : 100;
    star.outer.push_back({r * std::cos(a), r * std::sin(a)});
  }
  EXPECT_NEAR(triangulatedArea(star), area(star), 1e-9 * area(star));

  Polygon holes;
  holes.outer = {{0, 0}, {100, 0}, {100, 60}, {0, 60}};
  holes.holes = {{{10, 10}, {10, 50}, {30, 50}, {30, 10}},
                 {{40, 20}, {40, 40}, {60, 40}, {60, 20}},
                 {{70, 10}, {70, 30}, {90, 30}, {90, 10}},
                 {{70, 35}, {70, 50}, {90, 50}, {90, 35}}};
  EXPECT_NEAR(triangulatedArea(holes), area(holes), 1e-9 * area(holes));

  Polygon comb;  // many reflex vertices
  comb.outer = {{0, 0}, {100, 0}, {100, 50}};
  for (int k = 9; k >= 0; --k) {
    comb.outer.push_back({10.0 * k + 7, 10});
    comb.outer.push_back({10.0 * k + 3, 50});
  }
  comb.outer.push_back({0, 50});
  std::vector<std::array<int, 3>> tris;
  EXPECT_TRUE(triangulatePolygon(comb, tris));
  EXPECT_EQ(tris.size(), comb.outer.size() - 2);
  EXPECT_NEAR(triangulatedArea(comb), area(comb), 1e-9 * area(comb));
}

TEST(Triangulate, CleaningDropsDuplicatesAndSpikesAndOrients) {
  Polygon p;
  p.outer = {{0, 0}, {0, 10}, {0, 10}, {10, 10}, {10, 0}, {15, 0}, {10, 0}, {0, 0}};  // clockwise
  const Polygon c = cleanPolygon(p);
  ASSERT_EQ(c.outer.size(), 4u);
  EXPECT_GT(signedArea(c.outer), 0);
  EXPECT_DOUBLE_EQ(area(c), 100);
  Polygon flat;
  flat.outer = {{0, 0}, {5, 0}, {10, 0}};
  EXPECT_TRUE(cleanPolygon(flat).outer.empty());
}

TEST(Fragments, FrontFaceAreasSumToTheCellAreas) {
  const Scene s = build(mixedCells());
  ASSERT_EQ(s.fragments.size(), s.cells.size());
  double cells = 0, faces = 0;
  for (std::size_t i = 0; i < s.fragments.size(); ++i) {
    const Fragment& f = s.fragments[i];
    double a = 0;
    for (std::size_t t = 0; t < f.triangles.size(); ++t) {
      if (f.faceKinds[t] != kFaceFront) continue;
      const auto& tri = f.triangles[t];
      a += triangleArea(s.camera.project(transform(f.rest, f.vertices[tri[0]])),
                        s.camera.project(transform(f.rest, f.vertices[tri[1]])),
                        s.camera.project(transform(f.rest, f.vertices[tri[2]])));
    }
    EXPECT_NEAR(a, s.cells[i].area, 1e-6 * s.cells[i].area) << "cell " << i;
    cells += s.cells[i].area;
    faces += a;
  }
  EXPECT_NEAR(faces, cells, 1e-8 * cells);
}

TEST(Fragments, AtRestEveryVertexProjectsOntoItsCellOutline) {
  const Scene s = build(mixedCells(), 2.0);
  for (std::size_t i = 0; i < s.fragments.size(); ++i) {
    const Fragment& f = s.fragments[i];
    const std::vector<Vec2> ring = concatRings(s.cells[i].shape);
    const std::size_t n = ring.size();
    ASSERT_EQ(f.vertices.size(), 2 * n);
    for (std::size_t k = 0; k < 2 * n; ++k) {
      const Vec2 p = s.camera.project(transform(f.rest, f.vertices[k]));
      ASSERT_NEAR(p.x, ring[k % n].x, 1e-6) << "cell " << i << " vertex " << k;
      ASSERT_NEAR(p.y, ring[k % n].y, 1e-6) << "cell " << i << " vertex " << k;
    }
  }
}

TEST(Fragments, MeshesAreClosedOutwardAndCentredOnTheirMass) {
  const Scene s = build(mixedCells());
  for (const Fragment& f : s.fragments) {
    EXPECT_TRUE(closedAndOriented(f)) << "fragment " << f.id;
    Vec3 centre;
    const double v = signedVolume(f, &centre);
    EXPECT_GT(v, 0);
    EXPECT_NEAR(v, f.volume, 1e-9 * f.volume);
    EXPECT_NEAR(length(centre), 0, 1e-9);
    EXPECT_EQ(f.faceKinds.size(), f.triangles.size());
    EXPECT_EQ(f.rest.rotation.w, 1.0);
  }
}

TEST(Fragments, ThicknessFollowsTheObjectTypeAndLowestBackEdgeStandsOnTheGround) {
  for (ObjectType type : {ObjectType::Hollow, ObjectType::Solid}) {
    FragmentParams p = defaultFragmentParams();
    p.type = type;
    const Scene s = build(fixtures::squareCells(800, 200, 6, 5, 50, kFrontLayer, 0), 0.3, p);
    const double d = 0.05 * 0.3 * (type == ObjectType::Solid ? 1.5 : 1.0);
    double minY = 1e300;
    for (const Fragment& f : s.fragments) {
      EXPECT_NEAR(f.thickness, d, 1e-15);
      const std::size_t n = f.vertices.size() / 2;
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3 front = transform(f.rest, f.vertices[k]);
        const Vec3 back = transform(f.rest, f.vertices[k + n]);
        EXPECT_NEAR(front.z, -f.planeDepth, 1e-12);
        EXPECT_NEAR(front.z - back.z, d, 1e-12);
        minY = std::min({minY, front.y, back.y});
      }
    }
    EXPECT_NEAR(minY, 0.0, 1e-12);
    // The front plane is where the floor row meets the ground, moved forward by the thickness.
    EXPECT_NEAR(s.fragments[0].planeDepth, s.camera.floorDepth - d, 1e-12);
  }
}

// Several objects on one floor (islands of the mattes): each stands on the ground where its own
// lowest row meets it, the lowest where the floor row does; the others farther away, so that at
// rest they still project onto their cells and their pieces land at their own feet.
TEST(Fragments, EachIslandStandsOnTheGroundAtItsOwnLowestRow) {
  std::vector<Cell> cells = fixtures::squareCells(400, 200, 3, 3, 50, kFrontLayer, 0);
  std::vector<Cell> higher = fixtures::squareCells(1200, 330, 3, 3, 50, kFrontLayer, 9);
  for (Cell& c : higher) c.island = 1;
  cells.insert(cells.end(), higher.begin(), higher.end());
  std::vector<Cell> back = fixtures::squareCells(1210, 340, 2, 2, 50, kBackLayer, 18);
  for (Cell& c : back) c.island = 0;
  cells.insert(cells.end(), back.begin(), back.end());
  const Scene s = build(cells);
  ASSERT_EQ(s.fragments.size(), cells.size());
  double lowest[2] = {1e300, 1e300}, frontDepth[2] = {0, 0};
  for (const Fragment& f : s.fragments) {
    if (f.layer != kFrontLayer) continue;
    const int island = s.cells[std::size_t(f.id)].island;
    frontDepth[island] = f.planeDepth;
    for (const Vec3& v : f.vertices) {
      lowest[island] = std::min(lowest[island], transform(f.rest, v).y);
    }
  }
  EXPECT_NEAR(lowest[0], 0.0, 1e-12);
  EXPECT_NEAR(lowest[1], 0.0, 1e-12);  // it would hang in the air on the lowest island's plane
  EXPECT_GT(frontDepth[1], frontDepth[0] * 1.1);
  const double d = s.fragments.front().thickness;
  for (const Fragment& f : s.fragments) {
    if (f.layer != kBackLayer) continue;
    EXPECT_GE(f.planeDepth, frontDepth[1] + d);  // behind its front
  }
}

// An island above another across part of its width stands on it (a figure on its pedestal, a
// lid on a pot): one plane for both, as for one island.
TEST(Fragments, AnIslandOnAnotherStandsOnItsPlane) {
  std::vector<Cell> cells = fixtures::squareCells(800, 200, 4, 2, 50, kFrontLayer, 0);
  std::vector<Cell> figure = fixtures::squareCells(850, 320, 2, 3, 50, kFrontLayer, 8);
  for (Cell& c : figure) c.island = 1;
  cells.insert(cells.end(), figure.begin(), figure.end());
  const Scene s = build(cells);
  ASSERT_EQ(s.fragments.size(), cells.size());
  for (const Fragment& f : s.fragments) {
    EXPECT_NEAR(f.planeDepth, s.fragments.front().planeDepth, 1e-12) << f.id;
  }
}

TEST(Fragments, BackHalfLiesBehindTheFrontHalfAndAboveTheGround) {
  std::vector<Cell> cells = fixtures::squareCells(800, 200, 4, 4, 50, kFrontLayer, 0);
  const std::vector<Cell> back = fixtures::squareCells(820, 300, 3, 3, 50, kBackLayer, 16);
  cells.insert(cells.end(), back.begin(), back.end());
  const Scene s = build(cells);
  const Fragment& f0 = s.fragments.front();
  const Fragment& b0 = s.fragments.back();
  const double width = 200 * s.camera.metresPerPixelAtObject;
  EXPECT_EQ(b0.layer, kBackLayer);
  EXPECT_NEAR(b0.planeDepth, s.camera.floorDepth + 0.5 * width, 1e-12);
  EXPECT_GE(b0.planeDepth, f0.planeDepth + f0.thickness);

  // A back half reaching down to the floor row is pulled forward so it does not start under the
  // ground, but never into the front slab.
  std::vector<Cell> low = fixtures::squareCells(800, 200, 4, 4, 50, kFrontLayer, 0);
  const std::vector<Cell> lowBack = fixtures::squareCells(820, 205, 3, 3, 50, kBackLayer, 16);
  low.insert(low.end(), lowBack.begin(), lowBack.end());
  const Scene t = build(low);
  const Fragment& tb = t.fragments.back();
  EXPECT_LT(tb.planeDepth, t.camera.floorDepth + 0.5 * width);
  EXPECT_GE(tb.planeDepth, t.fragments.front().planeDepth + t.fragments.front().thickness);
  for (const Fragment& f : t.fragments) {
    for (const Vec3& v : f.vertices) EXPECT_GE(transform(f.rest, v).y, -1e-12);
  }
}

TEST(Fragments, SideColourIsADarkerToneOfTheCellsOwnColour) {
  std::vector<Cell> cells = fixtures::squareCells(800, 200, 2, 1, 50, kFrontLayer, 0);
  const Camera camera = fixtures::frameCamera(fixtures::cellBounds(cells), 1.0);
  const double scale = 0.5;
  Image texture(960, 540, 4, 0.0f);
  for (int y = 0; y < 540; ++y) {
    for (int x = 0; x < 960; ++x) {
      float* px = texture.at(x, y);
      const bool left = x < 425;  // canonical x < 850: the first square
      const float a = 0.5f;       // premultiplied at half coverage
      px[0] = (left ? 0.8f : 0.1f) * a;
      px[1] = (left ? 0.4f : 0.2f) * a;
      px[2] = (left ? 0.2f : 0.9f) * a;
      px[3] = a;
    }
  }
  const Image* textures[2] = {&texture, nullptr};
  std::vector<Fragment> out;
  ASSERT_TRUE(buildFragments(cells, camera, defaultFragmentParams(), textures, scale, out).ok());
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].sideColour[0], 0.6f * 0.8f, 1e-6);
  EXPECT_NEAR(out[0].sideColour[2], 0.6f * 0.2f, 1e-6);
  EXPECT_NEAR(out[1].sideColour[2], 0.6f * 0.9f, 1e-6);
  // No texture: a neutral tone, still darker than mid grey.
  const Image* none[2] = {nullptr, nullptr};
  ASSERT_TRUE(buildFragments(cells, camera, defaultFragmentParams(), none, scale, out).ok());
  EXPECT_GT(out[0].sideColour[0], 0.0f);
  EXPECT_LT(out[0].sideColour[0], 0.18f);
}

// Sides assigned by the artist: each half's pieces take their half's colour as it is (the light
// bands shade it later), the other half keeps its automatic tone.
TEST(Fragments, SideColourOfAHalfIsTheArtistsWhenAssigned) {
  std::vector<Cell> cells = fixtures::squareCells(800, 200, 2, 1, 50, kFrontLayer, 0);
  std::vector<Cell> back = fixtures::squareCells(800, 300, 2, 1, 50, kBackLayer, 2);
  cells.insert(cells.end(), back.begin(), back.end());
  const Camera camera = fixtures::frameCamera(fixtures::cellBounds(cells), 1.0);
  Image texture(1920, 1080, 4, 1.0f);
  for (std::size_t i = 0; i < texture.pixels.size(); ++i) {
    if (i % 4 != 3) texture.pixels[i] = 0.5f;  // opaque mid grey
  }
  const Image* textures[2] = {&texture, &texture};
  FragmentParams p = defaultFragmentParams();
  const float terracotta[3] = {0.5f, 0.2f, 0.1f};
  p.sides[kBackLayer].tone = SideTone::Colour;
  std::copy(terracotta, terracotta + 3, p.sides[kBackLayer].colour);
  std::vector<Fragment> out;
  ASSERT_TRUE(buildFragments(cells, camera, p, textures, 1.0, out).ok());
  ASSERT_EQ(out.size(), 4u);
  for (const Fragment& f : out) {
    for (int k = 0; k < 3; ++k) {
      const float expected = f.layer == kBackLayer ? terracotta[k] : 0.6f * 0.5f;
      EXPECT_EQ(f.sideColour[k], expected) << "fragment " << f.id;
    }
  }
  p.sides[kFrontLayer].colour[1] = -0.1f;
  const Status s = validate(p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("Front Side Colour"), std::string::npos) << s.message();
}

// A hand-drawn cell: an orange fill, a black ink border (of `border` px around a 100 px square)
// and a white highlight stripe 10 px wide: the side colour is the fill's, darkened, whatever
// share of the cell the ink and the highlight take (the mean would be a greyish brown).
TEST(Fragments, SideColourIsTheFillColourNotPulledToGreyByInkOrHighlights) {
  const std::vector<Cell> cells = fixtures::squareCells(800, 200, 1, 1, 100, kFrontLayer, 0);
  const Camera camera = fixtures::frameCamera(fixtures::cellBounds(cells), 1.0);
  const float fill[3] = {0.8f, 0.3f, 0.1f};
  for (int border : {6, 25}) {  // ink: 23% and 75% of the cell
    Image texture(1920, 1080, 4, 0.0f);
    for (int y = 200; y < 300; ++y) {
      for (int x = 800; x < 900; ++x) {
        float* px = texture.at(x, y);
        const bool ink = std::min({x - 800, 899 - x, y - 200, 299 - y}) < border;
        const bool highlight = !ink && x >= 800 + border && x < 810 + border;
        for (int k = 0; k < 3; ++k) px[k] = ink ? 0.01f : highlight ? 1.0f : fill[k];
        px[3] = 1.0f;
      }
    }
    const Image* textures[2] = {&texture, nullptr};
    std::vector<Fragment> out;
    ASSERT_TRUE(buildFragments(cells, camera, defaultFragmentParams(), textures, 1.0, out).ok());
    ASSERT_EQ(out.size(), 1u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(out[0].sideColour[k], 0.6f * fill[k], 1e-6) << "border " << border << " px";
    }
  }
}

TEST(Fragments, BadInputGivesAClearMessage) {
  const std::vector<Cell> cells = fixtures::squareCells(800, 200, 2, 2, 50, kFrontLayer, 0);
  const Camera camera = fixtures::frameCamera(fixtures::cellBounds(cells), 1.0);
  const Image* none[2] = {nullptr, nullptr};
  std::vector<Fragment> out;
  for (double t : {0.0, -0.1, std::nan(""), 2.0}) {
    FragmentParams p = defaultFragmentParams();
    p.thickness = t;
    const Status s = buildFragments(cells, camera, p, none, 1.0, out);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find("Thickness"), std::string::npos);
  }
  std::vector<Cell> nan = cells;
  nan[1].shape.outer[2].x = std::nan("");
  EXPECT_FALSE(buildFragments(nan, camera, defaultFragmentParams(), none, 1.0, out).ok());
  EXPECT_FALSE(buildFragments(cells, Camera{}, defaultFragmentParams(), none, 1.0, out).ok());
  const std::vector<Cell> many(kMaxFragments + 1, cells[0]);
  const Status s = buildFragments(many, camera, defaultFragmentParams(), none, 1.0, out);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("break into " + std::to_string(kMaxFragments + 1) + " fragments"),
            std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("more than the " + std::to_string(kMaxFragments)), std::string::npos);
  EXPECT_NE(s.message().find("lower Front Cell Count or Back Cell Count"), std::string::npos);
  // A cell with no area is skipped, the others kept.
  std::vector<Cell> flat = cells;
  flat[0].shape.outer = {{800, 200}, {850, 200}, {900, 200}};
  ASSERT_TRUE(buildFragments(flat, camera, defaultFragmentParams(), none, 1.0, out).ok());
  EXPECT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].id, 1);
}

}  // namespace
}  // namespace crackfx
