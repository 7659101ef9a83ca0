// The Embree device's instruction set: AVX2 unless RenderParams::isa says otherwise, so that farm
// nodes of one x86-64 generation (AVX2 or AVX-512) trace the same bits; core reads no
// environment (the plug-in maps CRACKFX_EMBREE_ISA to the setting). Embree 3 cannot report its
// ISA directly, but its native packet width tells AVX-512 (16), AVX/AVX2 (8) and SSE (4) apart.
#include <gtest/gtest.h>

#include "render/render_bvh.h"

namespace crackfx::render {
namespace {

TEST(RenderIsa, TheDefaultIsAvx2WithAFallback) {
  EXPECT_EQ(RenderParams{}.isa, RayTracerIsa::Avx2);
  std::string config;
  bool fallback = false;
  embreeIsaConfig(RayTracerIsa::Avx2, config, fallback);
  EXPECT_EQ(config, "isa=avx2");
  EXPECT_TRUE(fallback);
}

TEST(RenderIsa, OtherSettingsAreTakenAsGiven) {
  std::string config;
  bool fallback = true;
  embreeIsaConfig(RayTracerIsa::Avx512, config, fallback);
  EXPECT_EQ(config, "isa=avx512");
  EXPECT_FALSE(fallback);
  embreeIsaConfig(RayTracerIsa::Sse42, config, fallback);
  EXPECT_EQ(config, "isa=sse4.2");
  embreeIsaConfig(RayTracerIsa::Native, config, fallback);
  EXPECT_EQ(config, "");
}

// Embree itself reads an unknown ISA name as SSE2 without a word: names are checked first.
TEST(RenderIsa, NamesRoundTripAndUnknownNamesAreRefused) {
  for (RayTracerIsa isa : {RayTracerIsa::Avx2, RayTracerIsa::Native, RayTracerIsa::Avx512,
                           RayTracerIsa::Avx, RayTracerIsa::Sse42, RayTracerIsa::Sse2}) {
    RayTracerIsa back = RayTracerIsa::Native;
    ASSERT_TRUE(rayTracerIsaFromName(rayTracerIsaName(isa), back)) << rayTracerIsaName(isa);
    EXPECT_EQ(back, isa);
  }
  RayTracerIsa isa = RayTracerIsa::Sse2;
  EXPECT_FALSE(rayTracerIsaFromName("avx3", isa));
  EXPECT_FALSE(rayTracerIsaFromName("", isa));
  EXPECT_EQ(isa, RayTracerIsa::Sse2);
}

// These need an AVX2 CPU (every farm node the effect is built for): they fail, saying so, on
// one without it rather than pass by skipping.
TEST(RenderIsa, DevicesReportTheIsaAskedFor) {
  ASSERT_TRUE(__builtin_cpu_supports("avx2")) << "this test needs a CPU with AVX2";
  EXPECT_EQ(embreeNativePacketWidth("isa=avx2"), 8);
  EXPECT_EQ(embreeNativePacketWidth("isa=sse4.2"), 4);
}

// The renderer's default device: AVX2 (packet width 8) even on an AVX-512 machine, whatever the
// environment holds.
TEST(RenderIsa, TheRenderersDefaultDeviceUsesAvx2) {
  ASSERT_TRUE(__builtin_cpu_supports("avx2")) << "this test needs a CPU with AVX2";
  const EmbreeDeviceInfo& info = embreeDeviceInfo(RayTracerIsa::Avx2);
  EXPECT_TRUE(info.error.empty()) << info.error;
  EXPECT_EQ(info.config, "isa=avx2");
  EXPECT_EQ(info.nativePacketWidth, 8);
  EXPECT_EQ(embreeDeviceInfo(RayTracerIsa::Sse42).nativePacketWidth, 4);
}

}  // namespace
}  // namespace crackfx::render
