// render --passes without a plug-in: the request text, the plan against a parameter set (choice
// checks, option order, channel names) and the multi-channel EXR writer (OpenEXR's API, types
// per channel, values, metadata, reproducible bytes, nothing left on failure).
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenImageIO/imageio.h>
#include <dirent.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include "files_in.h"
#include "io/exr_layers.h"
#include "job/passes.h"
#include "ofx/suites.h"

namespace crackfx::job {
namespace {

std::vector<std::string> names(const std::vector<PassChannel>& channels) {
  std::vector<std::string> out;
  for (const auto& c : channels) out.push_back(c.name);
  return out;
}

TEST(PassRequest, ParameterAndOptions) {
  PassRequest r;
  ASSERT_TRUE(parsePassRequest("", &r).ok());
  EXPECT_EQ(r.param, "output");
  EXPECT_TRUE(r.options.empty());
  ASSERT_TRUE(parsePassRequest("view", &r).ok());
  EXPECT_EQ(r.param, "view");
  EXPECT_TRUE(r.options.empty());
  ASSERT_TRUE(parsePassRequest("output=Beauty, Crack Matte,3", &r).ok());
  EXPECT_EQ(r.param, "output");
  EXPECT_EQ(r.options, (std::vector<std::string>{"Beauty", "Crack Matte", "3"}));
  EXPECT_FALSE(parsePassRequest("=Beauty", &r).ok());
  EXPECT_FALSE(parsePassRequest("output=", &r).ok());
  Status status = parsePassRequest("output=Beauty,,Shadow", &r);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("empty option"), std::string::npos) << status.message();
}

TEST(PassChannels, KnownLabelsHaveStandardNames) {
  EXPECT_EQ(names(passChannels("Beauty", 0, false)),
            (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(names(passChannels("Fragments", 1, false)),
            (std::vector<std::string>{"fragments.R", "fragments.G", "fragments.B", "fragments.A"}));
  std::vector<PassChannel> shadow = passChannels("Shadow", 2, false);
  ASSERT_EQ(shadow.size(), 1u);
  EXPECT_EQ(shadow[0].name, "shadow.Y");
  EXPECT_EQ(shadow[0].component, 0);  // red
  EXPECT_FALSE(shadow[0].alwaysFloat);
  std::vector<PassChannel> crack = passChannels("crack matte", 3, false);  // any case
  ASSERT_EQ(crack.size(), 1u);
  EXPECT_EQ(crack[0].name, "crack.A");
  EXPECT_EQ(crack[0].component, 3);  // alpha
  EXPECT_EQ(names(passChannels("Fragment ID", 4, false)),
            (std::vector<std::string>{"id.R", "id.G", "id.B", "id.A"}));
  std::vector<PassChannel> depth = passChannels("Depth", 5, false);
  ASSERT_EQ(depth.size(), 2u);
  EXPECT_EQ(depth[0].name, "Z");
  EXPECT_EQ(depth[0].component, 0);
  EXPECT_TRUE(depth[0].alwaysFloat);
  EXPECT_EQ(depth[1].name, "piece.id");  // the raw piece id: an exact integer, -1 for none
  EXPECT_EQ(depth[1].component, 1);
  EXPECT_TRUE(depth[1].alwaysFloat);
  std::vector<PassChannel> motion = passChannels("Motion", 6, false);
  ASSERT_EQ(names(motion), (std::vector<std::string>{"motion.X", "motion.Y"}));
  EXPECT_EQ(motion[1].component, 1);  // green
  EXPECT_TRUE(motion[0].alwaysFloat && motion[1].alwaysFloat);
}

TEST(PassChannels, OtherLabelsAreLowerCaseWithoutSpaces) {
  EXPECT_EQ(
      names(passChannels("Crack Graph", 2, false)),
      (std::vector<std::string>{"crackgraph.R", "crackgraph.G", "crackgraph.B", "crackgraph.A"}));
  EXPECT_EQ(passChannels("Hard.Edge", 0, false)[0].name, "hard_edge.R");  // '.' splits passes
  EXPECT_EQ(passChannels("  ", 7, false)[0].name, "option7.R");
  EXPECT_EQ(names(passChannels("Shadow", 2, true)), (std::vector<std::string>{"R", "G", "B", "A"}));
}

class PassPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    choice("output",
           {"Beauty", "Fragments", "Shadow", "Crack Matte", "Fragment ID", "Depth", "Motion"});
    choice("view", {"Final", "Cells", "Crack Graph"});
    choice("twins", {"Glow", "glow"});
    host::Param* param = nullptr;
    ASSERT_EQ(params.define(kOfxParamTypeDouble, "gain", &param), kOfxStatOK);
  }
  void choice(const char* name, const std::vector<std::string>& options) {
    host::Param* param = nullptr;
    ASSERT_EQ(params.define(kOfxParamTypeChoice, name, &param), kOfxStatOK);
    param->props().setStrings(kOfxParamPropChoiceOption, options);
  }
  Status plan(const std::string& text, PassPlan* out) {
    PassRequest request;
    Status status = parsePassRequest(text, &request);
    if (!status.ok()) return status;
    return planPasses(params, "org.example.fx", request, out);
  }
  host::ParamSet params;
};

TEST_F(PassPlanTest, EveryOptionInOptionOrder) {
  PassPlan p;
  ASSERT_TRUE(plan("", &p).ok());
  EXPECT_EQ(p.param, "output");
  ASSERT_EQ(p.passes.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(p.passes[i].option, int(i));
  EXPECT_EQ(p.passes[0].channels[0].name, "R");
  EXPECT_EQ(p.passes[2].channels[0].name, "shadow.Y");
  EXPECT_EQ(describePasses(p),
            "output: Beauty=R,G,B,A; Fragments=fragments.R,fragments.G,fragments.B,fragments.A; "
            "Shadow=shadow.Y; Crack Matte=crack.A; Fragment ID=id.R,id.G,id.B,id.A; "
            "Depth=Z,piece.id; Motion=motion.X,motion.Y");
}

TEST_F(PassPlanTest, SomeOptionsByLabelOrIndexSorted) {
  PassPlan p;
  ASSERT_TRUE(plan("output=motion,0,Shadow", &p).ok());
  ASSERT_EQ(p.passes.size(), 3u);
  EXPECT_EQ(p.passes[0].label, "Beauty");
  EXPECT_EQ(p.passes[1].label, "Shadow");
  EXPECT_EQ(p.passes[2].label, "Motion");
  // No Beauty: known labels keep their names; nothing else claims R,G,B,A here.
  ASSERT_TRUE(plan("output=Depth,Shadow", &p).ok());
  EXPECT_EQ(p.passes[0].channels[0].name, "shadow.Y");
  EXPECT_EQ(p.passes[1].channels[0].name, "Z");
  // Another parameter: its first option without a standard name is R,G,B,A.
  ASSERT_TRUE(plan("view", &p).ok());
  EXPECT_EQ(names(p.passes[0].channels), (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(p.passes[1].channels[0].name, "cells.R");
  EXPECT_EQ(p.passes[2].channels[3].name, "crackgraph.A");
}

TEST_F(PassPlanTest, BadRequestsNameTheProblem) {
  PassPlan p;
  Status s = plan("ouptut", &p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("has no parameter 'ouptut'; did you mean 'output'?"),
            std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("output, view, twins"), std::string::npos) << s.message();
  s = plan("gain", &p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("gain of org.example.fx is a double, not a choice"), std::string::npos)
      << s.message();
  s = plan("output=Beauty,Shadows", &p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'Shadows' is not an option of parameter output"), std::string::npos)
      << s.message();
  s = plan("output=7", &p);
  EXPECT_FALSE(s.ok());
  s = plan("output=Depth,depth", &p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'Depth' is given twice"), std::string::npos) << s.message();
  // Two options that would write the same channels.
  s = plan("twins", &p);
  ASSERT_TRUE(s.ok()) << s.message();  // Glow is R,G,B,A, glow glow.*
  s = plan("twins=1", &p);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(p.passes[0].channels[0].name, "R");
  host::Param* param = params.find("twins");
  param->props().setStrings(kOfxParamPropChoiceOption, {"Beauty", "Glow", "glow"});
  s = plan("twins", &p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("options 'Glow' and 'glow' of parameter twins would both be channel "
                             "glow.R"),
            std::string::npos)
      << s.message();
}

// ---- the writer ----

class PassFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/crackfx_layers_XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir = pattern;
    // Two 3x2 RGBA images with distinct values; row 0 is the bottom.
    for (int i = 0; i < 2; ++i) {
      images[i] = Image(3, 2, 4, 0.0f);
      for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 3; ++x) {
          for (int c = 0; c < 4; ++c) {
            images[i].at(x, y)[c] = 1000.0f * float(i) + 0.1f * float(x) + 0.01f * float(y) +
                                    0.001f * float(c) + 0.000123f;
          }
        }
      }
    }
  }
  void TearDown() override { std::system(("rm -rf '" + dir + "'").c_str()); }
  std::string dir;
  Image images[2];
};

TEST_F(PassFileTest, ChannelsSortedTypedAndExact) {
  std::vector<io::ExrChannel> channels = {
      {"R", &images[0], 0, false},       {"G", &images[0], 1, false},
      {"B", &images[0], 2, false},       {"A", &images[0], 3, false},
      {"Z", &images[1], 0, true},        {"shadow.Y", &images[1], 2, false},
      {"motion.Y", &images[1], 1, true},
  };
  io::ExrWriteOptions options;
  options.attributes = {{"crackfx:plugin", "org.example.fx"}, {"crackfx:layers", "output: ..."}};
  options.frame = 7;
  options.pixelAspectRatio = 2.0;
  std::string path = dir + "/f.exr";
  ASSERT_TRUE(io::writeChannelsExrAtomic(path, channels, options).ok());

  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  std::vector<std::string> listed;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    listed.push_back(std::string(it.name()) + (it.channel().type == Imf::FLOAT ? "/f" : "/h"));
  }
  EXPECT_EQ(listed, (std::vector<std::string>{"A/h", "B/h", "G/h", "R/h", "Z/f", "motion.Y/f",
                                              "shadow.Y/h"}));
  EXPECT_EQ(header.compression(), Imf::ZIP_COMPRESSION);
  EXPECT_EQ(header.pixelAspectRatio(), 2.0f);
  EXPECT_EQ(header.typedAttribute<Imf::StringAttribute>("crackfx:plugin").value(),
            "org.example.fx");

  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.get_int_attribute("crackfx:frame"), 7);
  std::vector<float> all(std::size_t(3 * 2 * spec.nchannels));
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()));
  auto value = [&](const std::string& name, int x, int yFromTop) {
    int c = spec.channelindex(name);
    EXPECT_GE(c, 0) << name;
    return all[std::size_t((yFromTop * 3 + x) * spec.nchannels + c)];
  };
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      int fileRow = 1 - y;  // the file stores the top row first
      EXPECT_EQ(value("G", x, fileRow), float(Imath::half(images[0].at(x, y)[1])));
      EXPECT_EQ(value("Z", x, fileRow), images[1].at(x, y)[0]);  // float: exact
      EXPECT_EQ(value("motion.Y", x, fileRow), images[1].at(x, y)[1]);
      EXPECT_EQ(value("shadow.Y", x, fileRow), float(Imath::half(images[1].at(x, y)[2])));
    }
  }
  EXPECT_NE(value("Z", 0, 0), float(Imath::half(images[1].at(0, 1)[0])));  // half would round
}

// A channel given already as half samples is the same file, byte for byte, as the float
// channel the writer rounds to half itself; a half channel of another size is refused.
TEST_F(PassFileTest, HalfSamplesWriteTheFileTheirFloatsWould) {
  io::HalfSamples half;
  half.width = 3;
  half.height = 2;
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) half.bits.push_back(Imath::half(images[1].at(x, y)[2]).bits());
  }
  std::vector<io::ExrChannel> fromFloat = {
      {"R", &images[0], 0, false}, {"Z", &images[1], 0, true}, {"shadow.Y", &images[1], 2, false}};
  std::vector<io::ExrChannel> fromHalf = fromFloat;
  fromHalf[2] = {"shadow.Y", nullptr, 0, false, &half};
  io::ExrWriteOptions options;
  options.frame = 3;
  ASSERT_TRUE(io::writeChannelsExrAtomic(dir + "/float.exr", fromFloat, options).ok());
  ASSERT_TRUE(io::writeChannelsExrAtomic(dir + "/half.exr", fromHalf, options).ok());
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_FALSE(bytes(dir + "/float.exr").empty());
  EXPECT_EQ(bytes(dir + "/half.exr"), bytes(dir + "/float.exr"));

  half.bits.pop_back();
  Status s = io::writeChannelsExrAtomic(dir + "/short.exr", fromHalf, options);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("channel shadow.Y has no frame"), std::string::npos) << s.message();
}

using test::filesIn;

// (Files that are the same bytes in another process: test_cli's PassesTest.)
TEST_F(PassFileTest, NothingIsLeftOnFailure) {
  std::vector<io::ExrChannel> channels = {{"R", &images[0], 0, false}, {"Z", &images[1], 0, true}};
  io::ExrWriteOptions options;
  options.attributes = {{"crackfx:plugin", "org.example.fx"}};
  ASSERT_TRUE(io::writeChannelsExrAtomic(dir + "/a.exr", channels, options).ok());
  EXPECT_EQ(filesIn(dir), 1);

  channels.push_back({"R", &images[1], 1, false});
  Status status = io::writeChannelsExrAtomic(dir + "/c.exr", channels, options);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("channel R is given twice"), std::string::npos)
      << status.message();
  Image small(2, 2, 4, 0.0f);
  status = io::writeChannelsExrAtomic(
      dir + "/c.exr", {{"R", &images[0], 0, false}, {"G", &small, 1, false}}, options);
  ASSERT_FALSE(status.ok());
  status =
      io::writeChannelsExrAtomic(dir + "/missing/c.exr", {{"R", &images[0], 0, false}}, options);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("does not exist"), std::string::npos) << status.message();
  EXPECT_EQ(filesIn(dir), 1);  // no partial or temporary file
}

}  // namespace
}  // namespace crackfx::job
