#include "io/exr_scanline_read.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfHeader.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <system_error>
#include <thread>

#include "io/cpus.h"

namespace crackfx::io {
namespace {

// The whole file in memory (a clip frame is a few MB at most when it is compressed).
struct FileBytes {
  std::unique_ptr<unsigned char[]> data;
  std::uint64_t size = 0;
};

bool readFile(const std::string& path, FileBytes* file) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat info;
  bool ok = ::fstat(fd, &info) == 0 && info.st_size > 0;
  if (ok) {
    file->size = std::uint64_t(info.st_size);
    file->data.reset(new (std::nothrow) unsigned char[file->size]);
    ok = file->data != nullptr;
  }
  std::uint64_t done = 0;
  while (ok && done < file->size) {
    const ssize_t n = ::read(fd, file->data.get() + done, file->size - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += std::uint64_t(n);
  }
  ::close(fd);
  return ok;
}

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

std::uint64_t le64(const unsigned char* p) {
  return std::uint64_t(le32(p)) | std::uint64_t(le32(p + 4)) << 32;
}

// A file channel: its bytes a sample and where its samples go (nullptr: nowhere).
struct Channel {
  int bytes = 4;  // 2: HALF, 4: FLOAT
  const ExrFloatSlice* slice = nullptr;
};

// One chunk of rows as the file stores it.
struct Chunk {
  const unsigned char* data = nullptr;
  std::uint64_t packed = 0;    // its stored bytes
  std::uint64_t unpacked = 0;  // its samples' bytes
  int firstRow = 0;            // from the data window's top
  int rows = 0;
};

// What a file of this reader's kind is: its layout, and its chunks found in the file.
struct Layout {
  Imf::Compression compression = Imf::NO_COMPRESSION;
  int width = 0;
  std::uint64_t rowBytes = 0;  // one row of every channel
  std::vector<Channel> channels;
  std::vector<Chunk> chunks;
};

int rowsPerChunk(Imf::Compression compression) {
  switch (compression) {
    case Imf::NO_COMPRESSION:
    case Imf::RLE_COMPRESSION:
    case Imf::ZIPS_COMPRESSION:
      return 1;
    case Imf::ZIP_COMPRESSION:
      return 16;
    default:
      return 0;  // not this reader's
  }
}

// The channels in the file's order (the header's, sorted by name), each with its slice.
bool channelsOf(const Imf::Header& header, const std::vector<ExrFloatSlice>& slices,
                Layout* layout) {
  for (auto c = header.channels().begin(); c != header.channels().end(); ++c) {
    const Imf::Channel& channel = c.channel();
    if (channel.xSampling != 1 || channel.ySampling != 1) return false;
    if (channel.type != Imf::HALF && channel.type != Imf::FLOAT) return false;
    Channel ours;
    ours.bytes = channel.type == Imf::HALF ? 2 : 4;
    for (const ExrFloatSlice& slice : slices) {
      if (slice.channel == c.name()) ours.slice = &slice;
    }
    layout->channels.push_back(ours);
    layout->rowBytes += std::uint64_t(ours.bytes) * std::uint64_t(layout->width);
  }
  return !layout->channels.empty();
}

// The end of the header: after the magic number and version, attributes (name, type, size,
// value) up to an empty name. 0 when the file is not a single-part flat scan-line file.
std::uint64_t headerEnd(const FileBytes& file) {
  const unsigned char* d = file.data.get();
  if (file.size < 8 || le32(d) != 20000630u || d[4] != 2) return 0;
  if ((d[5] & (0x02 | 0x08 | 0x10)) != 0) return 0;  // tiled, deep, multi-part
  std::uint64_t at = 8;
  for (;;) {
    if (at >= file.size) return 0;
    if (d[at] == 0) return at + 1;
    for (int text = 0; text < 2; ++text) {  // the name, then the type
      const void* end =
          std::memchr(d + at, 0, std::size_t(std::min<std::uint64_t>(file.size - at, 256)));
      if (end == nullptr) return 0;
      at = std::uint64_t(static_cast<const unsigned char*>(end) - d) + 1;
    }
    if (file.size - at < 4) return 0;
    const std::uint32_t size = le32(d + at);
    at += 4;
    if (size > file.size - at) return 0;
    at += size;
  }
}

// The most bytes one stored byte can become: deflate's 1032 (zlib's figure), RLE's 64 (a count
// and a byte make at most 128 bytes); NONE stores the samples as they are.
std::uint64_t mostExpansion(Imf::Compression compression) {
  switch (compression) {
    case Imf::RLE_COMPRESSION:
      return 64;
    case Imf::ZIPS_COMPRESSION:
    case Imf::ZIP_COMPRESSION:
      return 1032;
    default:
      return 1;
  }
}

// Every chunk from the offset table, each where the table says, starting with its own row (the
// data window's top `top` on) and of a size that fits the file.
bool chunksOf(const FileBytes& file, int top, int height, int rows, Layout* layout) {
  const std::uint64_t table = headerEnd(file);
  const std::uint64_t count =
      (std::uint64_t(height) + std::uint64_t(rows) - 1) / std::uint64_t(rows);
  if (table == 0 || (file.size - table) / 8 < count) return false;
  const std::uint64_t firstChunk = table + 8 * count;
  const unsigned char* d = file.data.get();
  layout->chunks.reserve(std::size_t(count));
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::uint64_t offset = le64(d + table + 8 * k);
    if (offset < firstChunk || offset > file.size || file.size - offset < 8) return false;
    Chunk chunk;
    chunk.firstRow = int(k * std::uint64_t(rows));
    chunk.rows = std::min(rows, height - chunk.firstRow);
    const std::int64_t y = std::int32_t(le32(d + offset));
    if (y != std::int64_t(top) + chunk.firstRow) return false;
    chunk.packed = le32(d + offset + 4);
    chunk.unpacked = std::uint64_t(chunk.rows) * layout->rowBytes;
    if (chunk.packed > file.size - offset - 8) return false;
    if (chunk.packed < chunk.unpacked &&
        chunk.unpacked / mostExpansion(layout->compression) > chunk.packed) {
      return false;  // more samples than its bytes can hold: a damaged size
    }
    chunk.data = d + offset + 8;
    layout->chunks.push_back(chunk);
  }
  return true;
}

// RLE as OpenEXR's: a negative count n, then -n bytes as they are; a count n >= 0, then one
// byte n + 1 times. False unless it makes exactly `size` bytes.
bool unRle(const unsigned char* in, std::uint64_t inSize, unsigned char* out, std::uint64_t size) {
  std::uint64_t made = 0, at = 0;
  while (at < inSize) {
    const int count = static_cast<signed char>(in[at++]);
    if (count < 0) {
      const std::uint64_t n = std::uint64_t(-count);
      if (inSize - at < n || size - made < n) return false;
      std::memcpy(out + made, in + at, std::size_t(n));
      at += n;
      made += n;
    } else {
      const std::uint64_t n = std::uint64_t(count) + 1;
      if (at >= inSize || size - made < n) return false;
      std::memset(out + made, in[at++], std::size_t(n));
      made += n;
    }
  }
  return made == size;
}

// ZIP and RLE store each byte as its difference from the one before (plus 128), the bytes split
// in two halves (the even-numbered ones first): undone from `in` into `out`. The running sum 16
// bytes at a time (a prefix sum in 4 shifts, then the sum so far added), the halves woven 16 at
// a time; the same bytes as one at a time.
void unPredictAndSplit(unsigned char* in, std::uint64_t size, unsigned char* out) {
  std::uint64_t i = 1;
#if defined(__SSE2__)
  if (size > 16) {
    __m128i sum = _mm_set1_epi8(char(in[0]));
    const __m128i bias = _mm_set1_epi8(char(0x80));
    for (; i + 16 <= size; i += 16) {
      __m128i v = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i)), bias);
      v = _mm_add_epi8(v, _mm_slli_si128(v, 1));
      v = _mm_add_epi8(v, _mm_slli_si128(v, 2));
      v = _mm_add_epi8(v, _mm_slli_si128(v, 4));
      v = _mm_add_epi8(v, _mm_slli_si128(v, 8));
      v = _mm_add_epi8(v, sum);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(in + i), v);
      __m128i last = _mm_srli_si128(v, 15);  // the last byte, then in every lane
      last = _mm_unpacklo_epi8(last, last);
      last = _mm_unpacklo_epi16(last, last);
      sum = _mm_shuffle_epi32(last, 0);
    }
  }
#endif
  for (; i < size; ++i) in[i] = (unsigned char)(int(in[i - 1]) + int(in[i]) - 128);
  const unsigned char* first = in;
  const unsigned char* second = in + (size + 1) / 2;
  std::uint64_t j = 0;  // bytes taken from each half
#if defined(__SSE2__)
  for (; j + 16 <= size / 2; j += 16) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(first + j));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(second + j));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 2 * j), _mm_unpacklo_epi8(a, b));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 2 * j + 16), _mm_unpackhi_epi8(a, b));
  }
#endif
  for (std::uint64_t k = 2 * j; k < size; k += 2) {
    out[k] = first[j];
    if (k + 1 < size) out[k + 1] = second[j];
    ++j;
  }
}

// zlib's Adler-32 of `size` bytes, 16 at a time: the byte sums by _mm_sad_epu8, the sums weighted
// by position by _mm_madd_epi16, reduced modulo 65521 every 5552 bytes as zlib reduces them (so
// no 32-bit lane overflows). The same value as zlib's adler32.
std::uint32_t adler32Of(const unsigned char* p, std::uint64_t size) {
  constexpr std::uint32_t kBase = 65521;
  constexpr std::uint64_t kBlock = 5552 / 16 * 16;
  std::uint64_t a = 1, b = 0;
  while (size > 0) {
    std::uint64_t n = std::min(size, kBlock);
    size -= n;
#if defined(__SSE2__)
    const std::uint64_t vectors = n / 16;
    if (vectors > 0) {
      const __m128i zero = _mm_setzero_si128();
      const __m128i weightsLow = _mm_setr_epi16(16, 15, 14, 13, 12, 11, 10, 9);
      const __m128i weightsHigh = _mm_setr_epi16(8, 7, 6, 5, 4, 3, 2, 1);
      __m128i sums = zero, sumsBefore = zero, weighted = zero;
      for (std::uint64_t k = 0; k < vectors; ++k, p += 16) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        sumsBefore = _mm_add_epi32(sumsBefore, sums);
        sums = _mm_add_epi32(sums, _mm_sad_epu8(v, zero));
        weighted = _mm_add_epi32(weighted, _mm_madd_epi16(_mm_unpacklo_epi8(v, zero), weightsLow));
        weighted = _mm_add_epi32(weighted, _mm_madd_epi16(_mm_unpackhi_epi8(v, zero), weightsHigh));
      }
      alignas(16) std::uint32_t lanes[3][4];
      _mm_store_si128(reinterpret_cast<__m128i*>(lanes[0]), sums);
      _mm_store_si128(reinterpret_cast<__m128i*>(lanes[1]), sumsBefore);
      _mm_store_si128(reinterpret_cast<__m128i*>(lanes[2]), weighted);
      const std::uint64_t byteSum = std::uint64_t(lanes[0][0]) + lanes[0][2];
      const std::uint64_t before = std::uint64_t(lanes[1][0]) + lanes[1][2];
      const std::uint64_t weightedSum =
          std::uint64_t(lanes[2][0]) + lanes[2][1] + lanes[2][2] + lanes[2][3];
      b += a * 16 * vectors + 16 * before + weightedSum;
      a += byteSum;
      n -= 16 * vectors;
    }
#endif
    for (; n > 0; --n) {
      a += *p++;
      b += a;
    }
    a %= kBase;
    b %= kBase;
  }
  return std::uint32_t(b << 16 | a);
}

// Inflates a zlib stream into exactly `size` bytes, accepting what zlib's uncompress accepts
// (a sound header without a preset dictionary, the deflate data ending with the stream, an
// Adler-32 that matches), with the check computed 16 bytes at a time.
class Inflater {
 public:
  Inflater() { ready_ = ::inflateInit2(&stream_, -MAX_WBITS) == Z_OK; }
  ~Inflater() {
    if (ready_) ::inflateEnd(&stream_);
  }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  bool inflate(const unsigned char* in, std::uint64_t inSize, unsigned char* out,
               std::uint64_t size) {
    if (!ready_ || inSize < 6 || inSize - 2 > UINT32_MAX || size > UINT32_MAX) return false;
    const unsigned method = in[0], flags = in[1];
    if ((method & 15) != Z_DEFLATED || (method >> 4) + 8 > MAX_WBITS ||
        (method * 256 + flags) % 31 != 0 || (flags & 0x20) != 0) {
      return false;
    }
    if (::inflateReset(&stream_) != Z_OK) return false;
    stream_.next_in = const_cast<unsigned char*>(in + 2);
    stream_.avail_in = uInt(inSize - 2);
    stream_.next_out = out;
    stream_.avail_out = uInt(size);
    if (::inflate(&stream_, Z_FINISH) != Z_STREAM_END || stream_.total_out != size) return false;
    const std::uint64_t end = 2 + std::uint64_t(stream_.total_in);
    if (inSize - end < 4) return false;
    const unsigned char* check = in + end;
    const std::uint32_t stored = std::uint32_t(check[0]) << 24 | std::uint32_t(check[1]) << 16 |
                                 std::uint32_t(check[2]) << 8 | std::uint32_t(check[3]);
    return stored == adler32Of(out, size);
  }

 private:
  z_stream stream_{};
  bool ready_ = false;
};

// The samples of one chunk, as the file's rows of every channel (little-endian): into `raw` when
// stored compressed (`scratch` its working space), or the file's own bytes. Null when the chunk
// is not as a sound file stores it.
const unsigned char* unpack(const Layout& layout, const Chunk& chunk, Inflater& inflater,
                            unsigned char* scratch, unsigned char* raw) {
  if (chunk.packed == chunk.unpacked) return chunk.data;  // stored as it is
  if (chunk.packed > chunk.unpacked || layout.compression == Imf::NO_COMPRESSION) return nullptr;
  if (layout.compression == Imf::RLE_COMPRESSION) {
    if (!unRle(chunk.data, chunk.packed, scratch, chunk.unpacked)) return nullptr;
  } else {
    if (!inflater.inflate(chunk.data, chunk.packed, scratch, chunk.unpacked)) return nullptr;
  }
  unPredictAndSplit(scratch, chunk.unpacked, raw);
  return raw;
}

// One row of one channel's samples (little-endian, `width` of them) into floats `step` apart.
void halfRow(const unsigned char* in, int width, float* out, std::ptrdiff_t step) {
  for (int x = 0; x < width; ++x, out += step) {
    Imath::half h;
    h.setBits(std::uint16_t(in[2 * x] | in[2 * x + 1] << 8));
    *out = float(h);
  }
}

void floatRow(const unsigned char* in, int width, float* out, std::ptrdiff_t step) {
  if (step == 1) {
    std::memcpy(out, in, std::size_t(width) * 4);
    return;
  }
  for (int x = 0; x < width; ++x, out += step) std::memcpy(out, in + 4 * x, 4);
}

// The samples of one chunk into the slices.
void convert(const Layout& layout, const Chunk& chunk, const unsigned char* samples) {
  static_assert(sizeof(float) == 4, "IEEE single floats");
  const int width = layout.width;
  for (int r = 0; r < chunk.rows; ++r) {
    const std::ptrdiff_t row = chunk.firstRow + r;
    for (const Channel& channel : layout.channels) {
      if (const ExrFloatSlice* slice = channel.slice) {
        float* out = slice->origin + row * slice->yStride;
        if (channel.bytes == 2) {
          halfRow(samples, width, out, slice->xStride);
        } else {
          floatRow(samples, width, out, slice->xStride);
        }
      }
      samples += std::size_t(channel.bytes) * std::size_t(width);
    }
  }
}

// Decodes chunks, taking the next one not yet taken, until none is left or one fails.
void decodeChunks(const Layout& layout, std::atomic<std::size_t>& next, std::atomic<bool>& failed) {
  std::uint64_t most = 0;
  for (const Chunk& chunk : layout.chunks) most = std::max(most, chunk.unpacked);
  std::unique_ptr<unsigned char[]> scratch, raw;
  Inflater inflater;
  for (std::size_t k = next++; k < layout.chunks.size() && !failed; k = next++) {
    const Chunk& chunk = layout.chunks[k];
    if (chunk.packed != chunk.unpacked && !scratch) {
      try {
        scratch.reset(new unsigned char[most]);
        raw.reset(new unsigned char[most]);
      } catch (const std::bad_alloc&) {
        failed = true;  // OpenEXR, reading a line at a time, may need less
        return;
      }
    }
    const unsigned char* samples = unpack(layout, chunk, inflater, scratch.get(), raw.get());
    if (samples == nullptr) {
      failed = true;
      return;
    }
    convert(layout, chunk, samples);
  }
}

// readScanlineExr, which may run out of memory.
bool decodeFile(const std::string& path, const Imf::Header& header,
                const std::vector<ExrFloatSlice>& slices) {
  if (header.hasTileDescription()) return false;
  Layout layout;
  layout.compression = header.compression();
  const int rows = rowsPerChunk(layout.compression);
  const Imath::Box2i& data = header.dataWindow();
  const std::int64_t width = std::int64_t(data.max.x) - data.min.x + 1;
  const std::int64_t height = std::int64_t(data.max.y) - data.min.y + 1;
  if (rows == 0 || width <= 0 || height <= 0 || width > INT32_MAX || height > INT32_MAX) {
    return false;
  }
  layout.width = int(width);
  if (!channelsOf(header, slices, &layout)) return false;
  FileBytes file;
  if (!readFile(path, &file) || !chunksOf(file, data.min.y, int(height), rows, &layout)) {
    return false;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  const std::size_t threads =
      std::min<std::size_t>(layout.chunks.size(), std::size_t(usableCpus().cpus));
  std::vector<std::thread> helpers;
  helpers.reserve(threads);
  try {
    for (std::size_t t = 1; t < threads; ++t) {
      helpers.emplace_back([&] { decodeChunks(layout, next, failed); });
    }
  } catch (const std::system_error&) {
    // No more threads to be had: the ones there are do the chunks.
  }
  decodeChunks(layout, next, failed);
  for (std::thread& helper : helpers) helper.join();
  return !failed;
}

}  // namespace

bool readScanlineExr(const std::string& path, const Imf::Header& header,
                     const std::vector<ExrFloatSlice>& slices) {
  try {
    return decodeFile(path, header, slices);
  } catch (const std::bad_alloc&) {
    return false;  // the file in memory, or its chunk table: OpenEXR's to read or refuse
  }
}

}  // namespace crackfx::io
