#include "plate_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace crackfx::art {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", v);
  return text;
}

// A box in plate heights (y up) as the pixels it touches, rows from the top.
PixelBox pixelsOf(const Box& b, int width, int height) {
  PixelBox p;
  p.x1 = std::clamp(int(std::floor(b.x1 * height)), 0, width);
  p.x2 = std::clamp(int(std::ceil(b.x2 * height)), 0, width);
  p.y1 = std::clamp(height - int(std::ceil(b.y2 * height)), 0, height);
  p.y2 = std::clamp(height - int(std::floor(b.y1 * height)), 0, height);
  return p;
}

// "box": the pixels, and the frame fractions left, bottom, right, top (y up, as the effect's
// positions are given).
std::string boxJson(const PixelBox& b, int width, int height) {
  std::ostringstream o;
  o << "{\"pixels\": [" << b.x1 << ", " << b.y1 << ", " << b.x2 << ", " << b.y2 << "], "
    << "\"fraction\": [" << number(double(b.x1) / width) << ", "
    << number(1 - double(b.y2) / height) << ", " << number(double(b.x2) / width) << ", "
    << number(1 - double(b.y1) / height) << "], "
    << "\"height_share\": " << number(double(b.y2 - b.y1) / height) << "}";
  return o.str();
}

std::string objectJson(const ObjectFacts& f, int width, int height) {
  std::ostringstream o;
  o << "    {\"name\": " << quoted(f.name)
    << ", \"outline_px_at_1080\": " << number(f.outlinePxAt1080)
    << ", \"outline_px\": " << number(f.outlinePxAt1080 * height / 1080.0)
    << ", \"outline_placement\": " << quoted(placementName(f.placement))
    << ", \"outline_colour\": " << quoted(f.inkColour)
    << ", \"matte_off_px_at_1080\": " << number(f.matteOffPxAt1080)
    << ",\n     \"box\": " << boxJson(pixelsOf(f.box, width, height), width, height) << "}";
  return o.str();
}

}  // namespace

PixelBox matteBox(const PlatePlanes& planes) {
  const int w = planes.front.width, h = planes.front.height;
  PixelBox b{w, h, 0, 0};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (*planes.front.at(x, y) <= 0 && *planes.back.at(x, y) <= 0) continue;
      const int row = h - 1 - y;  // from the top
      b.x1 = std::min(b.x1, x);
      b.x2 = std::max(b.x2, x + 1);
      b.y1 = std::min(b.y1, row);
      b.y2 = std::max(b.y2, row + 1);
    }
  }
  return b.empty() ? PixelBox{} : b;
}

std::string factsJson(const Plate& plate, const PlatePlanes& planes) {
  const int w = planes.plate.width, h = planes.plate.height;
  const bool shadow = !planes.shadow.empty();
  std::ostringstream o;
  o << "{\n  \"plate\": " << quoted(plate.name) << ",\n  \"summary\": " << quoted(plate.summary)
    << ",\n  \"background\": " << quoted(plate.background)
    << ",\n  \"matte\": " << quoted(plate.matte) << ",\n  \"width\": " << w
    << ",\n  \"height\": " << h
    << ",\n  \"files\": {\"plate\": \"plate.exr\", \"fh\": \"fh.exr\", \"bh\": \"bh.exr\", "
    << "\"shadow\": " << (shadow ? "\"shadow.exr\"" : "null") << ", \"clean\": \"clean.exr\"}"
    << ",\n  \"box\": " << boxJson(matteBox(planes), w, h) << ",\n  \"objects\": [\n";
  for (std::size_t i = 0; i < plate.objects.size(); ++i) {
    o << objectJson(plate.objects[i], w, h) << (i + 1 < plate.objects.size() ? ",\n" : "\n");
  }
  o << "  ]\n}\n";
  return o.str();
}

bool writePlateFiles(const Plate& plate, const PlatePlanes& planes, const std::string& folder,
                     std::string* error) {
  const std::pair<const char*, const Plane*> files[] = {
      {"plate.exr", &planes.plate}, {"fh.exr", &planes.front},      {"bh.exr", &planes.back},
      {"clean.exr", &planes.clean}, {"shadow.exr", &planes.shadow},
  };
  for (const auto& [name, plane] : files) {
    // A plate without a shadow leaves no shadow.exr of an earlier plate behind.
    if (plane->empty()) std::remove((folder + "/" + name).c_str());
    if (!plane->empty() && !writeExr(folder + "/" + name, *plane, error)) return false;
  }
  return writeAtomically(
      folder + "/facts.json",
      [&](const std::string& temp, std::string*) {
        std::ofstream out(temp);
        out << factsJson(plate, planes);
        return bool(out.flush());
      },
      error);
}

}  // namespace crackfx::art
