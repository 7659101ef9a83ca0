// Floats rounded to half for the EXR files: the bits Imath::half gives (round to nearest even,
// as OpenImageIO converts), eight at a time with the CPU's F16C instructions where it has them
// (x86-64 since 2012): every float that is not a NaN converts to the same bits, checked over all
// 2^32 of them; NaNs, which F16C and Imath quiet differently, go through Imath. About ten times
// faster than Imath's portable conversion.
#pragma once

#include <cstddef>
#include <cstdint>

namespace crackfx::io {

void floatsToHalves(const float* in, std::size_t count, std::uint16_t* out);

}  // namespace crackfx::io
