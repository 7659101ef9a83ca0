#include "job/session.h"

#include <algorithm>
#include <thread>

#include "io/cpus.h"
#include "job/param_text.h"
#include "ofx/effect.h"

namespace crackfx::job {

Session::~Session() {
  library_.reset();  // plug-ins unload while the host still exists
  host_.reset();
}

Status Session::open(const SessionOptions& options, std::unique_ptr<Session>* out) {
  std::unique_ptr<Session> session(new Session());
  // Never more threads than the CPUs this process may run on (io/cpus.h): more only share
  // those CPUs, and the frames are the same bits on any count.
  const int usable = io::usableCpus().cpus;
  const int threads = options.threads > 0 ? std::min(options.threads, usable) : usable;
  session->host_ = std::make_unique<host::HostRuntime>(options.ui, threads);
  session->library_ = std::make_unique<host::PluginLibrary>(*session->host_);
  for (const auto& path : options.pluginPaths) {
    host::PluginLibrary& library = *session->library_;
    const std::size_t before = library.plugins().size();
    const std::size_t problemsBefore = library.problems().size();
    const std::size_t copiesBefore = library.ignoredCopies().size();
    Status status = library.add(path);
    if (!status.ok()) return status;
    const auto& plugins = library.plugins();
    if (plugins.size() == before && library.ignoredCopies().size() == copiesBefore) {
      const auto& problems = library.problems();
      if (problems.size() > problemsBefore) return Status::error(problems.back());
      return Status::error("no OFX image effect plug-in found in '" + path +
                           "'; give a NAME.ofx.bundle or a folder that holds bundles");
    }
    for (std::size_t i = before; i < plugins.size(); ++i) {
      session->explicit_.push_back(plugins[i].get());
    }
  }
  if (options.standardPaths) {
    for (const auto& path : host::PluginLibrary::defaultSearchPath(options.exeDir)) {
      session->library_->add(path, false);  // opened when a search reaches them; may not exist
    }
  }
  *out = std::move(session);
  return Status::success();
}

Status Session::findPlugin(const std::string& id, host::Plugin** plugin) {
  host::Plugin* found = nullptr;
  if (!id.empty()) {
    found = library_->find(id);
  } else if (explicit_.size() == 1 ||
             (!explicit_.empty() &&
              std::all_of(explicit_.begin(), explicit_.end(),
                          [&](host::Plugin* p) { return p->id() == explicit_[0]->id(); }))) {
    found = library_->find(explicit_[0]->id());
  } else if (!explicit_.empty()) {
    found = nullptr;
    for (host::Plugin* p : explicit_) {
      if (p->id() == kCrackfxEffectId) found = p;
    }
    if (!found) {
      std::string ids;
      for (host::Plugin* p : explicit_) ids += (ids.empty() ? "" : ", ") + p->id();
      return Status::error("--plugin holds several effects (" + ids +
                           "); choose one with --effect ID");
    }
  } else {
    found = library_->find(kCrackfxEffectId);
  }
  std::string wanted = id.empty() ? kCrackfxEffectId : id;
  if (!found) {
    std::vector<std::string> ids;
    for (const auto& p : library_->plugins()) ids.push_back(p->id());
    std::string message = "no OFX plug-in with identifier '" + wanted + "' was found";
    std::string close = closestName(wanted, ids);
    if (!close.empty()) message += "; did you mean '" + close + "'?";
    message +=
        " (crackfx describe lists the plug-ins found; add a bundle with --plugin PATH "
        "or OFX_PLUGIN_PATH)";
    for (const auto& problem : library_->problems()) message += "\n  also: " + problem;
    return Status::error(message);
  }
  Status status = found->describe();
  if (!status.ok()) return status;
  *plugin = found;
  return Status::success();
}

Status Session::chooseContext(host::Plugin& plugin, const std::string& requested,
                              const std::vector<std::string>& clipNames, std::string* context) {
  std::vector<std::string> supported = plugin.contexts();
  if (supported.empty()) {
    return Status::error("plug-in " + plugin.id() +
                         " supports no context this host runs (Filter, General, Generator)");
  }
  auto labels = [&] {
    std::string out;
    for (const auto& c : supported) out += (out.empty() ? "" : ", ") + host::contextLabel(c);
    return out;
  };
  std::vector<std::string> order;
  if (!requested.empty()) {
    std::string wanted = host::contextFromLabel(requested);
    if (wanted.empty() ||
        std::find(supported.begin(), supported.end(), wanted) == supported.end()) {
      return Status::error("plug-in " + plugin.id() + " has no context '" + requested +
                           "'; it supports " + labels());
    }
    order = {wanted};
  } else {
    bool onlySource = clipNames.size() == 1 && clipNames[0] == kOfxImageEffectSimpleSourceClipName;
    if (clipNames.empty()) order = {kOfxImageEffectContextGenerator};
    if (onlySource) order.push_back(kOfxImageEffectContextFilter);
    order.push_back(kOfxImageEffectContextGeneral);
    order.push_back(kOfxImageEffectContextFilter);
    order.push_back(kOfxImageEffectContextGenerator);
  }
  Status lastProblem;
  for (const auto& candidate : order) {
    if (std::find(supported.begin(), supported.end(), candidate) == supported.end()) continue;
    host::Effect* descriptor = nullptr;
    Status status = plugin.describeInContext(candidate, &descriptor);
    if (!status.ok()) return status;
    bool all = std::all_of(clipNames.begin(), clipNames.end(), [&](const std::string& name) {
      host::Clip* clip = descriptor->clip(name);
      return clip && !clip->isOutput();
    });
    if (all) {
      *context = candidate;
      return Status::success();
    }
    for (const auto& name : clipNames) {
      host::Clip* clip = descriptor->clip(name);
      if (clip && !clip->isOutput()) continue;
      std::vector<std::string> inputs;
      for (const auto& c : descriptor->clips()) {
        if (!c->isOutput()) inputs.push_back(c->name());
      }
      std::string message = "plug-in " + plugin.id() + " has no input clip '" + name + "'";
      std::string close = closestName(name, inputs);
      if (!close.empty()) message += "; did you mean '" + close + "'?";
      std::string list;
      for (const auto& input : inputs) list += (list.empty() ? "" : ", ") + input;
      message += list.empty() ? std::string(" (it takes no input clips in the ") +
                                    host::contextLabel(candidate) + " context)"
                              : " (its clips: " + list + ")";
      if (lastProblem.ok()) lastProblem = Status::error(message);  // the likeliest context's
      break;
    }
  }
  if (!lastProblem.ok()) return lastProblem;
  return Status::error("plug-in " + plugin.id() + " cannot run with these clips; it supports " +
                       labels() + " (choose one with --context)");
}

}  // namespace crackfx::job
