// The common EXR read without OpenEXR's line-by-line machinery: a single-part scan-line file with
// NONE, RLE, ZIPS or ZIP compression and HALF or FLOAT channels, decoded chunk by chunk on every
// core straight into float buffers (zlib's uncompress, the predictor and byte split undone, halves
// converted as OpenEXR converts them). Every offset, size and count is checked against the file;
// any file that is not plainly sound, or of another kind (tiled, PIZ, DWA, deep, multi-part,
// subsampled), is left to OpenEXR, which reads it or says why not: the samples are OpenEXR's and
// so are the messages.
#pragma once

#include <OpenEXR/ImfForward.h>

#include <cstddef>
#include <string>
#include <vector>

namespace crackfx::io {

// Where one file channel's samples go, as floats: `origin` is the address of the data window's
// first pixel (its left end of its top file row, data.min); a pixel to the right is `xStride`
// floats on, a file row down `yStride` floats (negative to flip rows).
struct ExrFloatSlice {
  std::string channel;
  float* origin = nullptr;
  std::ptrdiff_t xStride = 0;
  std::ptrdiff_t yStride = 0;
};

// Reads every sample of the file `path`, whose header OpenEXR read as `header`, into `slices`
// (channels without a slice are skipped), on every core; true when done. False when the file is
// not one this reader takes or anything in it is out of place: the slices hold anything then,
// and the caller reads the file with OpenEXR. Thread-safe (each call its own threads).
bool readScanlineExr(const std::string& path, const Imf::Header& header,
                     const std::vector<ExrFloatSlice>& slices);

}  // namespace crackfx::io
