#include "io/colour.h"

#include <OpenColorIO/OpenColorIO.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

#include "io/ocio_builtin_config.h"

namespace OCIO = OCIO_NAMESPACE;

namespace crackfx::io {

struct ColourConfig::Impl {
  OCIO::ConstConfigRcPtr config;
};

ColourConfig::ColourConfig(std::unique_ptr<Impl> impl, std::string origin)
    : impl_(std::move(impl)), origin_(std::move(origin)) {}
ColourConfig::~ColourConfig() = default;

namespace {

bool isFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

Status wrap(const std::string& origin, const std::function<OCIO::ConstConfigRcPtr()>& make,
            OCIO::ConstConfigRcPtr* out) {
  try {
    *out = make();
    (*out)->validate();
  } catch (const OCIO::Exception& e) {
    return Status::error("cannot use the OpenColorIO config " + origin + ": " + e.what() +
                         "; fix the file or unset $OCIO to use crackfx's own config");
  }
  return Status::success();
}

}  // namespace

Status ColourConfig::loadFile(const std::string& path, std::unique_ptr<ColourConfig>* out) {
  auto impl = std::make_unique<Impl>();
  Status status = wrap(
      path, [&] { return OCIO::Config::CreateFromFile(path.c_str()); }, &impl->config);
  if (!status.ok()) return status;
  out->reset(new ColourConfig(std::move(impl), path));
  return status;
}

Status ColourConfig::loadText(const std::string& text, const std::string& origin,
                              std::unique_ptr<ColourConfig>* out) {
  auto impl = std::make_unique<Impl>();
  Status status = wrap(
      origin,
      [&] {
        std::istringstream stream(text);
        return OCIO::Config::CreateFromStream(stream);
      },
      &impl->config);
  if (!status.ok()) return status;
  out->reset(new ColourConfig(std::move(impl), origin));
  return status;
}

Status ColourConfig::loadDefault(const std::string& exeDir, std::unique_ptr<ColourConfig>* out) {
  const char* env = std::getenv("OCIO");
  if (env && *env) return loadFile(env, out);
  for (const std::string& candidate :
       {exeDir + "/ocio/config.ocio", exeDir + "/../share/crackfx/ocio/config.ocio"}) {
    if (!exeDir.empty() && isFile(candidate)) return loadFile(candidate, out);
  }
  return loadText(kBuiltinOcioConfig, "built-in", out);
}

bool ColourConfig::hasColourSpace(const std::string& name) const {
  return !name.empty() && impl_->config->getColorSpace(name.c_str()) != nullptr;
}

bool ColourConfig::isData(const std::string& name) const {
  auto space = impl_->config->getColorSpace(name.c_str());
  return space && space->isData();
}

bool ColourConfig::isNoOp(const std::string& name) const {
  if (!hasColourSpace(name)) return false;
  if (isData(name)) return true;
  try {
    return impl_->config->getProcessor(name.c_str(), OCIO::ROLE_SCENE_LINEAR)->isNoOp();
  } catch (const OCIO::Exception&) {
    return false;
  }
}

std::vector<std::string> ColourConfig::colourSpaceNames() const {
  std::vector<std::string> names;
  int count = impl_->config->getNumColorSpaces();
  for (int i = 0; i < count; ++i) names.emplace_back(impl_->config->getColorSpaceNameByIndex(i));
  return names;
}

Status ColourConfig::toSceneLinear(const std::string& colourSpace, float* rgba,
                                   std::size_t pixels) const {
  if (!hasColourSpace(colourSpace)) {
    std::string known;
    for (const auto& name : colourSpaceNames()) known += (known.empty() ? "" : ", ") + name;
    return Status::error("unknown colour space '" + colourSpace + "' in the OpenColorIO config " +
                         origin_ + "; use one of: " + known);
  }
  if (isData(colourSpace) || pixels == 0) return Status::success();
  try {
    auto processor = impl_->config->getProcessor(colourSpace.c_str(), OCIO::ROLE_SCENE_LINEAR);
    if (processor->isNoOp()) return Status::success();
    auto cpu = processor->getDefaultCPUProcessor();
    // One row of `pixels` pixels: OCIO's image descriptor takes long dimensions.
    OCIO::PackedImageDesc image(rgba, long(pixels), 1, 4);
    cpu->apply(image);
  } catch (const OCIO::Exception& e) {
    return Status::error("cannot convert from colour space '" + colourSpace +
                         "' to scene-linear: " + e.what());
  }
  return Status::success();
}

}  // namespace crackfx::io
