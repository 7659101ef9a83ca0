#include "bake.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "crackfx/bake.h"
#include "messages.h"
#include "param_table.h"
#include "render.h"
#include "sim_store.h"
#include "suites.h"

namespace crackfx::ofx {
namespace {

constexpr const char* kBakeLabel = "Bake Simulation";
constexpr const char* kBakeHint =
    "Simulates the shot's fall once, to rest, and writes it into Cache Folder (at the render "
    "scale of the press: full resolution for a farm), so that every render of the shot, on any "
    "node, reads it instead of simulating. Does nothing when the shot's simulation is there "
    "already.";

// The host's progress bar for one bake: started here, ended when it goes out of scope.
class Progress {
 public:
  explicit Progress(OfxImageEffectHandle effect) : effect_(effect) {
    if (suites().progress != nullptr) suites().progress->progressStart(effect_, kBakeLabel);
  }
  ~Progress() {
    if (suites().progress != nullptr) suites().progress->progressEnd(effect_);
  }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // False when the user asked to stop.
  bool update(double fraction) {
    return suites().progress == nullptr ||
           suites().progress->progressUpdate(effect_, fraction) != kOfxStatReplyNo;
  }

 private:
  OfxImageEffectHandle effect_;
};

std::string keyText(std::uint64_t key) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(key));
  return text;
}

std::string report(const BakeResult& result) {
  if (result.nothingFalls) {
    return std::string(kBakeLabel) +
           ": no piece of this shot ever falls, so there is no simulation to bake";
  }
  if (result.alreadyBaked) {
    return std::string(kBakeLabel) + ": " + result.file +
           " already holds this shot's simulation (key " + keyText(result.key) + "): nothing to do";
  }
  char rest[64];
  std::snprintf(rest, sizeof rest, "%.2f", result.restTime);
  return std::string(kBakeLabel) + ": wrote " + result.file + ", the fall of " +
         std::to_string(result.pieces) + " pieces to rest at " + rest + " s (key " +
         keyText(result.key) + ")";
}

OfxStatus bake(Instance& instance, const Properties& inArgs) {
  const OfxTime time = inArgs.getDouble(kOfxPropTime);
  double scale[2] = {1.0, 1.0};
  inArgs.getDoubles(kOfxImageEffectPropRenderScale, scale, 2);
  Diagnostics diagnostics;
  BakeResult result;
  std::string folder;  // the Cache Folder baked into
  Status status;
  {
    Progress progress(instance.handle);
    status = withShotAt(
        instance, time, scale,
        [&](const EffectInputs& inputs, const Settings& settings) {
          if (settings.cacheFolder.empty()) {
            return Status::error(
                "a simulation is baked into the Cache Folder: set Cache Folder to a folder every "
                "render node sees");
          }
          folder = settings.cacheFolder;
          return bakeSimulation(
              inputs, settings.effect, hostThreadCount(), folderStore(settings.cacheFolder),
              [&](double fraction) { return progress.update(fraction); }, &result);
        },
        diagnostics);
  }
  if (!status) {
    postError(instance.handle, std::string(kBakeLabel) + ": " + status.message());
    return kOfxStatFailed;
  }
  if (!result.file.empty()) result.file = folder + "/" + result.file;
  postMessage(instance.handle, report(result));
  return kOfxStatOK;
}

}  // namespace

OfxStatus describeBakeButton(OfxParamSetHandle paramSet, const std::vector<std::string>& groups) {
  OfxPropertySetHandle handle = nullptr;
  const OfxStatus status =
      suites().parameter->paramDefine(paramSet, kOfxParamTypePushButton, kBakeButton, &handle);
  if (status == kOfxStatErrMemory) return status;
  if (status != kOfxStatOK) return kOfxStatOK;  // a host without buttons still gets the effect
  Properties p(handle);
  p.set(kOfxPropLabel, kBakeLabel);
  p.set(kOfxParamPropHint, kBakeHint);
  const auto& table = paramTable();
  const auto folder = std::find_if(table.begin(), table.end(), [](const ParamDef& def) {
    return def.kind == ParamKind::Folder;
  });
  if (folder != table.end() &&
      std::find(groups.begin(), groups.end(), folder->group) != groups.end()) {
    p.set(kOfxParamPropParent, folder->group);
  }
  return kOfxStatOK;
}

OfxStatus instanceChanged(Instance& instance, const Properties& inArgs) {
  const bool pressed = inArgs.getString(kOfxPropType) == kOfxTypeParameter &&
                       inArgs.getString(kOfxPropName) == kBakeButton &&
                       inArgs.getString(kOfxPropChangeReason) == kOfxChangeUserEdited;
  return pressed ? bake(instance, inArgs) : kOfxStatOK;
}

}  // namespace crackfx::ofx
