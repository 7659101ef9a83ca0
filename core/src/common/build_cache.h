// The one "build once" cache of core: values keyed by a KeyBuilder key, built by the first caller
// that asks for a key (outside the lock) while later callers for the same key wait for that
// build instead of repeating it. Least recently used finished entries are dropped beyond a count
// (and, when given, a byte budget); holders of a shared_ptr keep theirs alive. A failed build is
// reported to everyone waiting for it and not kept: the next request builds again.
// Thread safe.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <string>

#include "crackfx/status.h"

namespace crackfx::detail {

template <class T>
class BuildCache {
 public:
  using Builder = std::function<Status(std::shared_ptr<T>&)>;
  using Size = std::function<std::size_t(const T&)>;  // bytes an entry holds (may grow)

  // `what` names the cached things in messages ("the scene").
  BuildCache(const char* what, std::size_t capacity, std::size_t maxBytes = 0, Size size = {})
      : what_(what), capacity_(capacity), maxBytes_(maxBytes), size_(std::move(size)) {}

  Status get(std::uint64_t key, const Builder& build, std::shared_ptr<T>& out) {
    std::shared_ptr<Entry> entry;
    bool mine = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = entries_.find(key);
      if (it == entries_.end()) {
        entry = std::make_shared<Entry>();
        entry->future = entry->promise.get_future().share();
        entries_[key] = entry;
        mine = true;
      } else {
        entry = it->second;
      }
      entry->lastUse = ++clock_;
      if (!mine && maxBytes_ > 0) evict();  // entries may have grown since they were built
    }
    if (mine) finish(key, entry, build);
    const Result& r = entry->future.get();
    out = r.value;
    return r.status;
  }

  // Drops every finished entry (ones being built finish for their callers).
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end();) {
      it = ready(*it->second) ? entries_.erase(it) : std::next(it);
    }
  }

 private:
  struct Result {
    Status status;
    std::shared_ptr<T> value;
  };
  struct Entry {
    std::promise<Result> promise;
    std::shared_future<Result> future;
    std::uint64_t lastUse = 0;
  };

  void finish(std::uint64_t key, const std::shared_ptr<Entry>& entry, const Builder& build) {
    Result r;
    try {
      r.status = build(r.value);
    } catch (const std::bad_alloc&) {  // the process's limit, not a fault of the build
      r.status = Status::error("ran out of memory while building " + what_ +
                               "; give the render more (ulimit -v and -d, the cgroup's limit), "
                               "or run fewer renders at once on this machine");
    } catch (const std::exception& e) {
      r.status = Status::error("internal error while building " + what_ + ": " + e.what());
    } catch (...) {
      r.status = Status::error("internal error while building " + what_);
    }
    const bool failed = !r.status;
    entry->promise.set_value(std::move(r));
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(key);
    if (failed && it != entries_.end() && it->second == entry) entries_.erase(it);
    evict();
  }

  static bool ready(const Entry& e) {
    return e.future.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  }

  std::size_t bytes() const {
    std::size_t total = 0;
    if (!size_) return total;
    for (const auto& [key, entry] : entries_) {
      if (!ready(*entry)) continue;
      const std::shared_ptr<T>& value = entry->future.get().value;
      if (value) total += size_(*value);
    }
    return total;
  }

  // Under the lock: the least recently used finished entries go while over the count or bytes;
  // the most recently used one always stays.
  void evict() {
    while (entries_.size() > 1 &&
           (entries_.size() > capacity_ || (maxBytes_ > 0 && bytes() > maxBytes_))) {
      auto oldest = entries_.end();
      std::uint64_t newest = 0;
      for (const auto& [key, entry] : entries_) newest = std::max(newest, entry->lastUse);
      for (auto it = entries_.begin(); it != entries_.end(); ++it) {
        if (ready(*it->second) && it->second->lastUse != newest &&
            (oldest == entries_.end() || it->second->lastUse < oldest->second->lastUse)) {
          oldest = it;
        }
      }
      if (oldest == entries_.end()) return;  // all still building
      entries_.erase(oldest);
    }
  }

  const std::string what_;
  const std::size_t capacity_;
  const std::size_t maxBytes_;
  const Size size_;
  std::mutex mutex_;
  std::map<std::uint64_t, std::shared_ptr<Entry>> entries_;
  std::uint64_t clock_ = 0;
};

}  // namespace crackfx::detail
