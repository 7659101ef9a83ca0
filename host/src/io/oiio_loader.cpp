#include <dlfcn.h>
#include <unistd.h>

#include <mutex>

#include "io/executable_dir.h"
#include "io/oiio_module.h"

namespace crackfx::io {
namespace {

// Beside the program (build tree), in its installed library folder, then where this build put
// it (test programs live in other folders of the build tree).
std::vector<std::string> candidates() {
  const std::string found = executableDir();
  const std::string dir = found.empty() ? "." : found;
  return {dir + "/crackfx_oiio.so", dir + "/../" CRACKFX_OIIO_MODULE_INSTALL_DIR "/crackfx_oiio.so",
          CRACKFX_OIIO_MODULE_BUILD_PATH};
}

// Why dlopen failed, with the fix: a library that cannot be mapped under an address-space or
// data-size limit (ulimit -v, ulimit -d) is the memory's fault, not the installation's.
std::string loadProblem(const std::string& path, const char* why) {
  const std::string text = why ? why : "unknown";
  const std::string start = "cannot load the OpenImageIO module '" + path + "': " + text;
  if (text.find("failed to map segment") != std::string::npos ||
      text.find("cannot map zero-fill pages") != std::string::npos ||
      text.find("Cannot allocate memory") != std::string::npos) {
    return start +
           ": the memory ran out; give crackfx more (raise ulimit -v and ulimit -d, or "
           "leave them unlimited and limit the memory with a cgroup, Slurm's --mem)";
  }
  return start + "; reinstall crackfx";
}

struct Loaded {
  const OiioApi* api = nullptr;
  std::string error;
};

Loaded load() {
  Loaded out;
  for (const std::string& path : candidates()) {
    if (::access(path.c_str(), R_OK) != 0) continue;
    void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (module == nullptr) {
      out.error = loadProblem(path, ::dlerror());
      return out;
    }
    using Entry = const OiioApi* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(module, "crackfx_oiio_api"));
    const OiioApi* api = entry ? entry() : nullptr;
    if (api == nullptr || api->version != kOiioApiVersion) {
      out.error = "the OpenImageIO module '" + path +
                  "' is from another build of crackfx; reinstall crackfx";
      return out;
    }
    out.api = api;
    return out;
  }
  out.error =
      "the OpenImageIO module crackfx_oiio.so is not installed beside crackfx; reinstall crackfx";
  return out;
}

}  // namespace

const OiioApi* oiioApi(std::string* error) {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load(); });
  if (loaded.api == nullptr && error != nullptr) *error = loaded.error;
  return loaded.api;
}

}  // namespace crackfx::io
