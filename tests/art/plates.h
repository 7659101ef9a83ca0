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
  double outlinePxAt1080 = 0;  // the outline's width in pixels of a 1080-line plate
  Placement placement = Placement::Straddle;
  Box box;  // what the object's drawing covers, ink included, plate heights (y up)
  std::size_t outlinePaint = 0;  // the outline's index in Drawing::objects
};

struct Plate {
  std::string name;
  std::string summary;     // one line: what is drawn
  std::string background;  // what lies behind the object, in words
  std::string matte;       // "soft", "hard" or "feathered"
  std::vector<ObjectFacts> objects;
  Drawing drawing;
};

const std::vector<std::string>& plateNames();
// False (and out untouched) for a name that is not one of plateNames().
bool makePlate(const std::string& name, Plate* out);

}  // namespace crackfx::art
