#include "cli/console.h"

#include <unistd.h>

#include <cstdio>

#include "ofxMessage.h"

namespace crackfx::cli {

Console::Console(bool quiet, bool verbose)
    : quiet_(quiet),
      verbose_(verbose),
      terminal_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

double Console::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Console::clearLine() {
  if (lineShown_) {
    std::fputs("\r\033[K", stderr);
    lineShown_ = false;
  }
}

void Console::drawLine() {
  if (!terminal_ || quiet_ || (count_ == 0 && label_.empty())) return;
  if (count_ == 0) {  // progress outside a frame (a bake)
    std::fprintf(stderr, "\r\033[Kcrackfx: %s %3.0f%%", label_.c_str(), fraction_ * 100.0);
  } else {
    double overall = (index_ + fraction_) / count_;
    std::fprintf(stderr, "\r\033[Kcrackfx: frame %d (%d/%d) %3.0f%%%s%s", frame_, index_ + 1,
                 count_, overall * 100.0, label_.empty() ? "" : "  ", label_.c_str());
  }
  std::fflush(stderr);
  lineShown_ = true;
  lastDraw_ = std::chrono::steady_clock::now();
}

void Console::message(const std::string& source, const std::string& type, const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  const char* kind = nullptr;
  if (type == kOfxMessageError || type == kOfxMessageFatal) {
    kind = "error";
  } else if (type == kOfxMessageWarning) {
    kind = quiet_ ? nullptr : "warning";
  } else if (type == kOfxMessageLog) {
    kind = verbose_ ? "log" : nullptr;
  } else {
    kind = quiet_ ? nullptr : "message";
  }
  if (!kind) return;
  clearLine();
  std::fprintf(stderr, "crackfx: %s %s: %s\n", source.c_str(), kind, text.c_str());
  drawLine();
}

void Console::progressStart(const std::string& label) {
  std::lock_guard<std::mutex> lock(mutex_);
  label_ = label;
  fraction_ = 0.0;
  drawLine();
}

bool Console::progressUpdate(double fraction) {
  std::lock_guard<std::mutex> lock(mutex_);
  fraction_ = fraction < 0.0 ? 0.0 : fraction > 1.0 ? 1.0 : fraction;
  // At most ten redraws a second: plug-ins may report progress per row.
  if (std::chrono::steady_clock::now() - lastDraw_ > std::chrono::milliseconds(100)) drawLine();
  return true;
}

void Console::progressEnd() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (count_ == 0) clearLine();
  label_.clear();
  fraction_ = 0.0;
}

void Console::frameStarted(int index, int count, int frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  index_ = index;
  count_ = count;
  frame_ = frame;
  fraction_ = 0.0;
  drawLine();
}

void Console::frameWritten(int index, int count, int, const std::string&) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Frames are written while the next one renders: the line goes on showing that one.
  if (index + 1 == count) clearLine();
}

void Console::error(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  clearLine();
  std::fprintf(stderr, "crackfx: error: %s\n", text.c_str());
}

void Console::warning(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (quiet_) return;
  clearLine();
  std::fprintf(stderr, "crackfx: warning: %s\n", text.c_str());
}

void Console::info(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (quiet_) return;
  clearLine();
  std::fprintf(stderr, "crackfx: %s\n", text.c_str());
}

}  // namespace crackfx::cli
