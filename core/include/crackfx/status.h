// The one error contract of crackfx::core: functions that can fail on user input return a
// Status; a failed Status carries one sentence that names the thing that is wrong and the fix,
// in words a compositor understands. Invariants (programming errors) are asserts instead.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace crackfx {

class Status {
 public:
  Status() = default;  // success
  static Status success() { return Status(); }
  static Status error(std::string message) { return Status(std::move(message)); }

  bool ok() const { return message_.empty(); }
  explicit operator bool() const { return ok(); }
  const std::string& message() const { return message_; }

 private:
  explicit Status(std::string message)
      : message_(message.empty() ? std::string("unknown error") : std::move(message)) {}
  std::string message_;
};

// Warnings are not errors: the frame is still rendered (e.g. an impact point outside the object
// is snapped to the nearest crack vertex). The plugin posts them, the CLI prints them.
struct Diagnostics {
  std::vector<std::string> warnings;
  void warn(std::string message) { warnings.push_back(std::move(message)); }
};

// A caller's way to stop a render early (an OFX host's abort: the user scrubbed or changed a
// parameter): asked between a frame's stages and between simulation steps; true stops the
// render with cancelledStatus(). Empty: never asked, nothing to pay.
using CancelCheck = std::function<bool()>;
inline bool isCancelled(const CancelCheck& cancel) {
  return cancel && cancel();
}
inline Status cancelledStatus() {
  return Status::error("the render was cancelled before it finished");
}

}  // namespace crackfx
