#include "environment.h"

#include <cstdlib>
#include <string>

namespace crackfx::ofx {

Status rayTracerIsaSetting(const char* value, RayTracerIsa& isa) {
  const std::string text = value == nullptr ? "" : value;
  if (text.empty()) {
    isa = RayTracerIsa::Avx2;
    return Status::success();
  }
  if (rayTracerIsaFromName(text, isa)) return Status::success();
  return Status::error(std::string(kIsaVariable) + " is \"" + text +
                       "\": set it to avx2 (the default), avx512, avx, sse4.2, sse2 or native, "
                       "or unset it");
}

Status rayTracerIsaFromEnvironment(RayTracerIsa& isa) {
  static RayTracerIsa found = RayTracerIsa::Avx2;
  static const Status status = rayTracerIsaSetting(std::getenv(kIsaVariable), found);
  isa = found;
  return status;
}

}  // namespace crackfx::ofx
