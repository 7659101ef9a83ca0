// Pieces so small that the crack ink covers them are said, naming the half, the count to lower
// and what it could be; pieces a few lines wide, the demo's and a fine mosaic of thin lines, are
// not.
#include <gtest/gtest.h>

#include "effect/small_pieces.h"

namespace crackfx {
namespace {

TEST(SmallPieces, ACoinCutIntoFortyIsSaidWithTheCountToLowerAndWhatItCouldBe) {
  // 30 x 30 px at 1080 lines in 40 pieces under a 4 px line: pieces 4.7 px across.
  const std::string w = smallPiecesWarning("front", "Front Cell Count", 40, 900.0, 4.0, 1080);
  EXPECT_NE(w.find("the front half's 40 pieces are about 4.7 px across"), std::string::npos) << w;
  EXPECT_NE(w.find("lower Front Cell Count to about 6"), std::string::npos) << w;
  EXPECT_NE(w.find("Max Width"), std::string::npos) << w;
}

TEST(SmallPieces, TheFiguresAreAt1080LinesWhateverTheFramesHeight) {
  // The same coin on a 540-line plate: half the lengths, a quarter of the area.
  EXPECT_EQ(smallPiecesWarning("back", "Back Cell Count", 40, 225.0, 2.0, 540),
            smallPiecesWarning("back", "Back Cell Count", 40, 900.0, 4.0, 1080));
}

TEST(SmallPieces, PiecesOverTwoLinesWideAreNotSaid) {
  // The house's front at 1080 lines (345,000 px^2): 170 pieces under an 8 px line, and the
  // README's mosaic of 2500 under a 2 px line.
  EXPECT_EQ(smallPiecesWarning("front", "Front Cell Count", 170, 345000.0, 8.0, 1080), "");
  EXPECT_EQ(smallPiecesWarning("front", "Front Cell Count", 2500, 345000.0, 2.0, 1080), "");
  // Just over twice the line, and just under.
  EXPECT_EQ(smallPiecesWarning("front", "Front Cell Count", 100, 100 * 8.1 * 8.1, 4.0, 1080), "");
  EXPECT_NE(smallPiecesWarning("front", "Front Cell Count", 100, 100 * 7.9 * 7.9, 4.0, 1080), "");
}

TEST(SmallPieces, OnePieceOrNoLineIsNeverSaid) {
  EXPECT_EQ(smallPiecesWarning("front", "Front Cell Count", 1, 4.0, 4.0, 1080), "");
  EXPECT_EQ(smallPiecesWarning("front", "Front Cell Count", 40, 900.0, 0.0, 1080), "");
  EXPECT_EQ(smallPiecesWarning("front", "Front Cell Count", 40, 0.0, 4.0, 1080), "");
}

}  // namespace
}  // namespace crackfx
