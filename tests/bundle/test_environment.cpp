// What the plug-in takes from the environment: CRACKFX_EMBREE_ISA becomes the ray tracer's
// setting (core itself reads no environment).
#include <gtest/gtest.h>

#include "environment.h"

namespace crackfx::ofx {
namespace {

TEST(Environment, UnsetOrEmptyIsaMeansAvx2) {
  RayTracerIsa isa = RayTracerIsa::Native;
  ASSERT_TRUE(rayTracerIsaSetting(nullptr, isa).ok());
  EXPECT_EQ(isa, RayTracerIsa::Avx2);
  isa = RayTracerIsa::Native;
  ASSERT_TRUE(rayTracerIsaSetting("", isa).ok());
  EXPECT_EQ(isa, RayTracerIsa::Avx2);
}

TEST(Environment, IsaNamesAreTakenAsGiven) {
  RayTracerIsa isa = RayTracerIsa::Avx2;
  ASSERT_TRUE(rayTracerIsaSetting("avx512", isa).ok());
  EXPECT_EQ(isa, RayTracerIsa::Avx512);
  ASSERT_TRUE(rayTracerIsaSetting("sse4.2", isa).ok());
  EXPECT_EQ(isa, RayTracerIsa::Sse42);
  ASSERT_TRUE(rayTracerIsaSetting("native", isa).ok());
  EXPECT_EQ(isa, RayTracerIsa::Native);
}

TEST(Environment, AnUnknownIsaFailsNamingTheVariableAndItsValues) {
  RayTracerIsa isa = RayTracerIsa::Avx2;
  const Status s = rayTracerIsaSetting("avx3", isa);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("CRACKFX_EMBREE_ISA is \"avx3\""), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("avx2 (the default)"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace crackfx::ofx
