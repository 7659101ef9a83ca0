#include "io/exr_file_stream.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace crackfx::io {
namespace {

constexpr std::size_t kBufferBytes = std::size_t(1) << 16;

}  // namespace

ExrFileStream::ExrFileStream(const std::string& path, std::vector<char>* copy)
    : Imf::OStream(path.c_str()), copy_(copy) {
  // 0666 less the umask, as every program creates files: a farm's umask 002 makes frames its
  // group may replace (a requeued task of another user), 077 keeps them private.
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw std::runtime_error(std::strerror(errno));
  buffer_.reserve(kBufferBytes);
}

ExrFileStream::~ExrFileStream() {
  if (fd_ >= 0) ::close(fd_);
}

void ExrFileStream::fail(const char* what) {
  if (error_.empty()) error_ = what;
  throw std::runtime_error(error_);
}

bool ExrFileStream::flush() {
  if (copy_ != nullptr && !buffer_.empty()) {
    if (copy_->size() < position_ + buffer_.size()) copy_->resize(position_ + buffer_.size());
    std::memcpy(copy_->data() + position_, buffer_.data(), buffer_.size());
  }
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n =
        ::pwrite(fd_, buffer_.data() + done, buffer_.size() - done, off_t(position_ + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (error_.empty()) error_ = n < 0 ? std::strerror(errno) : "nothing could be written";
      return false;
    }
    done += std::size_t(n);
  }
  position_ += buffer_.size();
  buffer_.clear();
  return true;
}

void ExrFileStream::write(const char c[], int n) {
  if (!error_.empty()) fail(error_.c_str());
  if (buffer_.size() + std::size_t(n) > kBufferBytes && !flush()) fail(error_.c_str());
  if (std::size_t(n) >= kBufferBytes) {  // a large chunk goes straight to the file
    buffer_.assign(c, c + n);
    if (!flush()) fail(error_.c_str());
    return;
  }
  buffer_.insert(buffer_.end(), c, c + n);
}

uint64_t ExrFileStream::tellp() {
  return position_ + buffer_.size();
}

void ExrFileStream::seekp(uint64_t pos) {
  if (!flush()) fail(error_.c_str());
  position_ = pos;
}

Status ExrFileStream::close() {
  bool ok = error_.empty() && flush();
  if (ok && ::fsync(fd_) != 0) {
    error_ = std::strerror(errno);
    ok = false;
  }
  if (::close(fd_) != 0 && ok) {
    error_ = std::strerror(errno);
    ok = false;
  }
  fd_ = -1;
  return ok ? Status::success() : Status::error(error_);
}

}  // namespace crackfx::io
