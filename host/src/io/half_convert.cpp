#include "io/half_convert.h"

#include <Imath/half.h>
#include <immintrin.h>

#include <algorithm>

#if defined(__x86_64__)
#include <cpuid.h>
#endif

namespace crackfx::io {
namespace {

constexpr std::uint16_t kHalfMaxBits = 0x7bff, kHalfInfinityBits = 0x7c00, kSignBit = 0x8000;

bool portable(const float* in, std::size_t count, std::uint16_t* out) {
  bool over = false;
  for (std::size_t i = 0; i < count; ++i) {
    out[i] = Imath::half(in[i]).bits();
    if (overHalfRange(in[i])) {
      out[i] = std::uint16_t((out[i] & kSignBit) | kHalfMaxBits);
      over = true;
    }
  }
  return over;
}

#if defined(__x86_64__)
__attribute__((target("avx,f16c"))) bool withF16c(const float* in, std::size_t count,
                                                  std::uint16_t* out) {
  bool over = false;
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m256 v = _mm256_loadu_ps(in + i);
    const __m128i h = _mm256_cvtps_ph(v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), h);
    // NaNs, and infinities that may have been finite floats too big: the few such go through
    // the portable conversion, which quiets NaNs as Imath does and keeps big floats finite.
    const __m128i magnitude = _mm_and_si128(h, _mm_set1_epi16(0x7fff));
    const bool infinite =
        _mm_movemask_epi8(_mm_cmpeq_epi16(magnitude, _mm_set1_epi16(kHalfInfinityBits))) != 0;
    if (infinite || _mm256_movemask_ps(_mm256_cmp_ps(v, v, _CMP_UNORD_Q)) != 0) {
      over |= portable(in + i, 8, out + i);
    }
  }
  return portable(in + i, count - i, out + i) || over;
}

// F16C and AVX from CPUID leaf 1, and the system saving the YMM registers (XGETBV): asked of
// the CPU directly, since clang's __builtin_cpu_supports does not know "f16c".
bool cpuHasF16c() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (__get_cpuid(1, &a, &b, &c, &d) == 0) return false;
  const bool osxsave = (c & (1u << 27)) != 0, avx = (c & (1u << 28)) != 0,
             f16c = (c & (1u << 29)) != 0;
  if (!(osxsave && avx && f16c)) return false;
  unsigned lo = 0, hi = 0;
  __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  return (lo & 0x6u) == 0x6u;  // XMM and YMM state
}

bool hasF16c() {
  static const bool has = cpuHasF16c();
  return has;
}
#endif

}  // namespace

std::size_t firstOverHalfRange(const float* in, std::size_t count, std::size_t stride) {
  // A branch-free test per block (vectorised when the floats are next to each other), then
  // the block's first.
  constexpr std::size_t kBlock = 4096;
  for (std::size_t start = 0; start < count; start += kBlock) {
    const std::size_t end = std::min(count, start + kBlock);
    bool any = false;
    if (stride == 1) {
      std::size_t i = start;
#if defined(__SSE2__)
      const __m128 magnitude = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
      const __m128 low = _mm_set1_ps(kHalfOverflow), high = _mm_set1_ps(kFloatMax);
      __m128 over = _mm_setzero_ps();
      for (; i + 4 <= end; i += 4) {
        const __m128 a = _mm_and_ps(_mm_loadu_ps(in + i), magnitude);  // NaN compares false
        over = _mm_or_ps(over, _mm_and_ps(_mm_cmpge_ps(a, low), _mm_cmple_ps(a, high)));
      }
      any = _mm_movemask_ps(over) != 0;
#endif
      for (; i < end; ++i) any |= overHalfRange(in[i]);
    } else {
      for (std::size_t i = start; i < end; ++i) any |= overHalfRange(in[i * stride]);
    }
    if (!any) continue;
    for (std::size_t i = start; i < end; ++i) {
      if (overHalfRange(in[i * stride])) return i;
    }
  }
  return count;
}

bool floatsToHalves(const float* in, std::size_t count, std::uint16_t* out) {
#if defined(__x86_64__)
  if (hasF16c()) return withF16c(in, count, out);
#endif
  return portable(in, count, out);
}

void deinterleaveFour(const std::uint16_t* in, std::size_t n, std::uint16_t* planes) {
  std::size_t x = 0;
#if defined(__SSE2__)
  for (; x + 8 <= n; x += 8) {
    const auto* p = reinterpret_cast<const __m128i*>(in + 4 * x);
    const __m128i v0 = _mm_loadu_si128(p), v1 = _mm_loadu_si128(p + 1);
    const __m128i v2 = _mm_loadu_si128(p + 2), v3 = _mm_loadu_si128(p + 3);
    const __m128i t0 = _mm_unpacklo_epi16(v0, v1), t1 = _mm_unpackhi_epi16(v0, v1);
    const __m128i t2 = _mm_unpacklo_epi16(v2, v3), t3 = _mm_unpackhi_epi16(v2, v3);
    const __m128i u0 = _mm_unpacklo_epi16(t0, t1), u1 = _mm_unpackhi_epi16(t0, t1);
    const __m128i u2 = _mm_unpacklo_epi16(t2, t3), u3 = _mm_unpackhi_epi16(t2, t3);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(planes + x), _mm_unpacklo_epi64(u0, u2));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(planes + n + x), _mm_unpackhi_epi64(u0, u2));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(planes + 2 * n + x), _mm_unpacklo_epi64(u1, u3));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(planes + 3 * n + x), _mm_unpackhi_epi64(u1, u3));
  }
#endif
  for (; x < n; ++x) {
    for (std::size_t c = 0; c < 4; ++c) planes[c * n + x] = in[4 * x + c];
  }
}

}  // namespace crackfx::io
