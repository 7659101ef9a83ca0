#include "job/farm_plan.h"

#include <algorithm>

namespace crackfx::job {

std::vector<std::string> FarmPlan::bakeCommand() const {
  std::vector<std::string> argv = program;
  argv.push_back("bake");
  argv.insert(argv.end(), renderArgs.begin(), renderArgs.end());
  if (!cacheFolder.empty()) argv.insert(argv.end(), {"--set", "cacheFolder=" + cacheFolder});
  return argv;
}

std::vector<std::string> FarmPlan::chunkCommand(const FarmChunk& chunk) const {
  std::vector<std::string> argv = program;
  argv.push_back("render");
  argv.insert(argv.end(), renderArgs.begin(), renderArgs.end());
  if (!cacheFolder.empty()) argv.insert(argv.end(), {"--set", "cacheFolder=" + cacheFolder});
  argv.insert(argv.end(), {"--frames", chunk.framesText, "--resume"});
  return argv;
}

std::vector<FarmChunk> splitIntoChunks(const std::vector<int>& frames, int size) {
  std::vector<FarmChunk> chunks;
  const std::size_t step = std::size_t(std::max(1, size));
  for (std::size_t at = 0; at < frames.size(); at += step) {
    FarmChunk chunk;
    chunk.index = int(chunks.size());
    chunk.frames.assign(frames.begin() + long(at),
                        frames.begin() + long(std::min(frames.size(), at + step)));
    chunk.framesText = frameListText(chunk.frames);
    chunks.push_back(std::move(chunk));
  }
  return chunks;
}

std::string frameListText(const std::vector<int>& frames) {
  if (frames.empty()) return "";
  if (frames.size() == 1) return std::to_string(frames[0]);
  const int spacing = frames[1] - frames[0];
  bool even = spacing > 0;
  for (std::size_t i = 2; i < frames.size() && even; ++i) {
    even = frames[i] - frames[i - 1] == spacing;
  }
  if (even) {
    std::string text = std::to_string(frames.front()) + "-" + std::to_string(frames.back());
    return spacing == 1 ? text : text + "x" + std::to_string(spacing);
  }
  std::string text;
  for (int frame : frames) text += (text.empty() ? "" : ",") + std::to_string(frame);
  return text;
}

std::string shellQuote(const std::string& word) {
  const bool safe = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           std::string("@%+=:,./_-").find(c) != std::string::npos;
  });
  if (safe) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string shellCommand(const std::vector<std::string>& argv) {
  std::string text;
  for (const std::string& word : argv) text += (text.empty() ? "" : " ") + shellQuote(word);
  return text;
}

}  // namespace crackfx::job
