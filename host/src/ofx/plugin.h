// Plug-in binaries and the plug-ins inside them: finding NAME.ofx.bundle folders, dlopen, the
// OfxSetHost / OfxGetNumberOfPlugins / OfxGetPlugin entry points, and the load and describe
// actions (run once per plug-in, on first use).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "crackfx/status.h"
#include "ofxCore.h"

namespace crackfx::host {

class Effect;
class HostRuntime;
class PropertySet;

// One loaded NAME.ofx file (dlopen'ed with RTLD_LOCAL so plug-ins cannot clash with each
// other's symbols). Closed on destruction, after its plug-ins are unloaded.
class Binary {
 public:
  static Status open(const std::string& bundlePath, HostRuntime& host,
                     std::unique_ptr<Binary>* out);
  ~Binary();
  const std::string& bundlePath() const { return bundlePath_; }
  int pluginCount() const { return count_; }
  OfxPlugin* plugin(int index) const;

 private:
  Binary() = default;
  void* library_ = nullptr;
  std::string bundlePath_;
  int count_ = 0;
  OfxPlugin* (*getPlugin_)(int) = nullptr;
};

class Plugin {
 public:
  Plugin(const Binary* binary, OfxPlugin* ofx, HostRuntime& host);
  ~Plugin();
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;

  std::string id() const { return ofx_->pluginIdentifier ? ofx_->pluginIdentifier : ""; }
  unsigned versionMajor() const { return ofx_->pluginVersionMajor; }
  unsigned versionMinor() const { return ofx_->pluginVersionMinor; }
  std::string version() const;  // "major.minor"
  const std::string& bundlePath() const { return binary_->bundlePath(); }
  HostRuntime& host() const { return host_; }

  // kOfxActionLoad then kOfxActionDescribe, once; later calls return the first result.
  Status describe();
  Effect* descriptor() const { return descriptor_.get(); }
  std::string label() const;
  // The contexts the plug-in supports that this host runs, in the plug-in's order.
  std::vector<std::string> contexts() const;
  // kOfxImageEffectActionDescribeInContext, once per context.
  Status describeInContext(const std::string& context, Effect** out);

  // Calls the plug-in's main entry. A C++ exception escaping the plug-in is a fatal error.
  OfxStatus call(const char* action, const void* handle, PropertySet* inArgs, PropertySet* outArgs);
  // kOfxActionUnload, when loaded (instances must be gone).
  void unload();

 private:
  void showHeldError();
  const Binary* binary_;
  OfxPlugin* ofx_;
  HostRuntime& host_;
  bool described_ = false;
  bool loaded_ = false;
  Status describeStatus_;
  std::unique_ptr<Effect> descriptor_;
  std::map<std::string, std::unique_ptr<Effect>> contextDescriptors_;
};

// Every image effect plug-in found on a search path. As OFX hosts do, the first bundle found
// that holds an identifier wins: the same effect in a later bundle (another copy of it, e.g.
// one in /usr/OFX/Plugins and one beside crackfx) is not loaded but listed in ignoredCopies().
// Plug-ins of an image effect API version other than the one this host runs (1) are skipped,
// each with a note in problems().
class PluginLibrary {
 public:
  explicit PluginLibrary(HostRuntime& host) : host_(host) {}
  ~PluginLibrary();

  // OFX_PLUGIN_PATH (colon-separated), /usr/OFX/Plugins, then <exeDir>/../plugins.
  static std::vector<std::string> defaultSearchPath(const std::string& exeDir);

  // Adds a NAME.ofx.bundle, or every bundle under a folder, to the search order. With
  // `loadNow` the bundles are opened at once; otherwise only when a search reaches them, so
  // that a render does not open every plug-in installed. Bundles that fail to open are listed
  // in problems(). Fails only when `path` is not a folder (missing, or a plug-in binary given
  // instead of its bundle).
  Status add(const std::string& path, bool loadNow = true);
  // Every plug-in of every bundle added (opening those not opened yet).
  const std::vector<std::unique_ptr<Plugin>>& plugins();
  // The first plug-in with this identifier in search order (the highest version among those
  // of the first bundle that has it), opening bundles in order until one has it.
  Plugin* find(const std::string& id);
  // Bundles that could not be opened and plug-ins skipped, one sentence each.
  const std::vector<std::string>& problems() const { return problems_; }
  // Plug-ins not loaded because an earlier bundle on the search path holds the same identifier,
  // one sentence each naming both copies.
  const std::vector<std::string>& ignoredCopies() const { return ignoredCopies_; }

 private:
  void loadBundle(const std::string& bundlePath);
  // Whether `ofx` from `bundlePath` joins plugins_ (else the reason is noted).
  bool accept(const OfxPlugin* ofx, const std::string& bundlePath);
  void scanFolder(const std::string& folder, int depth, std::vector<std::string>* bundles);
  Plugin* findLoaded(const std::string& id) const;

  HostRuntime& host_;
  std::vector<std::unique_ptr<Binary>> binaries_;
  std::vector<std::unique_ptr<Plugin>> plugins_;
  std::vector<std::string> problems_;
  std::vector<std::string> ignoredCopies_;
  std::vector<std::string> seenBundles_;
  std::vector<std::string> pending_;  // bundles in search order, not opened yet
};

// "OfxStatFailed"... for messages.
const char* statusName(OfxStatus status);

}  // namespace crackfx::host
