// crackfx_art: writes the test plates (plates.h) at any height, or lists them.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "plate_files.h"
#include "plates.h"
#include "tool_cli.h"

namespace {

using namespace crackfx::art;

const char kUsage[] =
    "usage: crackfx_art list\n"
    "       crackfx_art write NAME|all --height LINES --out FOLDER [--threads N]\n"
    "\n"
    "Test plates for crackfx: cartoon objects with ink outlines, their mattes and the clean\n"
    "background behind them, drawn in code at any height (16:9 unless the plate says otherwise,\n"
    "the same picture at every size).\n"
    "\n"
    "  list     one line a plate: name, matte, frame shape, outlines (width at 1080 lines,\n"
    "           where the ink lies against the matte's edge), and what is drawn\n"
    "  write    writes plate.exr (RGBA), fh.exr, bh.exr (the front and back mattes),\n"
    "           shadow.exr (the painted shadow's matte, where the plate has one), clean.exr (the\n"
    "           clean background, RGBA) and facts.json into FOLDER (made if missing); with\n"
    "           'all', into FOLDER/NAME/ for every plate\n"
    "  --height LINES   the plate's height, 16 to 8192 pixels; its width is round(LINES x the\n"
    "                   plate's aspect), one more on a plate of odd width when that is even\n"
    "  --threads N      rows drawn on N threads (default 1; the same bits for any N)\n";

int usageError(const std::string& message) {
  return crackfx::art::usageError("crackfx_art", kUsage, message);
}

int fail(const std::string& message) {
  return crackfx::art::inputError("crackfx_art", message);
}

std::string outlines(const Plate& p) {
  std::string s;
  for (const ObjectFacts& o : p.objects) {
    if (!s.empty()) s += ", ";
    char text[96];
    if (o.matteOffPxAt1080 == 0) {
      std::snprintf(text, sizeof text, "%s %g px %s", o.name.c_str(), o.outlinePxAt1080,
                    placementName(o.placement));
    } else {
      std::snprintf(text, sizeof text, "%s %g px %s, matte %+g px", o.name.c_str(),
                    o.outlinePxAt1080, placementName(o.placement), o.matteOffPxAt1080);
    }
    s += text;
  }
  return s;
}

int list() {
  for (const std::string& name : plateNames()) {
    Plate p;
    makePlate(name, &p);
    std::printf("%-7s %-9s %-15s %-38s %s%s\n", name.c_str(), p.matte.c_str(),
                p.sizeWords().c_str(), outlines(p).c_str(), p.summary.c_str(),
                p.drawing.shadowMatte ? " (painted shadow)" : "");
  }
  return 0;
}

int writeOne(const std::string& name, int height, int threads, const std::string& folder) {
  Plate plate;
  if (!makePlate(name, &plate)) {
    return fail("unknown plate '" + name + "': `crackfx_art list` names them");
  }
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return fail("cannot make the folder '" + folder + "': " + ec.message());
  RenderOptions options;
  options.threads = threads;
  options.width = plate.widthAt(height);
  const PlatePlanes planes = render(plate.drawing, height, options);
  std::string error;
  if (!writePlateFiles(plate, planes, folder, &error)) return fail(error);
  return 0;
}

int write(const std::vector<std::string>& args) {
  std::string name, out;
  int height = 0, threads = 1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool hasValue = i + 1 < args.size();
    if ((a == "--height" || a == "--out" || a == "--threads") && !hasValue) {
      return usageError(a + " needs a value");
    }
    if (a == "--height") {
      if (!parseWhole(args[++i], 16, 8192, &height)) {
        return usageError("--height must be a whole number of lines from 16 to 8192, not '" +
                          args[i] + "'");
      }
    } else if (a == "--out") {
      out = args[++i];
    } else if (a == "--threads") {
      if (!parseWhole(args[++i], 1, 256, &threads)) {
        return usageError("--threads must be a whole number from 1 to 256, not '" + args[i] + "'");
      }
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'");
    } else if (name.empty()) {
      name = a;
    } else {
      return usageError("one plate name or 'all', not also '" + a + "'");
    }
  }
  if (name.empty()) return usageError("write needs a plate name or 'all'");
  if (height == 0) return usageError("write needs --height LINES (e.g. --height 512)");
  if (out.empty()) return usageError("write needs --out FOLDER");
  if (name != "all") return writeOne(name, height, threads, out);
  for (const std::string& n : plateNames()) {
    if (int rc = writeOne(n, height, threads, out + "/" + n); rc != 0) return rc;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usageError("a command is needed");
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (args[0] == "list") return args.size() == 1 ? list() : usageError("list takes no arguments");
  if (args[0] == "write") return write({args.begin() + 1, args.end()});
  return usageError("unknown command '" + args[0] + "'");
}
