// The terminal side of a run: plug-in messages, a progress line when stderr is a terminal
// (quiet otherwise), and the one-line summary.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

#include "job/render_job.h"
#include "ofx/host_ui.h"

namespace crackfx::cli {

class Console : public host::HostUi, public job::FrameObserver {
 public:
  // `quiet`: only errors. `verbose`: also plug-in log messages.
  Console(bool quiet, bool verbose);

  // HostUi
  void message(const std::string& source, const std::string& type,
               const std::string& text) override;
  void progressStart(const std::string& label) override;
  bool progressUpdate(double fraction) override;
  void progressEnd() override;

  // FrameObserver
  void frameStarted(int index, int count, int frame) override;
  void frameWritten(int index, int count, int frame, const std::string& path) override;
  void warning(const std::string& text) override;  // "crackfx: warning: text", unless quiet

  void error(const std::string& text);  // "crackfx: error: text"
  void info(const std::string& text);   // unless quiet
  double elapsedSeconds() const;
  bool isTerminal() const { return terminal_; }

 private:
  void drawLine();  // caller holds mutex_
  void clearLine();

  bool quiet_, verbose_, terminal_;
  std::mutex mutex_;
  bool lineShown_ = false;
  int index_ = 0, count_ = 0, frame_ = 0;
  double fraction_ = 0.0;
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace crackfx::cli
