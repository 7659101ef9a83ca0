// Parameter animation: keys, interpolation (doubles, integers, 2D, colours), stepping
// (booleans, choices, strings), slopes and integrals, key indices; through the C parameter
// suite as plug-ins call it.
#include <gtest/gtest.h>

#include <memory>

#include "ofx/animation.h"
#include "ofx/param.h"
#include "ofx/suites.h"

namespace crackfx::host {
namespace {

TEST(AnimationCurve, InterpolatesLinearlyAndHoldsOutsideTheKeys) {
  AnimationCurve curve;
  curve.setKey(10.0, {{0.0}, ""});
  curve.setKey(20.0, {{5.0}, ""});
  EXPECT_EQ(curve.valueAt(15.0, Interpolation::Linear).numbers[0], 2.5);
  EXPECT_EQ(curve.valueAt(1.0, Interpolation::Linear).numbers[0], 0.0);
  EXPECT_EQ(curve.valueAt(99.0, Interpolation::Linear).numbers[0], 5.0);
  EXPECT_EQ(curve.valueAt(12.0, Interpolation::LinearRounded).numbers[0], 1.0);  // 1.0
  EXPECT_EQ(curve.valueAt(13.0, Interpolation::LinearRounded).numbers[0], 2.0);  // 1.5 rounds up
  EXPECT_EQ(curve.valueAt(19.9, Interpolation::Step).numbers[0], 0.0);
  EXPECT_EQ(curve.valueAt(20.0, Interpolation::Step).numbers[0], 5.0);
}

TEST(AnimationCurve, ReplacesAKeyAtTheSameTime) {
  AnimationCurve curve;
  curve.setKey(3.0, {{1.0}, ""});
  curve.setKey(3.0, {{2.0}, ""});
  EXPECT_EQ(curve.numKeys(), 1);
  EXPECT_EQ(curve.valueAt(3.0, Interpolation::Linear).numbers[0], 2.0);
}

TEST(AnimationCurve, SlopeAndIntegralAreExactForLinearKeys) {
  AnimationCurve curve;
  curve.setKey(0.0, {{0.0, 10.0}, ""});
  curve.setKey(10.0, {{10.0, 10.0}, ""});
  std::vector<double> slope = curve.derivativeAt(5.0, Interpolation::Linear);
  EXPECT_DOUBLE_EQ(slope[0], 1.0);
  EXPECT_DOUBLE_EQ(slope[1], 0.0);
  EXPECT_DOUBLE_EQ(curve.derivativeAt(20.0, Interpolation::Linear)[0], 0.0);
  // Integral of t over [0, 10] is 50; after the last key the value holds at 10.
  std::vector<double> area = curve.integral(0.0, 10.0, Interpolation::Linear);
  EXPECT_DOUBLE_EQ(area[0], 50.0);
  EXPECT_DOUBLE_EQ(area[1], 100.0);
  EXPECT_DOUBLE_EQ(curve.integral(0.0, 12.0, Interpolation::Linear)[0], 70.0);
  EXPECT_DOUBLE_EQ(curve.integral(-2.0, 0.0, Interpolation::Linear)[0], 0.0);
  EXPECT_DOUBLE_EQ(curve.integral(10.0, 0.0, Interpolation::Linear)[0], -50.0);
  EXPECT_DOUBLE_EQ(curve.integral(2.0, 4.0, Interpolation::Step)[0], 0.0);
}

TEST(AnimationCurve, FindsKeysByTimeAndDirection) {
  AnimationCurve curve;
  for (double t : {5.0, 1.0, 9.0}) curve.setKey(t, {{t}, ""});
  double time = 0;
  ASSERT_TRUE(curve.keyTime(0, &time));
  EXPECT_EQ(time, 1.0);
  ASSERT_TRUE(curve.keyTime(2, &time));
  EXPECT_EQ(time, 9.0);
  EXPECT_FALSE(curve.keyTime(3, &time));
  int index = -1;
  EXPECT_TRUE(curve.keyIndex(5.0, 0, &index));
  EXPECT_EQ(index, 1);
  EXPECT_FALSE(curve.keyIndex(4.0, 0, &index));
  EXPECT_TRUE(curve.keyIndex(5.0, -1, &index));
  EXPECT_EQ(index, 0);
  EXPECT_TRUE(curve.keyIndex(5.0, 1, &index));
  EXPECT_EQ(index, 2);
  EXPECT_FALSE(curve.keyIndex(1.0, -1, &index));
  EXPECT_FALSE(curve.keyIndex(9.0, 1, &index));
}

// Parameters defined and used through the C suite, on an instance copy of a descriptor set.
class ParamSuiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    OfxPropertySetHandle props = nullptr;
    for (auto [type, name] :
         {std::pair{kOfxParamTypeDouble, "amount"}, std::pair{kOfxParamTypeInteger, "count"},
          std::pair{kOfxParamTypeBoolean, "enabled"}, std::pair{kOfxParamTypeChoice, "mode"},
          std::pair{kOfxParamTypeDouble2D, "centre"}, std::pair{kOfxParamTypeRGBA, "tint"},
          std::pair{kOfxParamTypeString, "label"}, std::pair{kOfxParamTypePushButton, "reset"}}) {
      ASSERT_EQ(suite->paramDefine(descriptor.handle(), type, name, &props), kOfxStatOK);
    }
    props = descriptor.find("amount")->props().handle();
    propertySuiteV1()->propSetDouble(props, kOfxParamPropDefault, 0, 0.25);
    instance = std::make_unique<ParamSet>(descriptor, true);
    instance->find("amount")->setClock(&now);
  }
  OfxParamHandle get(const char* name) {
    OfxParamHandle handle = nullptr;
    EXPECT_EQ(suite->paramGetHandle(instance->handle(), name, &handle, nullptr), kOfxStatOK);
    return handle;
  }
  const OfxParameterSuiteV1* suite = parameterSuiteV1();
  ParamSet descriptor;
  std::unique_ptr<ParamSet> instance;
  double now = 1.0;
};

TEST_F(ParamSuiteTest, DefinesOnceAndRejectsUnknownTypes) {
  OfxPropertySetHandle props = nullptr;
  EXPECT_EQ(suite->paramDefine(descriptor.handle(), kOfxParamTypeDouble, "amount", &props),
            kOfxStatErrExists);
  EXPECT_EQ(suite->paramDefine(descriptor.handle(), "OfxParamTypeBogus", "x", &props),
            kOfxStatErrUnknown);
  OfxParamHandle handle = nullptr;
  EXPECT_EQ(suite->paramGetHandle(instance->handle(), "missing", &handle, nullptr),
            kOfxStatErrUnknown);
}

// OFX 1.5 makes the interact minimum size double x 2 (the preferred size stays int x 2);
// Support-library plug-ins read it with propGetDouble and set it with propSetInt.
TEST_F(ParamSuiteTest, InteractSizesHaveTheTypesOfTheSpecification) {
  const OfxPropertySuiteV1* props = propertySuiteV1();
  OfxPropertySetHandle amount = descriptor.find("amount")->props().handle();
  double size[2] = {0, 0};
  ASSERT_EQ(props->propGetDoubleN(amount, kOfxParamPropInteractMinimumSize, 2, size), kOfxStatOK);
  EXPECT_EQ(size[0], 10.0);
  EXPECT_EQ(size[1], 10.0);
  EXPECT_EQ(props->propSetInt(amount, kOfxParamPropInteractMinimumSize, 1, 24), kOfxStatOK);
  EXPECT_EQ(descriptor.find("amount")->props().doubles(kOfxParamPropInteractMinimumSize),
            (std::vector<double>{10.0, 24.0}));
  int preferred[2] = {0, 0};
  ASSERT_EQ(props->propGetIntN(amount, kOfxParamPropInteractPreferedSize, 2, preferred),
            kOfxStatOK);
  EXPECT_EQ(preferred[1], 10);
  EXPECT_EQ(descriptor.find("amount")->props().intAt(kOfxParamPropInteractPreferedSize, 1), 10);
}

// The specification's Animation section: numbers and colours animate by default; booleans,
// choices, strings and custom parameters, which this host can animate, do not unless the
// plug-in says so; groups, pages and buttons have no value to animate.
TEST_F(ParamSuiteTest, OnlyNumbersAndColoursAnimateByDefault) {
  OfxPropertySetHandle props = nullptr;
  ASSERT_EQ(suite->paramDefine(descriptor.handle(), kOfxParamTypeCustom, "blob", &props),
            kOfxStatOK);
  ASSERT_EQ(suite->paramDefine(descriptor.handle(), kOfxParamTypeInteger3D, "cell", &props),
            kOfxStatOK);
  for (const char* name : {"amount", "count", "centre", "tint", "cell"}) {
    EXPECT_EQ(descriptor.find(name)->props().intAt(kOfxParamPropAnimates, 0, -1), 1) << name;
  }
  for (const char* name : {"enabled", "mode", "label", "blob"}) {
    EXPECT_EQ(descriptor.find(name)->props().intAt(kOfxParamPropAnimates, 0, -1), 0) << name;
  }
  EXPECT_FALSE(descriptor.find("reset")->props().has(kOfxParamPropAnimates));
  // A plug-in may still ask for animation; the instance keeps what its descriptor said.
  propertySuiteV1()->propSetInt(descriptor.find("mode")->props().handle(), kOfxParamPropAnimates, 0,
                                1);
  ParamSet copy(descriptor, true);
  EXPECT_EQ(copy.find("mode")->props().intAt(kOfxParamPropAnimates), 1);
  EXPECT_EQ(copy.find("enabled")->props().intAt(kOfxParamPropAnimates), 0);
}

TEST_F(ParamSuiteTest, InstanceStartsAtTheDefault) {
  double v = 0;
  ASSERT_EQ(suite->paramGetValue(get("amount"), &v), kOfxStatOK);
  EXPECT_EQ(v, 0.25);
}

TEST_F(ParamSuiteTest, DoublesInterpolateBetweenKeys) {
  OfxParamHandle amount = get("amount");
  ASSERT_EQ(suite->paramSetValueAtTime(amount, 1.0, 0.0), kOfxStatOK);
  ASSERT_EQ(suite->paramSetValueAtTime(amount, 5.0, 2.0), kOfxStatOK);
  double v = -1;
  suite->paramGetValueAtTime(amount, 2.0, &v);
  EXPECT_DOUBLE_EQ(v, 0.5);
  now = 3.0;  // paramGetValue answers at the instance's current time
  suite->paramGetValue(amount, &v);
  EXPECT_DOUBLE_EQ(v, 1.0);
  double slope = 0, area = 0;
  ASSERT_EQ(suite->paramGetDerivative(amount, 2.0, &slope), kOfxStatOK);
  EXPECT_DOUBLE_EQ(slope, 0.5);
  ASSERT_EQ(suite->paramGetIntegral(amount, 1.0, 5.0, &area), kOfxStatOK);
  EXPECT_DOUBLE_EQ(area, 4.0);
  unsigned keys = 0;
  suite->paramGetNumKeys(amount, &keys);
  EXPECT_EQ(keys, 2u);
  int animating = 0;
  propertySuiteV1()->propGetInt(instance->find("amount")->props().handle(),
                                kOfxParamPropIsAnimating, 0, &animating);
  EXPECT_EQ(animating, 1);
}

TEST_F(ParamSuiteTest, IntegersInterpolateAndRound) {
  OfxParamHandle count = get("count");
  suite->paramSetValueAtTime(count, 0.0, 0);
  suite->paramSetValueAtTime(count, 4.0, 10);
  int v = -1;
  suite->paramGetValueAtTime(count, 1.0, &v);  // 2.5 rounds to 3
  EXPECT_EQ(v, 3);
  double slope = 0;
  EXPECT_EQ(suite->paramGetDerivative(count, 1.0, &slope), kOfxStatErrBadHandle);
}

TEST_F(ParamSuiteTest, BooleansAndChoicesStep) {
  OfxParamHandle enabled = get("enabled"), mode = get("mode");
  suite->paramSetValueAtTime(enabled, 1.0, 0);
  suite->paramSetValueAtTime(enabled, 10.0, 1);
  suite->paramSetValueAtTime(mode, 1.0, 0);
  suite->paramSetValueAtTime(mode, 10.0, 2);
  int b = -1, c = -1;
  suite->paramGetValueAtTime(enabled, 9.9, &b);
  suite->paramGetValueAtTime(mode, 9.9, &c);
  EXPECT_EQ(b, 0);
  EXPECT_EQ(c, 0);
  suite->paramGetValueAtTime(enabled, 10.0, &b);
  suite->paramGetValueAtTime(mode, 10.0, &c);
  EXPECT_EQ(b, 1);
  EXPECT_EQ(c, 2);
}

TEST_F(ParamSuiteTest, MultiComponentValuesInterpolatePerComponent) {
  OfxParamHandle centre = get("centre"), tint = get("tint");
  suite->paramSetValueAtTime(centre, 0.0, 0.0, 100.0);
  suite->paramSetValueAtTime(centre, 10.0, 10.0, 0.0);
  suite->paramSetValueAtTime(tint, 0.0, 0.0, 0.0, 0.0, 1.0);
  suite->paramSetValueAtTime(tint, 2.0, 1.0, 0.5, 0.25, 1.0);
  double x = 0, y = 0, r = 0, g = 0, b = 0, a = 0;
  suite->paramGetValueAtTime(centre, 2.5, &x, &y);
  EXPECT_DOUBLE_EQ(x, 2.5);
  EXPECT_DOUBLE_EQ(y, 75.0);
  suite->paramGetValueAtTime(tint, 1.0, &r, &g, &b, &a);
  EXPECT_DOUBLE_EQ(r, 0.5);
  EXPECT_DOUBLE_EQ(g, 0.25);
  EXPECT_DOUBLE_EQ(b, 0.125);
  EXPECT_DOUBLE_EQ(a, 1.0);
}

TEST_F(ParamSuiteTest, StringsStepAndStayReadable) {
  OfxParamHandle label = get("label");
  suite->paramSetValueAtTime(label, 1.0, "first");
  suite->paramSetValueAtTime(label, 5.0, "second");
  const char* text = nullptr;
  suite->paramGetValueAtTime(label, 4.0, &text);
  EXPECT_STREQ(text, "first");
  suite->paramGetValueAtTime(label, 5.0, &text);
  EXPECT_STREQ(text, "second");
  suite->paramGetValueAtTime(label, 0.0, &text);  // before the first key: the first key
  EXPECT_STREQ(text, "first");
}

TEST_F(ParamSuiteTest, KeyIndicesAndDeletion) {
  OfxParamHandle amount = get("amount");
  suite->paramSetValueAtTime(amount, 2.0, 1.0);
  suite->paramSetValueAtTime(amount, 8.0, 3.0);
  int index = -2;
  EXPECT_EQ(suite->paramGetKeyIndex(amount, 8.0, 0, &index), kOfxStatOK);
  EXPECT_EQ(index, 1);
  EXPECT_EQ(suite->paramGetKeyIndex(amount, 5.0, 0, &index), kOfxStatFailed);
  EXPECT_EQ(index, -1);
  EXPECT_EQ(suite->paramGetKeyIndex(amount, 5.0, -1, &index), kOfxStatOK);
  EXPECT_EQ(index, 0);
  OfxTime t = 0;
  EXPECT_EQ(suite->paramGetKeyTime(amount, 1, &t), kOfxStatOK);
  EXPECT_EQ(t, 8.0);
  EXPECT_EQ(suite->paramGetKeyTime(amount, 2, &t), kOfxStatErrBadIndex);
  EXPECT_EQ(suite->paramDeleteKey(amount, 5.0), kOfxStatErrBadIndex);
  EXPECT_EQ(suite->paramDeleteKey(amount, 2.0), kOfxStatOK);
  EXPECT_EQ(suite->paramDeleteAllKeys(amount), kOfxStatOK);
  unsigned keys = 9;
  suite->paramGetNumKeys(amount, &keys);
  EXPECT_EQ(keys, 0u);
  double v = 0;
  suite->paramGetValueAtTime(amount, 100.0, &v);  // the last value held becomes static
  EXPECT_EQ(v, 3.0);
}

TEST_F(ParamSuiteTest, ButtonsHaveNoValue) {
  int v = 0;
  EXPECT_EQ(suite->paramGetValue(get("reset"), &v), kOfxStatErrBadHandle);
}

}  // namespace
}  // namespace crackfx::host
