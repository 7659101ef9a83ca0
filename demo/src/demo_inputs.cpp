#include "demo_inputs.h"

#include <cstdlib>

#include "job/json.h"
#include "picture_files.h"

namespace crackfx::demo {
namespace {

bool isNumber(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return *end == '\0' && text.find_first_of("nNiI") == std::string::npos;  // no nan, inf
}

// A value as JSON, the way loadParamsFile turns it back into the same text.
std::string jsonValue(const std::string& text) {
  if (text == "true" || text == "false") return text;
  if (isNumber(text)) return job::jsonNumber(std::strtod(text.c_str(), nullptr));
  if (text.find(',') != std::string::npos) {
    std::string items;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t comma = text.find(',', start);
      if (comma == std::string::npos) comma = text.size();
      const std::string item = text.substr(start, comma - start);
      if (!isNumber(item)) return job::jsonQuote(text);
      items += (items.empty() ? "" : ", ") + job::jsonNumber(std::strtod(item.c_str(), nullptr));
      start = comma + 1;
    }
    return "[" + items + "]";
  }
  return job::jsonQuote(text);
}

// Single-quoted for sh.
std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string paramsJson(const std::vector<job::ParamSetting>& settings) {
  std::string out = "{\n";
  bool first = true;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const job::ParamSetting& s = settings[i];
    bool hasKeys = false, seen = false;
    for (std::size_t j = 0; j < settings.size(); ++j) {
      if (settings[j].name != s.name) continue;
      hasKeys = hasKeys || settings[j].keyed;
      seen = seen || j < i;
    }
    if (seen) continue;  // written with its first occurrence
    std::string value;
    if (hasKeys) {
      for (const job::ParamSetting& k : settings) {
        if (k.name != s.name || !k.keyed) continue;
        value += std::string(value.empty() ? "{" : ", ") +
                 job::jsonQuote(job::jsonNumber(k.frame)) + ": " + jsonValue(k.text);
      }
      value += "}";
    } else {
      for (const job::ParamSetting& v : settings) {
        if (v.name == s.name) value = jsonValue(v.text);  // the last one wins, as in applySettings
      }
    }
    out += std::string(first ? "" : ",\n") + "  " + job::jsonQuote(s.name) + ": " + value;
    first = false;
  }
  return out + "\n}\n";
}

std::string renderScript(const DemoScene& scene, const std::vector<int>& frames,
                         const std::string& program) {
  const std::string d = "\"$here\"/";
  return "#!/bin/sh\n"
         "# The " +
         scene.name +
         " demo rendered from these files with `crackfx render`: the same\n"
         "# frames, bit for bit, as `crackfx demo " +
         scene.name +
         "` made.\n"
         "#   sh render.sh [OUTPUT]   (default: ../rerender/" +
         scene.name +
         ".####.exr)\n"
         "# The program: $CRACKFX when set, else the crackfx that wrote these files, else crackfx\n"
         "# on the PATH. Render options may follow OUTPUT, e.g. --threads 1 or --tiles 4.\n"
         "set -e\n"
         "here=$(dirname \"$0\")\n"
         "writer=" +
         shellQuote(program) +
         "\n"
         "if [ -n \"${CRACKFX:-}\" ]; then program=$CRACKFX\n"
         "elif [ -x \"$writer\" ]; then program=$writer\n"
         "elif command -v crackfx >/dev/null 2>&1; then program=crackfx\n"
         "else\n"
         "  echo \"render.sh: no crackfx: the one that wrote these files ($writer) is gone and "
         "\"\\\n"
         "\"none is on the PATH; set CRACKFX=/path/to/crackfx or add its folder to the PATH\" >&2\n"
         "  exit 127\n"
         "fi\n"
         "out=${1:-\"$here\"/../rerender/" +
         scene.name +
         ".####.exr}\n"
         "[ $# -gt 0 ] && shift\n"
         "mkdir -p \"$(dirname \"$out\")\"\n"
         "exec \"$program\" render \\\n"
         "  --clip Source=" +
         d + "plate.exr --clip Background=" + d +
         "background.exr \\\n"
         "  --clip FrontMatte=" +
         d + "fh.exr --clip BackMatte=" + d +
         "bh.exr \\\n"
         "  --clip ShadowMatte=" +
         d +
         "shadow.exr \\\n"
         "  --params " +
         d + "params.json --fps " + job::jsonNumber(scene.framesPerSecond) + " --frames " +
         shellQuote(frameListText(frames)) +
         " \\\n"
         "  --out \"$out\" \"$@\"\n";
}

std::string frameListText(const std::vector<int>& frames) {
  std::string out;
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    out += (out.empty() ? "" : ",") + std::to_string(frames[i]);
    if (j > i) out += "-" + std::to_string(frames[j]);
    i = j + 1;
  }
  return out;
}

Status writeSceneInputs(const std::string& dir, const DemoScene& scene,
                        const std::vector<job::ParamSetting>& settings,
                        const std::vector<int>& frames, const std::string& program) {
  const std::pair<const char*, const DemoImage*> images[] = {{"plate", &scene.plate},
                                                             {"background", &scene.background},
                                                             {"fh", &scene.frontMatte},
                                                             {"bh", &scene.backMatte},
                                                             {"shadow", &scene.shadowMatte}};
  for (const auto& [name, image] : images) {
    for (const char* ext : {".png", ".exr"}) {
      const std::string path = dir + "/" + name + ext;
      Status status = writeDemoImage(path, *image);
      if (!status.ok()) return status;
    }
  }
  const std::pair<std::string, std::string> texts[] = {
      {"params.json", paramsJson(settings)}, {"render.sh", renderScript(scene, frames, program)}};
  for (const auto& [name, text] : texts) {
    const std::string path = dir + "/" + name;
    Status status = writeTextFile(path, text, name == "render.sh");
    if (!status.ok()) return status;
  }
  return Status::success();
}

}  // namespace crackfx::demo
