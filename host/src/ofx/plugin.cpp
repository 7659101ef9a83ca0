#include "ofx/plugin.h"

#include <dirent.h>
#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>

#include "ofx/effect.h"
#include "ofx/host.h"
#include "ofxImageEffect.h"
#include "ofxMessage.h"

namespace crackfx::host {
namespace {

bool isDirectory(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string bundleName(const std::string& bundlePath) {
  std::string path = bundlePath;
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  auto slash = path.rfind('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  return base.substr(0, base.size() - std::string(".ofx.bundle").size());
}

std::string canonical(const std::string& path) {
  char* real = ::realpath(path.c_str(), nullptr);
  if (!real) return path;
  std::string out = real;
  std::free(real);
  return out;
}

}  // namespace

const char* statusName(OfxStatus status) {
  switch (status) {
    case kOfxStatOK:
      return "kOfxStatOK";
    case kOfxStatFailed:
      return "kOfxStatFailed";
    case kOfxStatErrFatal:
      return "kOfxStatErrFatal";
    case kOfxStatErrUnknown:
      return "kOfxStatErrUnknown";
    case kOfxStatErrMissingHostFeature:
      return "kOfxStatErrMissingHostFeature";
    case kOfxStatErrUnsupported:
      return "kOfxStatErrUnsupported";
    case kOfxStatErrExists:
      return "kOfxStatErrExists";
    case kOfxStatErrFormat:
      return "kOfxStatErrFormat";
    case kOfxStatErrMemory:
      return "kOfxStatErrMemory";
    case kOfxStatErrBadHandle:
      return "kOfxStatErrBadHandle";
    case kOfxStatErrBadIndex:
      return "kOfxStatErrBadIndex";
    case kOfxStatErrValue:
      return "kOfxStatErrValue";
    case kOfxStatReplyYes:
      return "kOfxStatReplyYes";
    case kOfxStatReplyNo:
      return "kOfxStatReplyNo";
    case kOfxStatReplyDefault:
      return "kOfxStatReplyDefault";
    case kOfxStatErrImageFormat:
      return "kOfxStatErrImageFormat";
    default:
      return "an unknown status";
  }
}

// ---- Binary --------------------------------------------------------------------------------

Status Binary::open(const std::string& bundlePath, HostRuntime& host,
                    std::unique_ptr<Binary>* out) {
  std::string name = bundleName(bundlePath);
  std::string file = bundlePath + "/Contents/Linux-x86-64/" + name + ".ofx";
  struct stat st;
  if (::stat(file.c_str(), &st) != 0) {
    return Status::error("plug-in bundle '" + bundlePath + "' has no " + "Contents/Linux-x86-64/" +
                         name + ".ofx; it is not built for Linux x86-64");
  }
  void* library = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    const char* why = ::dlerror();
    return Status::error("cannot load plug-in '" + file + "': " + (why ? why : "dlopen failed"));
  }
  std::unique_ptr<Binary> binary(new Binary());
  binary->library_ = library;
  binary->bundlePath_ = bundlePath;
  auto getCount = reinterpret_cast<int (*)()>(::dlsym(library, "OfxGetNumberOfPlugins"));
  binary->getPlugin_ = reinterpret_cast<OfxPlugin* (*)(int)>(::dlsym(library, "OfxGetPlugin"));
  if (!getCount || !binary->getPlugin_) {
    return Status::error("'" + file + "' is not an OFX plug-in: it does not export " +
                         "OfxGetNumberOfPlugins and OfxGetPlugin");
  }
  // Optional (OFX 1.4): the host is offered before anything else; kOfxStatFailed means no.
  auto setHost = reinterpret_cast<OfxStatus (*)(const OfxHost*)>(::dlsym(library, "OfxSetHost"));
  if (setHost) {
    OfxStatus status = setHost(host.ofxHost());
    if (status != kOfxStatOK && status != kOfxStatReplyDefault) {
      return Status::error("plug-in '" + file + "' refused this host (OfxSetHost returned " +
                           statusName(status) + ")");
    }
  }
  binary->count_ = std::max(0, getCount());
  *out = std::move(binary);
  return Status::success();
}

Binary::~Binary() {
  if (library_) ::dlclose(library_);
}

OfxPlugin* Binary::plugin(int index) const {
  return getPlugin_(index);
}

// ---- Plugin --------------------------------------------------------------------------------

Plugin::Plugin(const Binary* binary, OfxPlugin* ofx, HostRuntime& host)
    : binary_(binary), ofx_(ofx), host_(host) {}

Plugin::~Plugin() {
  unload();
}

std::string Plugin::version() const {
  return std::to_string(versionMajor()) + "." + std::to_string(versionMinor());
}

OfxStatus Plugin::call(const char* action, const void* handle, PropertySet* inArgs,
                       PropertySet* outArgs) {
  if (!ofx_->mainEntry) return kOfxStatErrFatal;
  try {
    return ofx_->mainEntry(action, handle, inArgs ? inArgs->handle() : nullptr,
                           outArgs ? outArgs->handle() : nullptr);
  } catch (...) {
    return kOfxStatErrFatal;
  }
}

Status Plugin::describe() {
  if (described_) return describeStatus_;
  described_ = true;
  auto fail = [&](const std::string& what, OfxStatus status) {
    std::string message =
        "plug-in " + id() + " failed to " + what + " (" + statusName(status) + ")";
    std::string said = host_.takeLastError();
    if (!said.empty()) message += ": " + said;
    describeStatus_ = Status::error(message);
    return describeStatus_;
  };
  if (ofx_->setHost) ofx_->setHost(host_.ofxHost());
  OfxStatus status = call(kOfxActionLoad, nullptr, nullptr, nullptr);
  if (status != kOfxStatOK && status != kOfxStatReplyDefault) return fail("load", status);
  loaded_ = true;
  descriptor_ = std::make_unique<Effect>(this, nullptr);
  status = call(kOfxActionDescribe, descriptor_->handle(), nullptr, nullptr);
  if (status != kOfxStatOK && status != kOfxStatReplyDefault)
    return fail("describe itself", status);
  describeStatus_ = Status::success();
  showHeldError();
  return describeStatus_;
}

std::string Plugin::label() const {
  std::string label = descriptor_ ? descriptor_->props().stringAt(kOfxPropLabel) : "";
  return label.empty() ? id() : label;
}

std::vector<std::string> Plugin::contexts() const {
  std::vector<std::string> out;
  if (!descriptor_) return out;
  std::vector<std::string> hosted = host_.props().strings(kOfxImageEffectPropSupportedContexts);
  for (const auto& context : descriptor_->props().strings(kOfxImageEffectPropSupportedContexts)) {
    if (std::find(hosted.begin(), hosted.end(), context) != hosted.end()) out.push_back(context);
  }
  return out;
}

Status Plugin::describeInContext(const std::string& context, Effect** out) {
  Status status = describe();
  if (!status.ok()) return status;
  auto found = contextDescriptors_.find(context);
  if (found != contextDescriptors_.end()) {
    *out = found->second.get();
    return Status::success();
  }
  auto effect = std::make_unique<Effect>(this, descriptor_.get());
  effect->setContext(context);
  PropertySet inArgs("describe-in-context arguments");
  inArgs.defineString(kOfxImageEffectPropContext, 1, {context});
  OfxStatus result =
      call(kOfxImageEffectActionDescribeInContext, effect->handle(), &inArgs, nullptr);
  if (result != kOfxStatOK && result != kOfxStatReplyDefault) {
    std::string message = "plug-in " + id() + " failed to describe itself in the " +
                          contextLabel(context) + " context (" + statusName(result) + ")";
    std::string said = host_.takeLastError();
    if (!said.empty()) message += ": " + said;
    return Status::error(message);
  }
  *out = effect.get();
  contextDescriptors_[context] = std::move(effect);
  showHeldError();
  return Status::success();
}

// An error posted during an action that then succeeded is shown as it came.
void Plugin::showHeldError() {
  std::string said = host_.takeLastError();
  if (!said.empty()) host_.ui().message(id(), kOfxMessageError, said);
}

void Plugin::unload() {
  contextDescriptors_.clear();
  descriptor_.reset();
  if (loaded_) {
    call(kOfxActionUnload, nullptr, nullptr, nullptr);
    loaded_ = false;
  }
}

// ---- PluginLibrary -------------------------------------------------------------------------

PluginLibrary::~PluginLibrary() {
  plugins_.clear();  // unload every plug-in before its binary closes
  binaries_.clear();
}

std::vector<std::string> PluginLibrary::defaultSearchPath(const std::string& exeDir) {
  std::vector<std::string> paths;
  if (const char* env = std::getenv("OFX_PLUGIN_PATH")) {
    std::string all = env;
    std::size_t start = 0;
    while (start <= all.size()) {
      std::size_t colon = all.find(':', start);
      std::string part =
          all.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      if (!part.empty()) paths.push_back(part);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  paths.push_back("/usr/OFX/Plugins");
  if (!exeDir.empty()) paths.push_back(exeDir + "/../plugins");
  return paths;
}

Status PluginLibrary::add(const std::string& path, bool loadNow) {
  if (!isDirectory(path)) {
    struct stat st;
    if (endsWith(path, ".ofx") && ::stat(path.c_str(), &st) == 0) {
      return Status::error("plug-in path '" + path +
                           "' is a plug-in binary, not its bundle; give the NAME.ofx.bundle "
                           "folder that holds it (NAME.ofx.bundle/Contents/Linux-x86-64/NAME.ofx)");
    }
    return Status::error("plug-in path '" + path +
                         "' does not exist or is not a folder; give a NAME.ofx.bundle or a "
                         "folder of bundles");
  }
  std::string clean = path;
  while (clean.size() > 1 && clean.back() == '/') clean.pop_back();
  std::vector<std::string> bundles;
  if (endsWith(clean, ".ofx.bundle")) {
    bundles.push_back(clean);
  } else {
    scanFolder(clean, 0, &bundles);
  }
  for (const auto& bundle : bundles) {
    if (loadNow) {
      loadBundle(bundle);
    } else {
      pending_.push_back(bundle);
    }
  }
  return Status::success();
}

void PluginLibrary::scanFolder(const std::string& folder, int depth,
                               std::vector<std::string>* bundles) {
  // Bundles may sit in sub-folders (vendors group theirs); a few levels is plenty.
  if (depth > 4) return;
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return;
  std::vector<std::string> names;
  while (dirent* entry = ::readdir(dir)) {
    std::string name = entry->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(dir);
  std::sort(names.begin(), names.end());  // the same order on every machine
  for (const auto& name : names) {
    std::string path = folder + "/" + name;
    if (!isDirectory(path)) continue;
    if (endsWith(name, ".ofx.bundle")) {
      bundles->push_back(path);
    } else {
      scanFolder(path, depth + 1, bundles);
    }
  }
}

void PluginLibrary::loadBundle(const std::string& bundlePath) {
  std::string real = canonical(bundlePath);
  if (std::find(seenBundles_.begin(), seenBundles_.end(), real) != seenBundles_.end()) return;
  seenBundles_.push_back(real);
  std::unique_ptr<Binary> binary;
  Status status = Binary::open(bundlePath, host_, &binary);
  if (!status.ok()) {
    problems_.push_back(status.message());
    return;
  }
  for (int i = 0; i < binary->pluginCount(); ++i) {
    OfxPlugin* ofx = binary->plugin(i);
    if (accept(ofx, bundlePath)) {
      plugins_.push_back(std::make_unique<Plugin>(binary.get(), ofx, host_));
    }
  }
  binaries_.push_back(std::move(binary));
}

bool PluginLibrary::accept(const OfxPlugin* ofx, const std::string& bundlePath) {
  if (!ofx || !ofx->pluginApi || std::string(ofx->pluginApi) != kOfxImageEffectPluginApi) {
    return false;  // another kind of OFX plug-in
  }
  const std::string id = ofx->pluginIdentifier ? ofx->pluginIdentifier : "";
  if (ofx->apiVersion != kOfxImageEffectPluginApiVersion) {
    problems_.push_back("skipped plug-in " + id + " of '" + bundlePath +
                        "': it is written for OFX image effect API version " +
                        std::to_string(ofx->apiVersion) + ", and this host runs version " +
                        std::to_string(kOfxImageEffectPluginApiVersion));
    return false;
  }
  const Plugin* first = findLoaded(id);
  if (first != nullptr && first->bundlePath() != bundlePath) {
    const std::string note = id + ": the copy in '" + first->bundlePath() +
                             "' is used (the first found on the search path); the one in '" +
                             bundlePath + "' is ignored";
    if (std::find(ignoredCopies_.begin(), ignoredCopies_.end(), note) == ignoredCopies_.end()) {
      ignoredCopies_.push_back(note);  // once for all the versions it holds
    }
    return false;
  }
  return true;
}

const std::vector<std::unique_ptr<Plugin>>& PluginLibrary::plugins() {
  std::vector<std::string> pending;
  pending.swap(pending_);
  for (const auto& bundle : pending) loadBundle(bundle);
  return plugins_;
}

Plugin* PluginLibrary::find(const std::string& id) {
  Plugin* found = findLoaded(id);
  while (!found && !pending_.empty()) {
    std::string bundle = pending_.front();
    pending_.erase(pending_.begin());
    loadBundle(bundle);
    found = findLoaded(id);
  }
  return found;
}

Plugin* PluginLibrary::findLoaded(const std::string& id) const {
  Plugin* best = nullptr;
  for (const auto& plugin : plugins_) {
    if (plugin->id() != id) continue;
    if (!best) {
      best = plugin.get();
    } else if (plugin->bundlePath() == best->bundlePath() &&
               (plugin->versionMajor() > best->versionMajor() ||
                (plugin->versionMajor() == best->versionMajor() &&
                 plugin->versionMinor() > best->versionMinor()))) {
      best = plugin.get();
    }
  }
  return best;
}

}  // namespace crackfx::host
