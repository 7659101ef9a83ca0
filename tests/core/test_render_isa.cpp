// The Embree device's instruction set: AVX2 unless CRACKFX_EMBREE_ISA says otherwise, so that
// farm nodes of one x86-64 generation (AVX2 or AVX-512) trace the same bits; bad values fail
// with a message naming the variable. Embree 3 cannot report its ISA directly, but its native
// packet width tells AVX-512 (16), AVX/AVX2 (8) and SSE (4) apart.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render_bvh.h"

namespace crackfx::render {
namespace {

TEST(RenderIsa, UnsetMeansAvx2WithAFallback) {
  std::string config;
  bool fallback = false;
  ASSERT_TRUE(embreeIsaConfig(nullptr, config, fallback).ok());
  EXPECT_EQ(config, "isa=avx2");
  EXPECT_TRUE(fallback);
  ASSERT_TRUE(embreeIsaConfig("", config, fallback).ok());
  EXPECT_EQ(config, "isa=avx2");
}

TEST(RenderIsa, ExplicitValuesAreTakenAsGiven) {
  std::string config;
  bool fallback = true;
  ASSERT_TRUE(embreeIsaConfig("avx512", config, fallback).ok());
  EXPECT_EQ(config, "isa=avx512");
  EXPECT_FALSE(fallback);
  ASSERT_TRUE(embreeIsaConfig("sse4.2", config, fallback).ok());
  EXPECT_EQ(config, "isa=sse4.2");
  ASSERT_TRUE(embreeIsaConfig("native", config, fallback).ok());
  EXPECT_EQ(config, "");
}

// Embree itself reads an unknown ISA name as SSE2 without a word: we refuse it instead.
TEST(RenderIsa, UnknownValuesFailNamingTheVariable) {
  std::string config;
  bool fallback = false;
  const Status s = embreeIsaConfig("avx3", config, fallback);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("CRACKFX_EMBREE_ISA is \"avx3\""), std::string::npos);
  EXPECT_NE(s.message().find("avx2"), std::string::npos);
}

TEST(RenderIsa, DevicesReportTheIsaAskedFor) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
  EXPECT_EQ(embreeNativePacketWidth("isa=avx2"), 8);
  EXPECT_EQ(embreeNativePacketWidth("isa=sse4.2"), 4);
}

// The renderer's own device: AVX2 (packet width 8) even on an AVX-512 machine.
TEST(RenderIsa, TheRenderersDeviceUsesAvx2ByDefault) {
  const char* setting = std::getenv("CRACKFX_EMBREE_ISA");
  if (setting != nullptr && *setting != '\0') GTEST_SKIP() << "CRACKFX_EMBREE_ISA is set";
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
  const EmbreeDeviceInfo& info = embreeDeviceInfo();
  EXPECT_TRUE(info.error.empty()) << info.error;
  EXPECT_EQ(info.config, "isa=avx2");
  EXPECT_EQ(info.nativePacketWidth, 8);
}

}  // namespace
}  // namespace crackfx::render
