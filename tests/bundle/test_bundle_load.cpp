// Loads the built CrackFX.ofx as a host would (dlopen, then the two entry points) and checks
// what it says about itself. Full host-driven tests live in tests/integration.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "ofxImageEffect.h"

namespace {

using GetNumberFn = int (*)(void);
using GetPluginFn = OfxPlugin* (*)(int);

class BundleLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    library_ = dlopen(CRACKFX_OFX_PATH, RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(library_, nullptr) << "dlopen " << CRACKFX_OFX_PATH << ": " << dlerror();
    getNumber_ = reinterpret_cast<GetNumberFn>(dlsym(library_, "OfxGetNumberOfPlugins"));
    getPlugin_ = reinterpret_cast<GetPluginFn>(dlsym(library_, "OfxGetPlugin"));
    ASSERT_NE(getNumber_, nullptr);
    ASSERT_NE(getPlugin_, nullptr);
  }
  void TearDown() override {
    if (library_ != nullptr) dlclose(library_);
  }

  void* library_ = nullptr;
  GetNumberFn getNumber_ = nullptr;
  GetPluginFn getPlugin_ = nullptr;
};

TEST_F(BundleLoad, DescribesOneImageEffect) {
  ASSERT_EQ(getNumber_(), 1);
  OfxPlugin* plugin = getPlugin_(0);
  ASSERT_NE(plugin, nullptr);
  EXPECT_STREQ(plugin->pluginApi, "OfxImageEffectPluginAPI");
  EXPECT_EQ(plugin->apiVersion, 1);
  EXPECT_STREQ(plugin->pluginIdentifier, "org.crackfx.CartoonCrackShatter");
  EXPECT_EQ(plugin->pluginVersionMajor, 1u);
  EXPECT_EQ(plugin->pluginVersionMinor, 0u);
  EXPECT_NE(plugin->setHost, nullptr);
  EXPECT_NE(plugin->mainEntry, nullptr);
}

TEST_F(BundleLoad, HasNoPluginBeyondTheFirst) {
  EXPECT_EQ(getPlugin_(1), nullptr);
  EXPECT_EQ(getPlugin_(-1), nullptr);
}

// OfxSetHost is optional in OFX; a host must cope with its absence (and we rely on setHost).
TEST_F(BundleLoad, DoesNotExportOfxSetHost) {
  EXPECT_EQ(dlsym(library_, "OfxSetHost"), nullptr);
}

// A host may unload the plug-in while TBB's worker threads, started in the background by the
// last render, still run: the plug-in (and so TBB) stays mapped after dlclose.
TEST_F(BundleLoad, StaysLoadedAfterTheHostClosesIt) {
  dlclose(library_);
  library_ = nullptr;
  void* again = dlopen(CRACKFX_OFX_PATH, RTLD_NOW | RTLD_LOCAL | RTLD_NOLOAD);
  EXPECT_NE(again, nullptr) << CRACKFX_OFX_PATH << " was unmapped by dlclose";
  if (again != nullptr) dlclose(again);
}

// A host that offers no suite at all: Load must fail cleanly, and later actions must not touch
// the missing suites.
const void* noSuite(OfxPropertySetHandle, const char*, int) {
  return nullptr;
}

TEST_F(BundleLoad, LoadFailsCleanlyWithoutRequiredSuites) {
  OfxPlugin* plugin = getPlugin_(0);
  ASSERT_NE(plugin, nullptr);
  OfxHost host{nullptr, noSuite};
  plugin->setHost(&host);
  EXPECT_EQ(plugin->mainEntry(kOfxActionLoad, nullptr, nullptr, nullptr), kOfxStatFailed);
  EXPECT_EQ(plugin->mainEntry(kOfxActionDescribe, nullptr, nullptr, nullptr), kOfxStatFailed);
  EXPECT_EQ(plugin->mainEntry(kOfxImageEffectActionRender, nullptr, nullptr, nullptr),
            kOfxStatFailed);
  EXPECT_EQ(plugin->mainEntry(kOfxActionUnload, nullptr, nullptr, nullptr), kOfxStatOK);
}

}  // namespace
