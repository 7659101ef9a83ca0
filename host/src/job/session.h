// The C++ API the commands use (render, describe, demo): a host with its plug-ins, finding an
// effect, choosing its context, creating an instance with clip images, setting parameters and
// rendering frames to EXR files.
//
//   job::SessionOptions options;                 // threads, plug-in paths, UI
//   std::unique_ptr<job::Session> session;
//   job::Session::open(options, &session);
//   host::Plugin* plugin;  session->findPlugin(job::kCrackfxEffectId, &plugin);
//   std::string context;   session->chooseContext(*plugin, "", {"Source", "FrontMatte"}, &context);
//   std::unique_ptr<host::Instance> instance;
//   host::Instance::create(*plugin, context, project, {{"Source", source}, ...}, &instance);
//   job::applySettings(*instance, settings, firstFrame);   // or instance->param(..) directly
//   job::renderToFiles(*instance, frames, output, observer);
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "crackfx/status.h"
#include "ofx/host.h"
#include "ofx/instance.h"
#include "ofx/plugin.h"

namespace crackfx::job {

constexpr const char* kCrackfxEffectId = "org.crackfx.CartoonCrackShatter";

struct SessionOptions {
  int threads = 0;  // CPUs plug-ins may use; 0 (or more than it has): all this process may use
  std::vector<std::string> pluginPaths;  // bundles or folders, searched first (--plugin)
  bool standardPaths = true;             // then OFX_PLUGIN_PATH, /usr/OFX/Plugins, ../plugins
  std::string exeDir;                    // the folder of the crackfx executable
  host::HostUi* ui = nullptr;            // required
};

class Session {
 public:
  static Status open(const SessionOptions& options, std::unique_ptr<Session>* out);
  ~Session();

  host::HostRuntime& host() { return *host_; }
  host::PluginLibrary& library() { return *library_; }

  // The plug-in with identifier `id`, described (load + describe actions run). With an empty
  // id: the only plug-in of the --plugin paths, or crackfx's own effect.
  Status findPlugin(const std::string& id, host::Plugin** plugin);
  // Plug-ins found on the --plugin paths only.
  const std::vector<host::Plugin*>& explicitPlugins() const { return explicit_; }

  // The context to run `plugin` in: `requested` (a label such as "filter") when given, else
  // the first the plug-in supports of Filter (only Source given), General, Generator (no
  // clips given), whose clips include every name in `clipNames`.
  Status chooseContext(host::Plugin& plugin, const std::string& requested,
                       const std::vector<std::string>& clipNames, std::string* context);

 private:
  Session() = default;
  std::unique_ptr<host::HostRuntime> host_;
  std::unique_ptr<host::PluginLibrary> library_;
  std::vector<host::Plugin*> explicit_;
};

}  // namespace crackfx::job
