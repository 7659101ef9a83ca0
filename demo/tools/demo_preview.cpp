// Art-direction tool for the demo scenes: writes every scene's plate, clean background and
// mattes as 8-bit PNGs (colour sRGB-encoded, mattes as raw levels), plus an overlay (FH red, BH
// blue, shadow green over a dimmed plate), and prints the tuned parameters and the drawing time.
//
//   crackfx_demo_preview OUTDIR [WIDTH HEIGHT]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "demo_scenes.h"
#include "picture_files.h"

namespace {

using crackfx::demo::DemoImage;

DemoImage overlay(const crackfx::demo::DemoScene& s) {
  DemoImage out(s.plate.width, s.plate.height, 4);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const float* p = s.plate.at(x, y);
      float* o = out.at(x, y);
      const float fh = s.frontMatte.at(x, y)[0], bh = s.backMatte.at(x, y)[0];
      const float sh = s.shadowMatte.at(x, y)[0];
      o[0] = 0.35f * p[0] + 0.6f * fh;
      o[1] = 0.35f * p[1] + 0.5f * sh;
      o[2] = 0.35f * p[2] + 0.6f * bh;
      o[3] = 1;
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::fprintf(stderr, "usage: %s OUTDIR [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const int width = argc == 4 ? std::atoi(argv[2]) : 960;
  const int height = argc == 4 ? std::atoi(argv[3]) : 540;
  for (const std::string& name : crackfx::demo::demoSceneNames()) {
    crackfx::demo::DemoScene scene;
    std::string error;
    const auto start = std::chrono::steady_clock::now();
    if (!crackfx::demo::makeDemoScene(name, width, height, scene, error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s %dx%d: %.1f ms\n  %s\n", name.c_str(), width, height, ms,
                scene.description.c_str());
    for (const auto& p : scene.params) std::printf("  %s = %s\n", p.name.c_str(), p.value.c_str());
    const std::string base = dir + "/" + name + "_";
    const std::pair<const char*, const DemoImage*> images[] = {{"plate", &scene.plate},
                                                               {"background", &scene.background},
                                                               {"front", &scene.frontMatte},
                                                               {"back", &scene.backMatte},
                                                               {"shadow", &scene.shadowMatte}};
    const DemoImage mattes = overlay(scene);
    crackfx::Status status = crackfx::demo::writeDemoImage(base + "mattes.png", mattes);
    for (const auto& [suffix, image] : images) {
      if (status.ok()) status = crackfx::demo::writeDemoImage(base + suffix + ".png", *image);
    }
    if (!status.ok()) {
      std::fprintf(stderr, "%s\n", status.message().c_str());
      return 1;
    }
  }
  return 0;
}
