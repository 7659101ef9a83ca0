// Art-direction tool for the demo scenes: writes every scene's plate, clean background and
// mattes as 8-bit sRGB PNGs, plus an overlay (FH red, BH blue, shadow green over a dimmed
// plate), and prints the tuned parameters and the drawing time.
//
//   crackfx_demo_preview OUTDIR [WIDTH HEIGHT]
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "demo/demo_scenes.h"

namespace {

using crackfx::demo::DemoImage;

unsigned char encodeSrgb(float linear) {
  const double c = std::clamp(double(linear), 0.0, 1.0);
  const double v = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
  return static_cast<unsigned char>(std::lround(v * 255.0));
}

// Writes RGB (from 1 or 4 channels) top row first, as PNG viewers expect.
bool writePng(const std::string& path, const DemoImage& image) {
  std::vector<unsigned char> bytes(std::size_t(image.width) * image.height * 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.at(x, y);
      unsigned char* out = &bytes[(std::size_t(image.height - 1 - y) * image.width + x) * 3];
      for (int c = 0; c < 3; ++c) out[c] = encodeSrgb(image.channels == 1 ? p[0] : p[c]);
    }
  }
  auto file = OIIO::ImageOutput::create(path);
  if (!file) return false;
  const OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  return file->open(path, spec) && file->write_image(OIIO::TypeDesc::UINT8, bytes.data()) &&
         file->close();
}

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
    bool ok = writePng(base + "plate.png", scene.plate) &&
              writePng(base + "background.png", scene.background) &&
              writePng(base + "front.png", scene.frontMatte) &&
              writePng(base + "back.png", scene.backMatte) &&
              writePng(base + "shadow.png", scene.shadowMatte) &&
              writePng(base + "mattes.png", overlay(scene));
    if (!ok) {
      std::fprintf(stderr, "could not write %s*.png: %s\n", base.c_str(), OIIO::geterror().c_str());
      return 1;
    }
  }
  return 0;
}
