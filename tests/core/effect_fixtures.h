// The bowl of crack_scenes.h through the effect's one entry point, optionally with a painted
// shadow: the intact object's own computed shadow under a known light, painted into the plate
// and given as the ShadowMatte.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "crack_scenes.h"
#include "crackfx/effect.h"
#include "scene/scene.h"

namespace crackfx::test {

constexpr int kBowlWidth = 200, kBowlHeight = 160;

struct Bowl {
  Plates plates = bowlPlates();
  Image painted;      // the plate with its painted shadow; empty: none
  Image shadowMatte;  // empty: none
  EffectParams params = defaultEffectParams(kBowlWidth, kBowlHeight);
  double frameDuration = 1.0 / 24;
  std::shared_ptr<SimulationStore> store;  // where the simulation is kept; null: memory only

  EffectInputs inputs() const {
    EffectInputs in = plates.inputs();
    if (!painted.empty()) in.source = &painted;
    if (!shadowMatte.empty()) in.shadowMatte = &shadowMatte;
    return in;
  }
  const Image& plate() const { return painted.empty() ? plates.plate : painted; }

  FrameRequest request(double t, PixelRect window = {0, 0, kBowlWidth, kBowlHeight},
                       int threads = 1) const {
    FrameRequest r;
    r.time = t;
    r.window = window;
    r.threads = threads;
    r.frameDuration = frameDuration;
    r.simulationStore = store;
    return r;
  }

  // One output of the frame at t (the parameters' other settings as they are).
  Image render(double t, OutputPass output, Diagnostics* diagnostics = nullptr) const {
    EffectParams p = params;
    p.output = output;
    Image out(kBowlWidth, kBowlHeight, 4, -1.0f);
    const Status s = renderFrame(inputs(), p, request(t), ImageView::of(out), diagnostics);
    EXPECT_TRUE(s.ok()) << s.message();
    return out;
  }

  // Every output of the frame at t from one call.
  std::vector<Image> renderAll(double t, PixelRect window = {0, 0, kBowlWidth, kBowlHeight},
                               int threads = 1) const {
    std::vector<Image> images(kOutputPassCount, Image(kBowlWidth, kBowlHeight, 4, -1.0f));
    FrameOutputs outputs;
    for (int i = 0; i < kOutputPassCount; ++i) outputs.pass[i] = ImageView::of(images[i]);
    const Status s =
        renderFrameOutputs(inputs(), params, request(t, window, threads), outputs, nullptr);
    EXPECT_TRUE(s.ok()) << s.message();
    return images;
  }

  std::shared_ptr<const scene::Scene> scene() const {
    std::shared_ptr<const scene::Scene> sc;
    EXPECT_TRUE(scene::acquireScene(inputs(), params, 1, sc).ok());
    return sc;
  }
  scene::Cracks cracks() const {
    scene::Cracks c;
    EXPECT_TRUE(scene::computeCracks(*scene(), params, c, nullptr).ok());
    return c;
  }
  // The first release: the whole object lets go once the cracks have crossed it, plus the delay.
  double release() const { return cracks().release + params.release.delay; }

  // The clean background (object and painted shadow filled), as the fracture phase shows it.
  // The whole clean background: the layers' fill, and the plate around it.
  Image cleanBackground() const {
    std::shared_ptr<const Layers> layers;
    EXPECT_TRUE(scene::acquireTextures(*scene(), inputs(), 1, layers).ok());
    Image clean(kBowlWidth, kBowlHeight, 4);
    for (int y = 0; y < kBowlHeight; ++y) {
      for (int x = 0; x < kBowlWidth; ++x) {
        std::copy_n(layers->backgroundAt(backgroundBase(plate(), inputs().background), x, y), 4,
                    clean.at(x, y));
      }
    }
    return clean;
  }
};

// Paints the intact object's computed shadow under the light (azimuth, elevation), `darkness`
// dark outside the object, into the bowl's plate and gives it as its ShadowMatte.
inline void paintShadow(Bowl& bowl, double azimuth, double elevation, double darkness) {
  Bowl intact = bowl;
  intact.painted = Image();
  intact.shadowMatte = Image();
  intact.params.render.light.azimuthDegrees = azimuth;
  intact.params.render.light.elevationDegrees = elevation;
  intact.params.shadows.fadeSeconds = 0;  // the computed shadow at once, at the first release
  const Image shadow = intact.render(intact.release(), OutputPass::Shadow);
  bowl.shadowMatte = Image(kBowlWidth, kBowlHeight, 1);
  bowl.painted = bowl.plates.plate;
  for (int y = 0; y < kBowlHeight; ++y) {
    for (int x = 0; x < kBowlWidth; ++x) {
      const float s = shadow.at(x, y)[0];
      const float o = std::max(bowl.plates.front.at(x, y)[0], bowl.plates.back.at(x, y)[0]);
      bowl.shadowMatte.at(x, y)[0] = s;
      for (int c = 0; c < 3; ++c) bowl.painted.at(x, y)[c] *= 1.0f - float(darkness) * s * (1 - o);
    }
  }
}

inline bool identical(const Image& a, const Image& b) {
  return a.pixels == b.pixels;
}

inline double maxChannelDifference(const Image& a, const Image& b, int x, int y) {
  double d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, double(std::fabs(a.at(x, y)[c] - b.at(x, y)[c])));
  return d;
}

// Ramanujan's approximation of the perimeter of an ellipse of semi-axes a and b (pixels).
inline double ellipsePerimeter(double a, double b) {
  return M_PI * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

// A pixel within a pixel of an outline of the mattes: some matte is not the same over its 3x3
// neighbourhood.
inline bool nearOutline(const Plates& p, int x, int y) {
  for (const Image* m : {&p.front, &p.back}) {
    const float v = m->at(x, y)[0];
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int u = std::clamp(x + dx, 0, m->width - 1), w = std::clamp(y + dy, 0, m->height - 1);
        if (m->at(u, w)[0] != v) return true;
      }
    }
  }
  return false;
}

// The bowl's outlines: its silhouette (ellipse 70 x 55) and the front half's upper edge
// (60 x 30), pixels of length. A curve of length L crosses at most sqrt(2) L + 1 pixels.
inline double bowlOutlineLength() {
  return ellipsePerimeter(70, 55) + ellipsePerimeter(60, 30);
}

}  // namespace crackfx::test
