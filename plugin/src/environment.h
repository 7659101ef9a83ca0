// What the plug-in takes from its process's environment and hands to core as settings (core
// reads no environment): the ray tracer's instruction set, CRACKFX_EMBREE_ISA.
#pragma once

#include "crackfx/render.h"
#include "crackfx/status.h"

namespace crackfx::ofx {

constexpr const char* kIsaVariable = "CRACKFX_EMBREE_ISA";

// The instruction set a value of CRACKFX_EMBREE_ISA asks for: null or empty is avx2, the
// default; native, avx512, avx2, avx, sse4.2 and sse2 are taken as given; anything else fails
// with a message naming the variable and its values.
Status rayTracerIsaSetting(const char* value, RayTracerIsa& isa);

// The same for this process's CRACKFX_EMBREE_ISA, read once.
Status rayTracerIsaFromEnvironment(RayTracerIsa& isa);

}  // namespace crackfx::ofx
