// ZIP pixel data chunk by chunk, each chunk compressed again only when its samples changed since
// the frame written before. A chunk (16 rows for ZIP, 1 for ZIPS) is compressed as OpenEXR's
// ZIP compressor does it (its bytes split in two halves, a byte-difference predictor, zlib at
// the header's ZIP level, the samples as they are when that is not smaller), so its bytes are
// those OpenEXR would write; the file around them is the one OpenEXR's OutputFile writes (its
// header written by Imf::Header::writeTo), written here without copying the chunks again. In the
// house shot at 1080p 45% of the chunks of a moving frame hold the samples of the frame before (the
// sky, the ground away from the pieces).
#pragma once

#include <OpenEXR/ImfForward.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/exr_layers.h"

namespace crackfx::io {

// The stored bytes of each chunk of one frame, and what they were made from.
struct ZipChunks {
  std::uint64_t layout = 0;           // size, compression, level and channels
  std::vector<std::uint64_t> hashes;  // of each chunk's samples
  std::vector<std::string> stored;    // each chunk as the file stores it
  int reused = 0;                     // of them, taken from the frame before
  bool clamped = false;               // a half sample was over the half range (written 65504)
};

// Whether writeZipFile writes this compression (ZIP and ZIPS).
bool chunkedZip(ExrCompression compression);

// Writes the single-part scan-line file of `header` (ZIP or ZIPS, channels `channels`) into
// `out` from its first byte, as OpenEXR's OutputFile writes it, taking from `previous` the
// chunks whose samples it holds; `previous` becomes this frame's chunks (every sample converted,
// so its `clamped` tells of the whole frame).
void writeZipFile(Imf::OStream& out, const Imf::Header& header,
                  const std::vector<ExrChannel>& channels, ZipChunks& previous);

}  // namespace crackfx::io
