// What the three demo scenes share: the house style (ink, light, line weights), inked painting,
// and the bookkeeping of a scene (mattes, tuned parameters). Private to host/src/demo.
#pragma once

#include <string>

#include "demo_scenes.h"
#include "draw2d.h"

namespace crackfx::demo {

// The house style, in scene units (the picture is 1 high).
struct Style {
  Rgb ink = srgb(0x1f1a1c);
  double inkWidth = 0.0065;   // outer outlines: the silhouette and the parts
  double thinWidth = 0.0038;  // interior details: seams, patterns, faces
  V2 toLight{-0.6, 0.8};      // unit vector towards the light: upper left
};
const Style& style();

// A scene being drawn: the frame, the images of the DemoScene, and the shapes that make it.
struct Sketch {
  Frame frame;
  DemoScene& scene;

  Sketch(const Frame& f, DemoScene& s) : frame(f), scene(s) {}

  void fill(const Shape& shape, Rgb colour) { paint(frame, scene.plate, shape, colour); }
  // A part drawn the cartoon way: ink around the edge (the shape's edge is the middle of the
  // line), then the flat fill inside the line.
  void inked(const Shape& shape, Rgb colour, double lineWidth);
  void inked(const Shape& shape, Rgb colour) { inked(shape, colour, style().inkWidth); }
  // A flat tone inside a part, kept clear of the part's own outline.
  void tone(const Shape& part, const Shape& region, Rgb colour, double lineWidth);
  void line(const Shape& shape, double width) { fill(outline(shape, width), style().ink); }
  void stroke(V2 a, V2 b, double width, Rgb colour) { fill(capsule(a, b, 0.5 * width), colour); }

  // Finishing: the clean background is taken before the shadow and the object are drawn.
  void keepBackground() { scene.background = scene.plate; }
  void paintedShadow(const Shape& shape, Rgb tint, double softnessPx);
  // Mattes: `shape` reaches out to the outer edge of the ink, so the ink belongs to the object.
  void frontHalf(const Shape& shape) { cover(frame, scene.frontMatte, shape); }
  void backHalf(const Shape& shape) { cover(frame, scene.backMatte, shape); }

  // Parameter bookkeeping.
  void param(const std::string& name, const std::string& value) {
    scene.params.push_back({name, value});
  }
  void param(const std::string& name, double value, int decimals = 3);
  void pointParam(const std::string& name, V2 scenePoint);  // as canonical pixels "x,y"
  void rowParam(const std::string& name, double sceneY);    // "x,y": a row, mid-frame
  // An enabled impact: "impactN", "impactNPosition", "impactNStart".
  void impact(int n, V2 scenePoint, double startSeconds);
  // The camera handles: horizon, floor line (the bottom of the mattes), field of view.
  void cameraParams(double horizonY, double floorY, double fieldOfViewDegrees,
                    double objectHeightMetres);
  // Crack look matched to the drawing's ink and size; crack growth in scene units per second.
  void crackParams(double speed, double initialLength);
  // The back half starts cracking `seconds` after each impact (while the front still cracks),
  // so a short shot still shows the front half first.
  void backAfterDelay(double seconds);
  // Central distribution: pieces twice as sparse `falloff` scene units from the impacts.
  void centralFalloff(const char* layerName, double falloff);
  // How the pieces let go, fall and settle, in the plugin's units (burst and spin relative to
  // the object's size; friction, restitution; damping and rest thresholds per second).
  struct Physics {
    double burst, spin, friction, restitution, linearDamping, angularDamping, restSpin;
  };
  void physicsParams(const Physics& physics);
  double pixels(double sceneLength) const { return sceneLength * frame.unit; }
  // A length parameter's value: the plug-in takes lengths in pixels at 1080 lines.
  double pixelsAt1080(double sceneLength) const {
    return pixels(sceneLength) * 1080.0 / frame.height;
  }
};

// Backgrounds: a floor under the horizon, a wall or sky above, with the horizon inked.
void floorAndWall(Sketch& s, double horizonY, Rgb floor, Rgb wall);

std::string formatNumber(double value, int decimals);

// A deterministic value in [0, 1) for an integer (scenery variation without a random generator).
double hash01(int i);

// Integers i with i * spacing covering [from, to], one more on each side.
struct Span {
  int first, last;
};
Span spanOf(double from, double to, double spacing);

// The three scenes (scene_bowl.cpp, scene_house.cpp, scene_statue.cpp).
void drawBowl(Sketch& s);
void drawHouse(Sketch& s);
void drawStatue(Sketch& s);

}  // namespace crackfx::demo
