// Property sets through the C property suite, as plug-ins use them: types, dimensions, the
// status codes of the specification, and the host's own properties.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ofx/host.h"
#include "ofx/property_set.h"
#include "ofx/suites.h"
#include "ofxImageEffect.h"
#include "ofxOpenGLRender.h"
#include "ofxParametricParam.h"

namespace crackfx::host {
namespace {

class PropertySuiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    set.defineInt("count", 1, {7});
    set.defineDouble("size", 2, {1.5, 2.5});
    set.defineString("names", 0);  // variable dimension, starts unset
    set.definePointer("data");
    handle = set.handle();
  }
  const OfxPropertySuiteV1* suite = propertySuiteV1();
  PropertySet set{"test set"};
  OfxPropertySetHandle handle = nullptr;
};

TEST_F(PropertySuiteTest, ReadsDefaultsOfEachType) {
  int i = 0;
  double d[2] = {0, 0};
  void* p = &i;
  ASSERT_EQ(suite->propGetInt(handle, "count", 0, &i), kOfxStatOK);
  EXPECT_EQ(i, 7);
  ASSERT_EQ(suite->propGetDoubleN(handle, "size", 2, d), kOfxStatOK);
  EXPECT_EQ(d[0], 1.5);
  EXPECT_EQ(d[1], 2.5);
  ASSERT_EQ(suite->propGetPointer(handle, "data", 0, &p), kOfxStatOK);
  EXPECT_EQ(p, nullptr);
}

TEST_F(PropertySuiteTest, UnsetMultiValuedPropertyHasDimensionZero) {
  int dimension = -1;
  ASSERT_EQ(suite->propGetDimension(handle, "names", &dimension), kOfxStatOK);
  EXPECT_EQ(dimension, 0);
  char* value = nullptr;
  EXPECT_EQ(suite->propGetString(handle, "names", 0, &value), kOfxStatErrBadIndex);
}

TEST_F(PropertySuiteTest, VariableDimensionGrowsByAppending) {
  EXPECT_EQ(suite->propSetString(handle, "names", 0, "a"), kOfxStatOK);
  EXPECT_EQ(suite->propSetString(handle, "names", 1, "b"), kOfxStatOK);
  EXPECT_EQ(suite->propSetString(handle, "names", 3, "gap"), kOfxStatErrBadIndex);
  int dimension = 0;
  suite->propGetDimension(handle, "names", &dimension);
  EXPECT_EQ(dimension, 2);
  char* values[2] = {nullptr, nullptr};
  ASSERT_EQ(suite->propGetStringN(handle, "names", 2, values), kOfxStatOK);
  EXPECT_STREQ(values[0], "a");
  EXPECT_STREQ(values[1], "b");
}

TEST_F(PropertySuiteTest, FixedDimensionRejectsIndicesOutside) {
  EXPECT_EQ(suite->propSetDouble(handle, "size", 2, 3.0), kOfxStatErrBadIndex);
  EXPECT_EQ(suite->propSetDouble(handle, "size", -1, 3.0), kOfxStatErrBadIndex);
  double d = 0;
  EXPECT_EQ(suite->propGetDouble(handle, "size", 2, &d), kOfxStatErrBadIndex);
  int dimension = 0;
  suite->propGetDimension(handle, "size", &dimension);
  EXPECT_EQ(dimension, 2);
}

TEST_F(PropertySuiteTest, UnknownPropertiesAnswerErrUnknown) {
  int i = 0;
  EXPECT_EQ(suite->propGetInt(handle, "nope", 0, &i), kOfxStatErrUnknown);
  EXPECT_EQ(suite->propSetInt(handle, "nope", 0, 1), kOfxStatErrUnknown);
  EXPECT_EQ(suite->propGetDimension(handle, "nope", &i), kOfxStatErrUnknown);
  EXPECT_EQ(suite->propReset(handle, "nope"), kOfxStatErrUnknown);
}

// Int and double properties take and give either number type, as hosts on other libraries do
// (the Support library sets the double interact minimum size with propSetInt).
TEST_F(PropertySuiteTest, NumbersCrossBetweenIntAndDouble) {
  double d = 0;
  EXPECT_EQ(suite->propGetDouble(handle, "count", 0, &d), kOfxStatOK);
  EXPECT_EQ(d, 7.0);
  int i = 0;
  EXPECT_EQ(suite->propGetInt(handle, "size", 1, &i), kOfxStatOK);
  EXPECT_EQ(i, 3);  // 2.5 to the nearest int (half away from zero)
  EXPECT_EQ(suite->propSetInt(handle, "size", 0, 4), kOfxStatOK);
  EXPECT_EQ(set.doubleAt("size", 0), 4.0);  // stored as a double
  EXPECT_EQ(suite->propSetDouble(handle, "count", 0, 8.6), kOfxStatOK);
  EXPECT_EQ(set.intAt("count"), 9);  // stored as an int
  double both[2] = {0, 0};
  EXPECT_EQ(suite->propGetDoubleN(handle, "count", 1, both), kOfxStatOK);
  EXPECT_EQ(both[0], 9.0);
  const int ints[2] = {1, 2};
  EXPECT_EQ(suite->propSetIntN(handle, "size", 2, ints), kOfxStatOK);
  EXPECT_EQ(set.doubles("size"), (std::vector<double>{1.0, 2.0}));
  // The index rules still hold, and a double with no nearest int is refused.
  EXPECT_EQ(suite->propGetDouble(handle, "count", 1, &d), kOfxStatErrBadIndex);
  EXPECT_EQ(suite->propSetInt(handle, "size", 2, 1), kOfxStatErrBadIndex);
  EXPECT_EQ(suite->propSetDouble(handle, "count", 0, std::nan("")), kOfxStatErrValue);
  EXPECT_EQ(suite->propSetDouble(handle, "count", 0, 1e12), kOfxStatErrValue);
  set.setDoubles("size", {-3e10, 1.0});
  EXPECT_EQ(suite->propGetInt(handle, "size", 0, &i), kOfxStatErrValue);
  EXPECT_EQ(set.intAt("count"), 9);  // unchanged by the refused sets
}

TEST_F(PropertySuiteTest, StringsAndPointersDoNotConvert) {
  EXPECT_EQ(suite->propSetString(handle, "count", 0, "7"), kOfxStatErrValue);
  char* text = nullptr;
  EXPECT_EQ(suite->propGetString(handle, "size", 0, &text), kOfxStatErrValue);
  int i = 0;
  EXPECT_EQ(suite->propGetInt(handle, "names", 0, &i), kOfxStatErrValue);
  double d = 0;
  EXPECT_EQ(suite->propGetDouble(handle, "data", 0, &d), kOfxStatErrValue);
  EXPECT_EQ(suite->propSetPointer(handle, "count", 0, nullptr), kOfxStatErrValue);
}

TEST_F(PropertySuiteTest, ResetRestoresDefaults) {
  suite->propSetDouble(handle, "size", 1, 9.0);
  suite->propSetString(handle, "names", 0, "x");
  ASSERT_EQ(suite->propReset(handle, "size"), kOfxStatOK);
  ASSERT_EQ(suite->propReset(handle, "names"), kOfxStatOK);
  double d = 0;
  suite->propGetDouble(handle, "size", 1, &d);
  EXPECT_EQ(d, 2.5);
  int dimension = -1;
  suite->propGetDimension(handle, "names", &dimension);
  EXPECT_EQ(dimension, 0);
}

TEST_F(PropertySuiteTest, NullAndForeignHandlesAreBadHandles) {
  int i = 0;
  EXPECT_EQ(suite->propGetInt(nullptr, "count", 0, &i), kOfxStatErrBadHandle);
  int notASet[16] = {0};
  EXPECT_EQ(suite->propGetInt(reinterpret_cast<OfxPropertySetHandle>(notASet), "count", 0, &i),
            kOfxStatErrBadHandle);
}

TEST_F(PropertySuiteTest, StringsStayValidUntilChanged) {
  suite->propSetString(handle, "names", 0, "first");
  char* a = nullptr;
  suite->propGetString(handle, "names", 0, &a);
  char* b = nullptr;
  suite->propGetString(handle, "names", 0, &b);
  EXPECT_EQ(a, b);
  EXPECT_STREQ(a, "first");
}

class NullUi : public HostUi {
 public:
  void message(const std::string&, const std::string&, const std::string&) override {}
};

TEST(HostProperties, HoldEverythingSupportLibraryPluginsRead) {
  NullUi ui;
  HostRuntime host(&ui, 2);
  const OfxPropertySuiteV1* suite = propertySuiteV1();
  OfxPropertySetHandle props = host.ofxHost()->host;
  for (const char* name : {kOfxPropName,
                           kOfxPropLabel,
                           kOfxImageEffectHostPropIsBackground,
                           kOfxImageEffectPropSupportsOverlays,
                           kOfxImageEffectPropSupportsMultiResolution,
                           kOfxImageEffectPropSupportsTiles,
                           kOfxImageEffectPropTemporalClipAccess,
                           kOfxImageEffectPropSupportsMultipleClipDepths,
                           kOfxImageEffectPropSupportsMultipleClipPARs,
                           kOfxImageEffectPropSetableFrameRate,
                           kOfxImageEffectPropSetableFielding,
                           kOfxParamHostPropSupportsCustomInteract,
                           kOfxParamHostPropSupportsStringAnimation,
                           kOfxParamHostPropSupportsChoiceAnimation,
                           kOfxParamHostPropSupportsBooleanAnimation,
                           kOfxParamHostPropSupportsCustomAnimation,
                           kOfxParamHostPropMaxParameters,
                           kOfxParamHostPropMaxPages,
                           kOfxParamHostPropPageRowColumnCount,
                           kOfxImageEffectPropSupportedComponents,
                           kOfxImageEffectPropSupportedContexts,
                           kOfxImageEffectPropSupportedPixelDepths}) {
    int dimension = 0;
    EXPECT_EQ(suite->propGetDimension(props, name, &dimension), kOfxStatOK) << name;
    EXPECT_GT(dimension, 0) << name;
  }
  int value = -1;
  suite->propGetInt(props, kOfxImageEffectHostPropIsBackground, 0, &value);
  EXPECT_EQ(value, 1);
  suite->propGetInt(props, kOfxImageEffectPropSupportsOverlays, 0, &value);
  EXPECT_EQ(value, 0);
  char* name = nullptr;
  suite->propGetString(props, kOfxPropName, 0, &name);
  EXPECT_STREQ(name, "org.crackfx.host");
}

TEST(HostSuites, FetchSuiteServesTheSuitesAndNullOtherwise) {
  NullUi ui;
  HostRuntime host(&ui, 1);
  OfxHost* ofx = host.ofxHost();
  struct Wanted {
    const char* name;
    int version;
  };
  for (Wanted w : {Wanted{kOfxPropertySuite, 1},
                   {kOfxImageEffectSuite, 1},
                   {kOfxParameterSuite, 1},
                   {kOfxMemorySuite, 1},
                   {kOfxMultiThreadSuite, 1},
                   {kOfxMessageSuite, 1},
                   {kOfxMessageSuite, 2},
                   {kOfxProgressSuite, 1},
                   {kOfxProgressSuite, 2},
                   {kOfxTimeLineSuite, 1}}) {
    EXPECT_NE(ofx->fetchSuite(ofx->host, w.name, w.version), nullptr)
        << w.name << " v" << w.version;
  }
  EXPECT_EQ(ofx->fetchSuite(ofx->host, kOfxPropertySuite, 2), nullptr);
  EXPECT_EQ(ofx->fetchSuite(ofx->host, kOfxMessageSuite, 3), nullptr);
  EXPECT_EQ(ofx->fetchSuite(ofx->host, kOfxParametricParameterSuite, 1), nullptr);
  EXPECT_EQ(ofx->fetchSuite(ofx->host, kOfxOpenGLRenderSuite, 1), nullptr);
  EXPECT_EQ(ofx->fetchSuite(ofx->host, kOfxInteractSuite, 1), nullptr);
  EXPECT_EQ(ofx->fetchSuite(ofx->host, "NoSuchSuite", 1), nullptr);
  EXPECT_EQ(ofx->fetchSuite(ofx->host, nullptr, 1), nullptr);
  // The same pointer every time (the specification's promise).
  EXPECT_EQ(ofx->fetchSuite(ofx->host, kOfxPropertySuite, 1),
            ofx->fetchSuite(ofx->host, kOfxPropertySuite, 1));
}

}  // namespace
}  // namespace crackfx::host
