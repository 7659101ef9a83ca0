#include "io/exr_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iterator>

#include "io/exr_layers.h"
#include "io/temp_files.h"

namespace crackfx::io {
namespace {

// Flushes the file's data to disk so that the rename never exposes an empty file after a crash.
void syncFile(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// The fix for a write that failed with `error` (an errno value, 0 when none was set), after
// the reason the system gave; empty when the reason says all there is.
std::string writeFix(int error) {
  switch (error) {
    case ENOSPC:
    case EDQUOT:
      return "; the disk is full: free space on it or write elsewhere";
    case EISDIR:
      return "; a folder has the file's name: remove it or write elsewhere";
    case EROFS:
      return "; the disk is mounted read-only: write elsewhere";
    default:
      return "";
  }
}

constexpr const char* kCompressionNames[] = {"none", "rle", "zips", "zip", "piz", "dwaa", "dwab"};

}  // namespace

std::string folderOf(const std::string& path) {
  auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

bool parseExrCompression(const std::string& name, ExrCompression* compression) {
  for (std::size_t i = 0; i < std::size(kCompressionNames); ++i) {
    if (name == kCompressionNames[i]) {
      *compression = ExrCompression(i);
      return true;
    }
  }
  return false;
}

std::string exrCompressionNames() {
  std::string names;
  for (const char* name : kCompressionNames)
    names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

Status checkWritableFolder(const std::string& folder) {
  struct stat st;
  if (::stat(folder.c_str(), &st) != 0) {
    return Status::error("output folder '" + folder + "' does not exist; create it (mkdir -p " +
                         folder + ") or choose another --out");
  }
  if (!S_ISDIR(st.st_mode)) {
    return Status::error("output folder '" + folder + "' is not a folder; choose another --out");
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    if (errno == EROFS) {
      return Status::error("output folder '" + folder +
                           "' is on a read-only file system; choose another --out");
    }
    return Status::error("output folder '" + folder +
                         "' is not writable; fix its permissions or choose another --out");
  }
  return Status::success();
}

Status writeFileAtomically(const std::string& path,
                           const std::function<Status(const std::string& temp)>& write) {
  Status status = checkWritableFolder(folderOf(path));
  if (!status.ok()) return status;
  installTempFileCleanup();
  std::string temp = tempPathFor(path);
  int slot = registerTempFile(temp);
  auto fail = [&](const std::string& why, int error) {
    std::remove(temp.c_str());
    unregisterTempFile(slot);
    return Status::error("cannot write '" + path + "': " + why + writeFix(error));
  };
  errno = 0;  // what the write leaves in errno is its own failure's, not an earlier call's
  status = write(temp);
  if (!status.ok()) return fail(status.message(), errno);
  syncFile(temp);
  if (std::rename(temp.c_str(), path.c_str()) != 0) return fail(std::strerror(errno), errno);
  unregisterTempFile(slot);
  return Status::success();
}

Status writeExrAtomic(const std::string& path, const Image& rgba, const ExrWriteOptions& options) {
  if (rgba.channels != 4 || rgba.empty()) {
    return Status::error("cannot write '" + path + "': the frame is empty");
  }
  // OpenEXR's own writer (as for layered files): R, G, B, A of the one image.
  std::vector<ExrChannel> channels;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) channels.push_back({names[c], &rgba, c, options.floatPixels});
  return writeChannelsExrAtomic(path, channels, options);
}

}  // namespace crackfx::io
