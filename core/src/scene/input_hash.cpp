#include <cstring>
#include <vector>

#include "crackfx/parallel.h"
#include "crackfx/rng.h"
#include "scene/scene.h"

namespace crackfx::scene {

// Content hash of an image in fixed chunks of rows combined in order: the value does not depend
// on `threads`. Four interleaved lanes per chunk, since one mix chain is latency bound. A null
// image hashes to a marker distinct from any image.
std::uint64_t hashInput(const Image* image, int threads) {
  if (image == nullptr) return 0x6e6f20696d616765ull;
  constexpr int kRows = 32;
  const int chunks = std::max(1, (image->height + kRows - 1) / kRows);
  std::vector<std::uint64_t> part(chunks, 0);
  const std::size_t rowFloats = std::size_t(image->width) * image->channels;
  parallelFor(chunks, threads, [&](int c) {
    std::uint64_t h[4] = {mix64(4 * std::uint64_t(c)), mix64(4 * std::uint64_t(c) + 1),
                          mix64(4 * std::uint64_t(c) + 2), mix64(4 * std::uint64_t(c) + 3)};
    const int end = std::min(image->height, (c + 1) * kRows);
    for (int y = c * kRows; y < end; ++y) {
      const float* row = image->row(y);
      std::size_t i = 0;
      for (; i + 8 <= rowFloats; i += 8) {
        std::uint64_t w[4];
        std::memcpy(w, row + i, sizeof w);
        for (int k = 0; k < 4; ++k) h[k] = mix64(h[k] ^ w[k]);
      }
      for (; i < rowFloats; ++i) {
        std::uint32_t v;
        std::memcpy(&v, row + i, sizeof v);
        h[0] = mix64(h[0] ^ v);
      }
    }
    part[c] = mix64(h[0] ^ mix64(h[1] ^ mix64(h[2] ^ mix64(h[3]))));
  });
  KeyBuilder key(0x696d616765);
  key.add(image->width).add(image->height).add(image->channels);
  for (std::uint64_t p : part) key.add(p);
  return key.value();
}

}  // namespace crackfx::scene
