// Frame lists, output path patterns, --set entries and parameter text.
#include <gtest/gtest.h>

#include <cstdlib>

#include "job/frame_range.h"
#include "job/json.h"
#include "job/output_pattern.h"
#include "job/param_text.h"
#include "job/params_file.h"

namespace crackfx::job {
namespace {

std::vector<int> frames(const std::string& text) {
  std::vector<int> out;
  Status status = parseFrameList(text, &out);
  EXPECT_TRUE(status.ok()) << text << ": " << status.message();
  return out;
}

TEST(FrameList, RangesStepsListsAndMixes) {
  EXPECT_EQ(frames("7"), std::vector<int>({7}));
  EXPECT_EQ(frames("1-4"), std::vector<int>({1, 2, 3, 4}));
  EXPECT_EQ(frames("1-9x3"), std::vector<int>({1, 4, 7}));
  EXPECT_EQ(frames("1,5,9"), std::vector<int>({1, 5, 9}));
  EXPECT_EQ(frames("1-3, 10, 20-30x5"), std::vector<int>({1, 2, 3, 10, 20, 25, 30}));
  EXPECT_EQ(frames("-2-1"), std::vector<int>({-2, -1, 0, 1}));
  EXPECT_EQ(frames("-5--3"), std::vector<int>({-5, -4, -3}));
  EXPECT_EQ(frames("3,1-4"), std::vector<int>({3, 1, 2, 4}));  // order kept, repeats dropped
}

TEST(FrameList, BadListsSayWhatIsWrong) {
  std::vector<int> out;
  for (const char* bad :
       {"", "a", "1-", "10-1", "1-10x0", "1-10x-2", "1,,2", "1-5y2", "1.5", "1-100000000"}) {
    Status status = parseFrameList(bad, &out);
    EXPECT_FALSE(status.ok()) << bad;
    EXPECT_NE(status.message().find("frame range"), std::string::npos) << status.message();
  }
  Status reversed = parseFrameList("10-1", &out);
  EXPECT_NE(reversed.message().find("1-10"), std::string::npos) << reversed.message();
  // A number too large is named as one, not as a missing number.
  for (const char* huge : {"2147483647", "1-99999999999", "-1000000001-5"}) {
    Status status = parseFrameList(huge, &out);
    EXPECT_FALSE(status.ok()) << huge;
    EXPECT_NE(status.message().find("is out of range: frames go from -1000000000 to 1000000000"),
              std::string::npos)
        << status.message();
  }
  EXPECT_TRUE(parseFrameList("-1000000000,1000000000", &out).ok());
}

// A range with a zero too many is refused before any work, naming its count and the limit;
// the limit itself (over an hour at 24 fps) is accepted.
TEST(FrameList, MoreThanAHundredThousandFramesAreRefusedWithTheirCount) {
  std::vector<int> out;
  EXPECT_TRUE(parseFrameList("1-100000", &out).ok());
  EXPECT_EQ(out.size(), 100000u);
  Status million = parseFrameList("1-1000000", &out);
  EXPECT_FALSE(million.ok());
  EXPECT_NE(million.message().find("'1-1000000': 1000000 frames, more than the 100000"),
            std::string::npos)
      << million.message();
  EXPECT_NE(million.message().find("check the range"), std::string::npos) << million.message();
  Status together = parseFrameList("1-60000,100001-160000", &out);
  EXPECT_FALSE(together.ok());
  EXPECT_NE(together.message().find("with the frames before it 120000 frames"), std::string::npos)
      << together.message();
  EXPECT_TRUE(parseFrameList("1-1000000x10", &out).ok());  // every tenth: 100000 frames
}

TEST(OutputPattern, HashesAndPrintfPadFrameNumbers) {
  OutputPattern p;
  ASSERT_TRUE(parseOutputPattern("out/shot.####.exr", &p).ok());
  EXPECT_TRUE(p.hasFrame);
  EXPECT_EQ(p.pathFor(7), "out/shot.0007.exr");
  EXPECT_EQ(p.pathFor(12345), "out/shot.12345.exr");
  EXPECT_EQ(p.pathFor(-3), "out/shot.-0003.exr");
  ASSERT_TRUE(parseOutputPattern("out/shot.%04d.exr", &p).ok());
  EXPECT_EQ(p.pathFor(42), "out/shot.0042.exr");
  ASSERT_TRUE(parseOutputPattern("shot_%d.EXR", &p).ok());
  EXPECT_EQ(p.pathFor(42), "shot_42.EXR");
  ASSERT_TRUE(parseOutputPattern("dir.v#/frame.exr", &p).ok());  // folders are not patterns
  EXPECT_FALSE(p.hasFrame);
  EXPECT_EQ(p.pathFor(5), "dir.v#/frame.exr");
}

TEST(OutputPattern, RefusesMoreDigitsThanAnIntHolds) {
  OutputPattern p;
  Status huge = parseOutputPattern("out/x.%0005928711492781677681d.exr", &p);
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.message().find("asks for over 999 digits"), std::string::npos) << huge.message();
  EXPECT_FALSE(parseOutputPattern("out/x.%4294967297d.exr", &p).ok());
  ASSERT_TRUE(parseOutputPattern("out/x.%012d.exr", &p).ok());
  EXPECT_EQ(p.padding, 12);
}

TEST(OutputPattern, RejectsOtherFormatsAndTwoPatterns) {
  OutputPattern p;
  EXPECT_FALSE(parseOutputPattern("out/shot.####.png", &p).ok());
  EXPECT_FALSE(parseOutputPattern("", &p).ok());
  Status two = parseOutputPattern("out/a.##.%04d.exr", &p);
  EXPECT_FALSE(two.ok());
  EXPECT_NE(two.message().find("two frame numbers"), std::string::npos);
}

TEST(Settings, NameValueAndKeyframes) {
  ParamSetting s;
  ASSERT_TRUE(parseSetting("gain=1.5", &s).ok());
  EXPECT_EQ(s.name, "gain");
  EXPECT_EQ(s.text, "1.5");
  EXPECT_FALSE(s.keyed);
  ASSERT_TRUE(parseSetting("centre@24=10,20", &s).ok());
  EXPECT_EQ(s.name, "centre");
  EXPECT_TRUE(s.keyed);
  EXPECT_EQ(s.frame, 24.0);
  EXPECT_EQ(s.text, "10,20");
  ASSERT_TRUE(parseSetting("label=a=b", &s).ok());  // only the first '=' splits
  EXPECT_EQ(s.text, "a=b");
  EXPECT_FALSE(parseSetting("gain", &s).ok());
  EXPECT_FALSE(parseSetting("=1", &s).ok());
  EXPECT_FALSE(parseSetting("gain@x=1", &s).ok());
}

TEST(ClosestName, SuggestsTyposOnly) {
  EXPECT_EQ(closestName("gian", {"gain", "invert"}), "gain");
  EXPECT_EQ(closestName("FrontMate", {"Source", "FrontMatte", "BackMatte"}), "FrontMatte");
  EXPECT_EQ(closestName("zzzzzzzz", {"gain", "invert"}), "");
}

TEST(ParamsJson, ReadsMembersInOrderAsSetWouldTakeThem) {
  std::vector<ParamSetting> got;
  ASSERT_TRUE(parseParamsJson(R"({"b": 1.50, "a": [1, -2, 0.25], "s": "x\ny", "t": true,
                                  "k": {"1": 0, "24.5": 2.5}, "big": 18446744073709551615})",
                              "p.json", &got)
                  .ok());
  ASSERT_EQ(got.size(), 7u);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"b", "1.5"},
      {"a", "1,-2,0.25"},
      {"s", "x\ny"},
      {"t", "true"},
      {"k", "0"},
      {"k", "2.5"},
      {"big", "18446744073709551615"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(got[i].name, expected[i].first) << i;
    EXPECT_EQ(got[i].text, expected[i].second) << i;
    EXPECT_EQ(got[i].origin, "p.json");
  }
  EXPECT_FALSE(got[0].keyed);
  EXPECT_TRUE(got[4].keyed);
  EXPECT_EQ(got[5].frame, 24.5);
  // The text of a number reads back as the very double the file wrote.
  got.clear();
  ASSERT_TRUE(parseParamsJson(R"({"x": 0.1000000000000000055511151231257827})", "p", &got).ok());
  EXPECT_EQ(std::strtod(got[0].text.c_str(), nullptr), 0.1);
  EXPECT_EQ(jsonNumber(150.0), "150");
  EXPECT_EQ(jsonNumber(0.1), "0.1");
  EXPECT_EQ(jsonQuote("a\"b"), "\"a\\\"b\"");
}

// Every mistake names the file, where it is and what was expected.
// A frame or a name may come again in another object: only one object holding it twice fails.
TEST(ParamsJson, TheSameFrameInTwoParametersKeysIsNoRepeat) {
  std::vector<ParamSetting> got;
  const Status status =
      parseParamsJson(R"({"a": {"1": 0, "24": 1}, "b": {"1": 2, "24": 3}})", "p.json", &got);
  EXPECT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(got.size(), 4u);
}

TEST(ParamsJson, ErrorsSayWhereAndWhatWasExpected) {
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {"{\n  \"a\": 1,\n  \"b\" 2\n}",
       "parameters file 'p.json' is not valid JSON: syntax error while parsing object separator "
       "- unexpected number literal; expected ':' at line 3, column 7"},
      {"{\"a\": }", "unexpected '}'; expected '[', '{', or a literal at line 1, column 7"},
      {"[1, 2]", "must hold one JSON object of name: value"},
      {R"({"gain": null})", "the value of gain must be a number, boolean, string, list of"},
      {R"({"gain": [1, "x"]})", "the value of gain must be"},
      {R"({"gain": 1e999})", "is not valid JSON: number overflow parsing '1e999'"},
      {"{\"gain\": 1,\n \"x\": tru}",
       "invalid literal; last read: '\"x\": tru}' at line 2, column 10"},
      {R"({"size": {"one": 2}})", "key 'one' of size is not a frame number"},
      {R"({"size": {"1": {"2": 3}}})", "the value of size at frame 1 must be a number"},
      {R"({"size": {}})", "size has no keys ({}); give a value, or keys by frame"},
      {R"({"gain": 1, "size": 2, "gain": 3})", "'gain' is given twice; give each parameter"},
      {R"({"size": {"1": 2, "1": 3}})", "'1' is given twice"},
  };
  for (const Case& c : cases) {
    std::vector<ParamSetting> got;
    Status status = parseParamsJson(c.text, "p.json", &got);
    EXPECT_FALSE(status.ok()) << c.text;
    EXPECT_NE(status.message().find(c.message), std::string::npos) << status.message();
    EXPECT_EQ(status.message().rfind("parameters file 'p.json'", 0), 0u) << status.message();
  }
}

}  // namespace
}  // namespace crackfx::job
