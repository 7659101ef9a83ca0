// The test plates: cartoon objects with ink outlines over flat, banded or graded backgrounds,
// each with its front and back mattes, its painted shadow where it has one, and the clean
// background behind it. Drawn in plate heights (shapes.h), so any height gives the same art.
#pragma once

#include <string>
#include <vector>

#include "drawing.h"

namespace crackfx::art {

// Where the ink outline lies against the matte's edge.
enum class Placement {
  Straddle,  // the matte is traced along the middle of the line: half the ink lies outside
  Inside,    // traced along the line's outer edge: all the ink is inside the matte
  Outside,   // traced along its inner edge: all the ink is outside the matte
};
const char* placementName(Placement p);  // "straddle", "inside", "outside"

struct ObjectFacts {
  std::string name;
  double outlinePxAt1080 = 0;  // the outline's width in pixels of a 1080-line plate (0: none)
  Placement placement = Placement::Straddle;
  Box box;  // what the object's drawing covers, ink included, plate heights (y up)
  std::size_t outlinePaint = 0;       // the outline's index in Drawing::objects
  std::string inkColour = "#1c1614";  // the outline's colour, sRGB
  // How far the matte's edge lies outside the place `placement` gives it, in pixels of a
  // 1080-line plate: a matte traced loosely (> 0: background inside it) or tightly (< 0).
  double matteOffPxAt1080 = 0;
};

struct Plate {
  std::string name;
  std::string summary;     // one line: what is drawn
  std::string background;  // what lies behind the object, in words
  std::string matte;       // "soft", "hard" or "feathered"
  std::vector<ObjectFacts> objects;
  Drawing drawing;
  double aspect = 16.0 / 9.0;  // width over height
  bool oddWidth = false;       // the width rounded to an odd number of pixels at every height

  // round(height x aspect), made odd (one more) when oddWidth asks and it is even.
  int widthAt(int height) const;
  std::string sizeWords() const;  // "16:9", "3:4", "16:9, odd width"...
};

const std::vector<std::string>& plateNames();
// False (and out untouched) for a name that is not one of plateNames().
bool makePlate(const std::string& name, Plate* out);

}  // namespace crackfx::art
