// Parameter values typed on the command line: per type parsing, ranges, choices, booleans.
#include <gtest/gtest.h>

#include "job/param_text.h"
#include "ofx/param.h"

namespace crackfx::job {
namespace {

host::ParamValue parse(const host::Param& p, const std::string& text) {
  host::ParamValue v;
  Status status = parseParamValue(p, text, &v);
  EXPECT_TRUE(status.ok()) << text << ": " << status.message();
  return v;
}

std::string failure(const host::Param& p, const std::string& text) {
  host::ParamValue v;
  Status status = parseParamValue(p, text, &v);
  EXPECT_FALSE(status.ok()) << text;
  return status.message();
}

TEST(ParamText, DoublesWithRange) {
  host::Param gain(kOfxParamTypeDouble, "gain");
  gain.props().setDoubles(kOfxParamPropMin, {0.0});
  gain.props().setDoubles(kOfxParamPropMax, {10.0});
  EXPECT_EQ(parse(gain, "2.5").numbers, std::vector<double>({2.5}));
  EXPECT_NE(failure(gain, "11").find("out of range"), std::string::npos);
  EXPECT_NE(failure(gain, "11").find("0 to 10"), std::string::npos);
  EXPECT_NE(failure(gain, "abc").find("not a number"), std::string::npos);
  failure(gain, "nan");
  failure(gain, "1,2");
  EXPECT_EQ(formatParamValue(gain, parse(gain, "2.5")), "2.5");
}

TEST(ParamText, IntegersAreWholeNumbers) {
  host::Param count(kOfxParamTypeInteger, "count");
  EXPECT_EQ(parse(count, "-3").numbers, std::vector<double>({-3}));
  EXPECT_NE(failure(count, "2.5").find("whole number"), std::string::npos);
  // Beyond an int: out of the range, not "not a whole number".
  EXPECT_NE(failure(count, "3000000000")
                .find("value 3000000000 for parameter count is out of range; give a value from "
                      "-2147483648 to 2147483647"),
            std::string::npos)
      << failure(count, "3000000000");
  host::Param cells(kOfxParamTypeInteger, "cells");
  cells.props().setInts(kOfxParamPropMin, {1});
  cells.props().setInts(kOfxParamPropMax, {2500});
  EXPECT_NE(failure(cells, "3000000000").find("give a value from 1 to 2500"), std::string::npos);
}

TEST(ParamText, ErrorsNameTheTypeWithItsArticle) {
  host::Param count(kOfxParamTypeInteger, "count");
  EXPECT_NE(failure(count, "1,2").find("parameter count is an integer and needs 1 number"),
            std::string::npos)
      << failure(count, "1,2");
  host::Param tint(kOfxParamTypeRGB, "tint");
  EXPECT_NE(failure(tint, "1").find("is an RGB colour"), std::string::npos);
  host::Param centre(kOfxParamTypeDouble2D, "centre");
  EXPECT_NE(failure(centre, "1").find("is a 2D double"), std::string::npos);
}

TEST(ParamText, BooleansAcceptCommonSpellings) {
  host::Param flag(kOfxParamTypeBoolean, "invert");
  for (const char* yes : {"true", "1", "TRUE", "yes", "on"})
    EXPECT_EQ(parse(flag, yes).numbers[0], 1.0);
  for (const char* no : {"false", "0", "no", "off"}) EXPECT_EQ(parse(flag, no).numbers[0], 0.0);
  EXPECT_NE(failure(flag, "maybe").find("true or false"), std::string::npos);
  EXPECT_EQ(formatParamValue(flag, parse(flag, "1")), "true");
}

TEST(ParamText, ChoicesByLabelOrIndex) {
  host::Param mode(kOfxParamTypeChoice, "mode");
  mode.props().setStrings(kOfxParamPropChoiceOption, {"Checker", "Ramp"});
  EXPECT_EQ(parse(mode, "Ramp").numbers[0], 1.0);
  EXPECT_EQ(parse(mode, "ramp").numbers[0], 1.0);
  EXPECT_EQ(parse(mode, "0").numbers[0], 0.0);
  std::string message = failure(mode, "Stripes");
  EXPECT_NE(message.find("'Checker' (0)"), std::string::npos) << message;
  failure(mode, "2");
  EXPECT_EQ(formatParamValue(mode, parse(mode, "1")), "Ramp");
}

TEST(ParamText, ChoicesAreWrittenSoThatTheyReadBackAsTheSameOption) {
  host::Param mode(kOfxParamTypeChoice, "mode");
  mode.props().setStrings(kOfxParamPropChoiceOption, {"Even", "1", "even "});
  EXPECT_EQ(formatParamValue(mode, parse(mode, "0")), "Even");
  EXPECT_EQ(formatParamValue(mode, parse(mode, "2")), "2");  // "even " would read as Even
  EXPECT_EQ(parse(mode, formatParamValue(mode, parse(mode, "2"))).numbers[0], 2.0);
}

TEST(ParamText, VectorsNeedEveryComponent) {
  host::Param centre(kOfxParamTypeDouble2D, "centre");
  EXPECT_EQ(parse(centre, "10,20.5").numbers, std::vector<double>({10, 20.5}));
  EXPECT_EQ(parse(centre, "10 20").numbers, std::vector<double>({10, 20}));
  EXPECT_NE(failure(centre, "10").find("needs 2 numbers"), std::string::npos);
  host::Param colour(kOfxParamTypeRGBA, "tint");
  EXPECT_EQ(parse(colour, "0.1,0.2,0.3,1").numbers.size(), 4u);
  failure(colour, "0.1,0.2,0.3");
  EXPECT_EQ(formatParamValue(centre, parse(centre, "10,20.5")), "10,20.5");
}

TEST(ParamText, StringsTakeTheTextAndButtonsNothing) {
  host::Param label(kOfxParamTypeString, "label");
  EXPECT_EQ(parse(label, " a, b ").text, " a, b ");
  host::Param button(kOfxParamTypePushButton, "reset");
  EXPECT_NE(failure(button, "1").find("no value"), std::string::npos);
}

}  // namespace
}  // namespace crackfx::job
