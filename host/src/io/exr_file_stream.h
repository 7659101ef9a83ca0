// The file OpenEXR writes a frame into, through POSIX calls that report every failure. OpenEXR's
// own file stream is a std::ofstream whose last buffer is written when the file is closed, in a
// destructor that swallows errors (as does the OutputFile destructor that writes the line offset
// table): on a full disk a small frame "succeeded" as a truncated file. Here every failed write
// is remembered, and close() says whether the whole file reached the disk.
#pragma once

#include <OpenEXR/ImfIO.h>

#include <string>
#include <vector>

#include "crackfx/status.h"

namespace crackfx::io {

class ExrFileStream : public Imf::OStream {
 public:
  // Creates or truncates `path`; throws on failure. `copy` (optional): the file's bytes as they
  // are written, for a caller that keeps the file in memory too.
  explicit ExrFileStream(const std::string& path, std::vector<char>* copy = nullptr);
  ~ExrFileStream() override;
  ExrFileStream(const ExrFileStream&) = delete;
  ExrFileStream& operator=(const ExrFileStream&) = delete;

  void write(const char c[], int n) override;  // throws on failure (and remembers it)
  uint64_t tellp() override;
  void seekp(uint64_t pos) override;

  // After the OutputFile is gone: flushes, syncs and closes; the first failure of the file's
  // life (e.g. "No space left on device"), or success.
  Status close();

 private:
  bool flush();
  void fail(const char* what);

  int fd_ = -1;
  std::vector<char> buffer_;
  uint64_t position_ = 0;  // of buffer_'s first byte in the file
  std::vector<char>* copy_ = nullptr;
  std::string error_;
};

}  // namespace crackfx::io
