// A frame whose pixels repeat the frame written before it (a shot's frames before the first
// impact, or after the pieces have come to rest) is written with that frame's compressed pixel
// data, copied as it is (OpenEXR's OutputFile::copyPixels), instead of compressing the same
// samples again: the same file, for about a tenth of the CPU time of a ZIP frame.
#pragma once

#include <OpenEXR/ImfForward.h>

#include <cstdint>
#include <mutex>
#include <vector>

#include "io/exr_layers.h"
#include "io/exr_zip_chunks.h"

namespace crackfx::io {

// A content hash of `bytes` bytes of samples at a few GB/s.
std::uint64_t sampleHash(const void* data, std::size_t bytes);

// What a file's pixel data is made of: the frame's size, the compression, each channel's name
// and sample type, and the samples (hashed in place).
std::uint64_t exrPixelsKey(const std::vector<ExrChannel>& channels, int width, int height,
                           ExrCompression compression);

// The last file one sequence wrote, kept in memory (the compressed file: 0.8 MB for a 1080p
// RGBA half ZIP frame of the house). Safe to share between threads.
class ExrRepeats {
 public:
  // Writes the pixel data of the file kept under `key` into `file`, whose header must describe
  // the same pixels; false (nothing written) when none is kept under `key`.
  bool copyPixels(std::uint64_t key, Imf::OutputFile& file);
  // The file just written, whose pixels have `key`.
  void keep(std::uint64_t key, std::vector<char> file);
  int copies();        // how many files copyPixels has written
  int reusedChunks();  // how many chunks writeZipFile has taken from the frame before
  // A ZIP or ZIPS file, each chunk compressed again only when its samples are not those of the
  // same chunk of the last frame written so (io/exr_zip_chunks.h). True when a sample written as
  // half was over the half range.
  bool writeZipFile(Imf::OStream& out, const Imf::Header& header,
                    const std::vector<ExrChannel>& channels);

 private:
  std::mutex mutex_;
  int copies_ = 0;
  std::uint64_t key_ = 0;
  std::vector<char> file_;
  ZipChunks zip_;
  int reusedChunks_ = 0;
};

}  // namespace crackfx::io
