#include "sim_store.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include "crackfx/key.h"

namespace crackfx::ofx {

namespace {

constexpr std::uint64_t kMaxFileBytes = std::uint64_t(4) << 30;
constexpr const char* kTempMark = ".tmp-";
constexpr std::chrono::hours kStaleTemporaryAge{24};

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// A name no other writer (thread or process) uses at the same time.
std::string temporarySuffix() {
  static std::atomic<std::uint64_t> counter{0};
  KeyBuilder salt(0x74656d70);
  salt.add(std::uint64_t(std::chrono::steady_clock::now().time_since_epoch().count()));
  salt.add(std::uint64_t(std::hash<std::thread::id>()(std::this_thread::get_id())));
  salt.add(std::uint64_t(::getpid())).add(++counter);
  return kTempMark + hex16(salt.value());
}

// Whether `name` is one of temporarySuffix's files: NAME, the mark, 16 hex digits.
bool isTemporaryName(const std::string& name) {
  const std::size_t mark = name.rfind(kTempMark);
  if (mark == std::string::npos || mark == 0) return false;
  const std::string digits = name.substr(mark + std::strlen(kTempMark));
  return digits.size() == 16 && digits.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// A writer killed while saving (SIGKILL, a dead node) leaves its temporary file. The name
// does not say whether its writer runs, and the folder may be shared by machines, so only files
// unchanged for a day are taken: a live save writes, syncs and renames its file in one call.
void removeStaleTemporaryFiles(const std::filesystem::path& folder) {
  std::error_code ec;
  const auto oldest = std::filesystem::file_time_type::clock::now() - kStaleTemporaryAge;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    std::error_code fileEc;
    if (!isTemporaryName(it->path().filename().string()) || !it->is_regular_file(fileEc)) {
      continue;
    }
    const auto written = it->last_write_time(fileEc);
    if (!fileEc && written < oldest) std::filesystem::remove(it->path(), fileEc);
  }
}

}  // namespace

bool FolderStore::load(const std::string& name, std::vector<unsigned char>& out) {
  const std::filesystem::path path = std::filesystem::path(folder_) / name;
  std::FILE* f = std::fopen(path.string().c_str(), "rb");
  if (!f) return false;
  bool ok = std::fseek(f, 0, SEEK_END) == 0;
  const long size = ok ? std::ftell(f) : -1;
  ok = ok && size >= 0 && std::uint64_t(size) <= kMaxFileBytes && std::fseek(f, 0, SEEK_SET) == 0;
  if (ok) {
    out.resize(std::size_t(size));
    ok = std::fread(out.data(), 1, out.size(), f) == out.size();
  }
  std::fclose(f);
  return ok;
}

Status FolderStore::save(const std::string& name, const std::vector<unsigned char>& bytes) {
  std::error_code ec;
  const std::filesystem::path path = std::filesystem::path(folder_) / name;
  std::filesystem::create_directories(path.parent_path(), ec);
  removeStaleTemporaryFiles(path.parent_path());
  std::filesystem::path tmp = path;
  tmp += temporarySuffix();
  std::FILE* f = std::fopen(tmp.string().c_str(), "wb");
  if (!f) {
    return Status::error("cannot create a file in " + path.parent_path().string() + ": " +
                         std::strerror(errno));
  }
  // The reason of the first step that fails (a full disk fails the write, the flush or the sync).
  int error = 0;
  auto step = [&error](bool done) {
    if (!done && error == 0) error = errno != 0 ? errno : EIO;
    return done;
  };
  bool ok = step(std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size()) &&
            step(std::fflush(f) == 0) && step(::fsync(::fileno(f)) == 0);
  ok = step(std::fclose(f) == 0) && ok;
  if (ok) {
    std::filesystem::rename(tmp, path, ec);
    if (ec) error = ec.value();
    ok = !ec;
  }
  if (ok) return Status::success();
  std::filesystem::remove(tmp, ec);
  return Status::error("cannot write " + path.string() + ": " + std::strerror(error));
}

Status checkCacheFolderWritable(const std::string& folder) {
  if (folder.empty()) return Status::success();
  // The folder, or the nearest folder above it that exists (save creates the rest).
  std::error_code ec;
  std::filesystem::path existing = folder;
  while (!existing.empty() && !std::filesystem::exists(existing, ec)) {
    existing = existing.parent_path();
  }
  if (existing.empty()) existing = ".";
  const bool folderThere = std::filesystem::is_directory(existing, ec);
  if (folderThere && ::access(existing.c_str(), W_OK) == 0) return Status::success();
  const std::string why = folderThere ? "'" + existing.string() + "' is not writable"
                                      : "'" + existing.string() + "' is a file, not a folder";
  return Status::error("Cache Folder '" + folder + "' cannot keep this render's simulation (" +
                       why + "), so each new process simulates it again: choose a folder it " +
                       "can write, or bake the shot where it can");
}

std::shared_ptr<SimulationStore> folderStore(const std::string& folder) {
  if (folder.empty()) return nullptr;
  return std::make_shared<FolderStore>(folder);
}

}  // namespace crackfx::ofx
