// What the host runtime asks of the program around it: showing plug-in messages and progress,
// and whether the user asked to stop. The CLI implements it; tests may record calls instead.
#pragma once

#include <string>

namespace crackfx::host {

class HostUi {
 public:
  virtual ~HostUi() = default;
  // `type` is an OFX message type (kOfxMessageError...); `source` names the plug-in or effect.
  virtual void message(const std::string& source, const std::string& type,
                       const std::string& text) = 0;
  virtual void progressStart(const std::string& label) {}
  // `fraction` in [0, 1]; false when the user asked to cancel.
  virtual bool progressUpdate(double fraction) { return true; }
  virtual void progressEnd() {}
  virtual bool aborted() const { return false; }
};

}  // namespace crackfx::host
