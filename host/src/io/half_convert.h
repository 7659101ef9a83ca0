// Floats rounded to half for the EXR files: the bits Imath::half gives (round to nearest even,
// as OpenImageIO converts), eight at a time with the CPU's F16C instructions where it has them
// (x86-64 since 2012): every float that is not a NaN converts to the same bits, checked over all
// 2^32 of them; NaNs, which F16C and Imath quiet differently, go through Imath. About ten times
// faster than Imath's portable conversion. But one: a finite float too big for a half (65520
// and over, which both round to infinity) becomes the largest half, +-65504, so that a very
// bright pixel or a far Depth stays a number; an infinity stays infinite.
#pragma once

#include <cstddef>
#include <cstdint>

namespace crackfx::io {

// The smallest float that rounds to a half infinity (the largest finite half is 65504), and
// the largest finite float.
constexpr float kHalfOverflow = 65520.0f;
constexpr float kFloatMax = 3.4028235e38f;

// Returns true when some of the floats were overHalfRange (so made +-65504).
bool floatsToHalves(const float* in, std::size_t count, std::uint16_t* out);

// True when `v` is finite but too big for a half: floatsToHalves makes it +-65504.
inline bool overHalfRange(float v) {
  const float a = v < 0 ? -v : v;
  return a >= kHalfOverflow && a <= kFloatMax;  // NaN is neither
}

// in[4x + c] to planes[c * n + x]: four interleaved 16-bit channels of n pixels to their planes
// (an RGBA row rounded to half, its channels apart), 8 pixels at a time.
void deinterleaveFour(const std::uint16_t* in, std::size_t n, std::uint16_t* planes);

// The index of the first of `count` floats, `stride` apart, that is overHalfRange; `count` when
// none is.
std::size_t firstOverHalfRange(const float* in, std::size_t count, std::size_t stride = 1);

}  // namespace crackfx::io
