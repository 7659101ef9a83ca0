// A plate on disk: plate.exr (RGBA), fh.exr and bh.exr (the front and back mattes, Y),
// shadow.exr (the painted shadow's matte, Y, only for plates that have one), clean.exr (the
// clean background, RGBA) and facts.json.
#pragma once

#include <string>

#include "drawing.h"
#include "plates.h"

namespace crackfx::art {

// The object's box in pixels, from the mattes (FrontMatte or BackMatte above 0): x1, y1
// inclusive, x2, y2 exclusive, rows counted from the top as the files keep them.
struct PixelBox {
  int x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  bool empty() const { return x2 <= x1 || y2 <= y1; }
};
PixelBox matteBox(const PlatePlanes& planes);

// facts.json: the plate's name and words, its size, which files exist, the mattes' box and
// each object's outline and box (in pixels and as fractions of the frame).
std::string factsJson(const Plate& plate, const PlatePlanes& planes);

// Writes every file of the plate into `folder` (which must exist). False with a message
// naming the file when one cannot be written.
bool writePlateFiles(const Plate& plate, const PlatePlanes& planes, const std::string& folder,
                     std::string* error);

}  // namespace crackfx::art
