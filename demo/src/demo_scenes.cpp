#include "demo_scenes.h"

#include <charconv>
#include <cmath>
#include <cstdint>

#include "scene_kit.h"

namespace crackfx::demo {

const Style& style() {
  static const Style s;
  return s;
}

std::string formatNumber(double value, int decimals) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed, decimals);
  return std::string(buffer, result.ptr);
}

double hash01(int i) {
  std::uint32_t x = std::uint32_t(i) * 0x9E3779B9u;
  x ^= x >> 16;
  x *= 0x85EBCA6Bu;
  x ^= x >> 13;
  x *= 0xC2B2AE35u;
  x ^= x >> 16;
  return x / 4294967296.0;
}

Span spanOf(double from, double to, double spacing) {
  return {int(std::floor(from / spacing)) - 1, int(std::ceil(to / spacing)) + 1};
}

void Sketch::inked(const Shape& shape, Rgb colour, double lineWidth) {
  fill(grow(shape, 0.5 * lineWidth), style().ink);
  fill(grow(shape, -0.5 * lineWidth), colour);
}

void Sketch::tone(const Shape& part, const Shape& region, Rgb colour, double lineWidth) {
  fill(intersect(region, grow(part, -0.5 * lineWidth)), colour);
}

void Sketch::paintedShadow(const Shape& shape, Rgb tint, double softnessPx) {
  cover(frame, scene.shadowMatte, shape, softnessPx);
  darken(scene.plate, scene.shadowMatte, tint);
}

void Sketch::param(const std::string& name, double value, int decimals) {
  param(name, formatNumber(value, decimals));
}

void Sketch::pointParam(const std::string& name, V2 scenePoint) {
  const V2 p = frame.toPixel(scenePoint);
  param(name, formatNumber(p.x, 1) + "," + formatNumber(p.y, 1));
}

void Sketch::rowParam(const std::string& name, double sceneY) {
  // The plugin's handle is a 2D point of which only the height counts: put it mid-frame.
  pointParam(name, {0.5 * (frame.sceneLeft() + frame.sceneRight()), sceneY});
}

void Sketch::impact(int n, V2 scenePoint, double startSeconds) {
  const std::string key = "impact" + std::to_string(n);
  param(key, "true");
  pointParam(key + "Position", scenePoint);
  param(key + "Start", startSeconds, 2);
}

void Sketch::cameraParams(double horizonY, double floorY, double fieldOfViewDegrees,
                          double objectHeightMetres) {
  // Drawn through this camera: its horizon is the one the plate was drawn with.
  param("horizonFromPlate", "false");
  rowParam("horizon", horizonY);
  param("floorFromMattes", "true");
  rowParam("floor", floorY);
  param("fieldOfView", fieldOfViewDegrees, 1);
  param("objectHeight", objectHeightMetres, 2);
}

void Sketch::crackParams(double speed, double initialLength) {
  const Style& st = style();
  param("crackInitialLength", pixelsAt1080(initialLength), 1);
  param("crackSpeed", pixelsAt1080(speed), 1);
  // New cracks start at 40% of the outline's weight and in half a second grow a little past
  // it: cartoon-bold by the time the pieces let go.
  param("crackWidth", pixelsAt1080(0.4 * st.inkWidth), 2);
  param("crackWidening", pixelsAt1080(1.5 * st.inkWidth), 2);
  param("crackMaxWidth", pixelsAt1080(1.15 * st.inkWidth), 2);
  param("zigAmplitude", pixelsAt1080(0.0025), 2);
  param("zigWavelength", pixelsAt1080(0.022), 2);
  param("tipTaper", pixelsAt1080(0.025), 2);
  // The pieces' ink outline: one pixel of the 540-line frame the scenes were drawn for.
  param("pieceOutlineWidth", pixelsAt1080(1.0 / 540), 2);
  param("inkColour", formatNumber(st.ink.r, 4) + "," + formatNumber(st.ink.g, 4) + "," +
                         formatNumber(st.ink.b, 4));
}

void Sketch::backAfterDelay(double seconds) {
  param("backStart", "Delay");
  param("backDelay", seconds, 2);
}

void Sketch::centralFalloff(const char* layerName, double falloff) {
  param(std::string(layerName) + "Distribution", "Central");
  param(std::string(layerName) + "Falloff", pixelsAt1080(falloff), 1);
}

void Sketch::physicsParams(const Physics& p) {
  param("burst", p.burst, 2);
  param("spin", p.spin, 2);
  param("friction", p.friction, 2);
  param("restitution", p.restitution, 2);
  param("linearDamping", p.linearDamping, 2);
  param("angularDamping", p.angularDamping, 2);
  param("restSpin", p.restSpin, 2);
}

void floorAndWall(Sketch& s, double horizonY, Rgb floor, Rgb wall) {
  s.fill(above(horizonY), wall);
  s.fill(below(horizonY), floor);
  s.line(below(horizonY), style().thinWidth);
}

std::string DemoScene::param(const std::string& key) const {
  for (const DemoParam& p : params) {
    if (p.name == key) return p.value;
  }
  return {};
}

std::vector<std::string> demoSceneNames() {
  return {"bowl", "house", "statue"};
}

namespace {

constexpr int kMinSize = 16;
constexpr int kMaxSize = 16384;

// Clears an image to zero at the given size, reusing its storage when it is large enough.
void reset(DemoImage& image, int width, int height, int channels) {
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.assign(std::size_t(width) * std::size_t(height) * channels, 0.0f);
}

// Everything a scene sets, back to its starting state; the images keep their storage, so a
// DemoScene used again draws without fresh memory (whose first touch is page faults).
void reset(DemoScene& scene, const std::string& name, int width, int height) {
  scene.name = name;
  scene.description.clear();
  reset(scene.plate, width, height, 4);
  reset(scene.frontMatte, width, height, 1);
  reset(scene.backMatte, width, height, 1);
  reset(scene.shadowMatte, width, height, 1);
  reset(scene.background, 0, 0, 4);
  scene.params.clear();
  scene.keyFrames.clear();
  scene.firstFrame = 0;
  scene.lastFrame = 108;
  scene.framesPerSecond = 24.0;
}

}  // namespace

bool makeDemoScene(const std::string& name, int width, int height, DemoScene& out,
                   std::string& error) {
  void (*draw)(Sketch&) = nullptr;
  if (name == "bowl") draw = drawBowl;
  if (name == "house") draw = drawHouse;
  if (name == "statue") draw = drawStatue;
  if (!draw) {
    error = "Unknown demo scene '" + name + "': choose bowl, house or statue.";
    return false;
  }
  if (width < kMinSize || height < kMinSize || width > kMaxSize || height > kMaxSize) {
    error = "Demo size " + std::to_string(width) + "x" + std::to_string(height) +
            " is out of range: give a width and height from 16 to 16384 pixels.";
    return false;
  }
  reset(out, name, width, height);
  Sketch sketch(Frame::of(width, height), out);
  draw(sketch);
  error.clear();
  return true;
}

}  // namespace crackfx::demo
