// The README's parameter guide, written from the plug-in's own parameter table, so the guide
// cannot drift from what hosts are told:
//   crackfx_param_guide                 print the guide (Markdown)
//   crackfx_param_guide --check FILE    exit 1 unless FILE's guide section is the current guide
//   crackfx_param_guide --update FILE   rewrite FILE's guide section (temp file, then rename)
// The section sits between the two marker lines kBegin and kEnd.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "param_table.h"

namespace {

using crackfx::ofx::GroupDef;
using crackfx::ofx::ParamDef;
using crackfx::ofx::ParamKind;
using crackfx::ofx::ParamValue;

constexpr const char* kBegin = "<!-- parameter guide: begin (written by crackfx_param_guide) -->";
constexpr const char* kEnd = "<!-- parameter guide: end -->";

constexpr int kWidth = crackfx::ofx::kReferenceWidth;
constexpr int kHeight = crackfx::ofx::kReferenceHeight;

// A number as a person writes it: whole numbers in full, others to four significant digits,
// never with an exponent for the sizes parameters have.
std::string number(double v) {
  char buf[64];
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.4g", v);
  }
  return buf;
}

std::string percent(double fraction) {
  return number(100.0 * fraction) + "%";
}

std::string defaultText(const ParamDef& def, crackfx::ofx::Settings& defaults) {
  const ParamValue v = crackfx::ofx::readField(def, defaults);
  switch (def.kind) {
    case ParamKind::Real:
    case ParamKind::Integer:
    case ParamKind::Seed:
      return number(v.v[0]);
    case ParamKind::Flag:
      return v.v[0] != 0 ? "on" : "off";
    case ParamKind::Choice: {
      const auto index = std::size_t(v.v[0]);
      return index < def.options.size() ? def.options[index] : "?";
    }
    case ParamKind::Point:
      return percent(v.v[0] / kWidth) + " across, " + percent(v.v[1] / kHeight) + " up";
    case ParamKind::PointY:
      return percent(v.v[1] / kHeight) + " up";
    case ParamKind::Colour:
      return number(v.v[0]) + ", " + number(v.v[1]) + ", " + number(v.v[2]);
    case ParamKind::Folder:
      return v.text.empty() ? "(empty)" : v.text;
  }
  return "";
}

std::string rangeText(const ParamDef& def) {
  switch (def.kind) {
    case ParamKind::Real:
    case ParamKind::Integer:
    case ParamKind::Seed:
    case ParamKind::Colour: {
      const bool low = def.range.min > -1e299, high = def.range.max < 1e299;
      if (low && high) {
        return number(def.range.min) + " to " + number(def.range.max);
      }
      if (low) return "from " + number(def.range.min);
      if (high) return "up to " + number(def.range.max);
      return "any";
    }
    case ParamKind::Choice: {
      std::string s;
      for (const char* option : def.options) s += (s.empty() ? "" : ", ") + std::string(option);
      return s;
    }
    case ParamKind::Flag:
      return "on, off";
    case ParamKind::Point:
    case ParamKind::PointY:
      return "a point on the frame";
    case ParamKind::Folder:
      return "a folder";
  }
  return "";
}

// Table cells may not hold a bare '|'.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string guide() {
  crackfx::ofx::Settings defaults = crackfx::ofx::defaultSettings(kWidth, kHeight);
  std::ostringstream out;
  out << "Every parameter of the effect, group by group as hosts show them, from the same table "
         "the plug-in describes itself with (`crackfx describe "
         "org.crackfx.CartoonCrackShatter` prints it too). The script name is what `--set`, "
         "`--params` and a host's expressions use. Lengths, areas and speeds are in pixels at "
         "1080 lines: the effect uses value x plate height / 1080 (its canonical height, "
         "whatever the proxy scale), so a value means the same share of the frame on any plate "
         "and a 1080-line project's values mean what they always did; points are positions on "
         "the frame, given here as "
         "fractions of it; times are in seconds of effect time (0 at the Start Frame); "
         "colours are scene-linear RGB. Parameters marked *animatable* can be keyframed; a "
         "change to the others rebuilds the cracks and the simulation.\n";
  for (const GroupDef& group : crackfx::ofx::paramGroups()) {
    out << "\n#### " << group.label << "\n\n";
    out << "| Parameter | Default | Range | What it does |\n";
    out << "|---|---|---|---|\n";
    for (const ParamDef& def : crackfx::ofx::paramTable()) {
      if (std::strcmp(def.group, group.name) != 0) continue;
      out << "| " << cell(def.label) << "<br>`" << def.name << "`"
          << (def.animates ? "<br>*animatable*" : "") << " | " << cell(defaultText(def, defaults))
          << " | " << cell(rangeText(def)) << " | " << cell(def.hint) << " |\n";
    }
  }
  return out.str();
}

bool readFile(const char* path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return bool(in) || in.eof();
}

// The text between the marker lines (exclusive), as offsets; false without both markers.
bool findSection(const std::string& text, std::size_t& from, std::size_t& to) {
  const std::size_t begin = text.find(kBegin);
  if (begin == std::string::npos) return false;
  from = text.find('\n', begin);
  to = text.find(kEnd, begin);
  if (from == std::string::npos || to == std::string::npos || to < from) return false;
  ++from;
  return true;
}

int usage() {
  std::fprintf(stderr,
               "usage: crackfx_param_guide [--check FILE | --update FILE]\n"
               "Prints the parameter guide, checks that FILE holds it between the lines\n  %s\n  "
               "%s\nor rewrites that section of FILE.\n",
               kBegin, kEnd);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string text = guide();
  if (argc == 1) {
    std::fputs(text.c_str(), stdout);
    return 0;
  }
  if (argc != 3) return usage();
  const bool check = std::strcmp(argv[1], "--check") == 0;
  if (!check && std::strcmp(argv[1], "--update") != 0) return usage();
  const char* path = argv[2];
  std::string file;
  if (!readFile(path, file)) {
    std::fprintf(stderr, "crackfx_param_guide: cannot read %s\n", path);
    return 1;
  }
  std::size_t from = 0, to = 0;
  if (!findSection(file, from, to)) {
    std::fprintf(stderr,
                 "crackfx_param_guide: %s has no parameter guide section (the lines %s and %s)\n",
                 path, kBegin, kEnd);
    return 1;
  }
  const bool current = file.compare(from, to - from, text) == 0;
  if (check) {
    if (current) return 0;
    std::fprintf(stderr,
                 "crackfx_param_guide: the parameter guide in %s is out of date with the "
                 "plug-in's parameters; update it with: cmake --build BUILD_DIR --target "
                 "update_param_guide\n",
                 path);
    return 1;
  }
  if (current) return 0;
  const std::string updated = file.substr(0, from) + text + file.substr(to);
  const std::string temp = std::string(path) + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << updated;
    if (!out.flush()) {
      std::fprintf(stderr, "crackfx_param_guide: cannot write %s\n", temp.c_str());
      std::remove(temp.c_str());
      return 1;
    }
  }
  if (std::rename(temp.c_str(), path) != 0) {
    std::fprintf(stderr, "crackfx_param_guide: cannot replace %s\n", path);
    std::remove(temp.c_str());
    return 1;
  }
  return 0;
}
