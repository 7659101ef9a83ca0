// crackfx_art_measure: the measures of README.md on frames rendered from a test plate, one
// table row per call (measure.sh makes the runs and the tables).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "measures.h"
#include "plane.h"
#include "tool_cli.h"

namespace {

using namespace crackfx::art;

const char kUsage[] =
    "usage: crackfx_art_measure run RUN --sweep FIRST-LAST --rest F,F... [--label TEXT] "
    "[--header]\n"
    "       crackfx_art_measure compare SMALL_RUN LARGE_RUN --sweep FIRST-LAST --frames F,F...\n"
    "                           --cells F --pile F [--label TEXT] [--header]\n"
    "       crackfx_art_measure hole ART FRAME.exr\n"
    "       crackfx_art_measure phase RUN --sweep FIRST-LAST\n"
    "\n"
    "A RUN folder holds art/ (what `crackfx_art write` wrote) and frames/f.####.exr, rendered\n"
    "from it with `crackfx render --passes`: at least Beauty and Motion on the sweep's frames\n"
    "(up to the first whose Motion is not 0), every output on the others. run and compare\n"
    "print one row of a Markdown table (--header: its header first).\n"
    "\n"
    "  run      the crack phase over the sweep (the first frame that differs from the plate, the\n"
    "           first whose Motion is not 0, the frames between), and at each --rest frame the\n"
    "           share of the hole (the mattes grown by 6 px at 512 lines, plus the painted\n"
    "           shadow's matte) that differs from the clean background by more than 0.06 in\n"
    "           summed linear RGB, pixels under pieces (Fragments alpha) or computed shadows (the\n"
    "           Shadow pass) left out; the same for the mattes grown alone; the share of the hole\n"
    "           left out; and the largest motion left, pixels per frame\n"
    "  compare  the same art at a height and at twice it: at each of --frames the larger frame\n"
    "           box-downsized by 2 against the smaller (mean absolute difference of RGB, share of\n"
    "           pixels off by more than 0.06), the piece ids (Depth's piece.id) at --cells and\n"
    "           --pile compared pixel by pixel (share with the same id; share after matching\n"
    "           each cell to the one it overlaps most), and the crack phases' lengths\n"
    "  hole     the hole share of one frame, with the counts behind it\n"
    "  phase    the first frame that differs from the plate and the first whose Motion is not\n"
    "           0, as two numbers (-1: not in the sweep)\n";

int usageError(const std::string& message) {
  return crackfx::art::usageError("crackfx_art_measure", kUsage, message);
}

int fail(const std::string& message) {
  return crackfx::art::inputError("crackfx_art_measure", message);
}

std::string framePath(const std::string& run, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "f.%04d.exr", frame);
  return run + "/frames/" + name;
}

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f%%", 100 * share);
  return text;
}

std::string fixed(double v, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

// The art of a run: its plate, mattes and clean background.
struct Art {
  Plane plate, front, back, shadow, clean;
};

bool readArt(const std::string& folder, Art* art, std::string* error) {
  if (!readExr(folder + "/plate.exr", {"R", "G", "B", "A"}, &art->plate, error) ||
      !readExr(folder + "/fh.exr", {"Y"}, &art->front, error) ||
      !readExr(folder + "/bh.exr", {"Y"}, &art->back, error) ||
      !readExr(folder + "/clean.exr", {"R", "G", "B", "A"}, &art->clean, error)) {
    return false;
  }
  const std::string shadow = folder + "/shadow.exr";
  if (std::filesystem::exists(shadow) && !readExr(shadow, {"Y"}, &art->shadow, error)) {
    return false;
  }
  for (const Plane* p : {&art->front, &art->back, &art->clean}) {
    if (!p->sameSize(art->plate)) {
      *error = "the files of '" + folder + "' differ in size: write them again with crackfx_art";
      return false;
    }
  }
  return true;
}

// The two holes of a plate: the mattes grown, with and without the painted shadow's matte.
struct Holes {
  Plane withShadow, mattesOnly;
};

Holes holesOf(const Art& art) {
  const double r = holeRadius(art.plate.height);
  Holes h;
  h.mattesOnly = holeMask(art.front, art.back, r);
  h.withShadow = art.shadow.empty() ? h.mattesOnly : holeMask(art.front, art.back, r, &art.shadow);
  return h;
}

struct RestFrame {
  Plane beauty, fragmentsAlpha, shadow, motion, ids;
};

bool readRestFrame(const std::string& path, const Plane& like, RestFrame* f, std::string* error) {
  if (!readExr(path, {"R", "G", "B", "A"}, &f->beauty, error) ||
      !readExr(path, {"fragments.A"}, &f->fragmentsAlpha, error) ||
      !readExr(path, {"shadow.Y"}, &f->shadow, error) ||
      !readExr(path, {"motion.X", "motion.Y"}, &f->motion, error) ||
      !readExr(path, {"piece.id"}, &f->ids, error)) {
    return false;
  }
  if (!f->beauty.sameSize(like)) {
    *error = "'" + path + "' is not the plate's size: render it from the run's art";
    return false;
  }
  return true;
}

bool parseInt(const std::string& text, int* out) {
  return parseWhole(text, -1000000, 1000000, out);
}

bool parseList(const std::string& text, std::vector<int>* out) {
  std::stringstream in(text);
  std::string item;
  out->clear();
  while (std::getline(in, item, ',')) {
    int v = 0;
    if (!parseInt(item, &v)) return false;
    out->push_back(v);
  }
  return !out->empty();
}

bool parseRange(const std::string& text, int* first, int* last) {
  const std::size_t dash = text.find('-', 1);
  return dash != std::string::npos && parseInt(text.substr(0, dash), first) &&
         parseInt(text.substr(dash + 1), last) && *first <= *last;
}

// The options every command shares, read from argv after the command's own folders.
struct Options {
  std::vector<std::string> positional;
  std::string label;
  bool header = false;
  int sweepFirst = 0, sweepLast = -1;
  std::vector<int> rest, frames;
  int cells = -1, pile = -1;
};

int parseOptions(const std::vector<std::string>& args, Options* o) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--header") {
      o->header = true;
      continue;
    }
    const bool takesValue = a == "--label" || a == "--sweep" || a == "--rest" || a == "--frames" ||
                            a == "--cells" || a == "--pile";
    if (takesValue && i + 1 >= args.size()) return usageError(a + " needs a value");
    if (a == "--label") {
      o->label = args[++i];
    } else if (a == "--sweep") {
      if (!parseRange(args[++i], &o->sweepFirst, &o->sweepLast)) {
        return usageError("--sweep takes FIRST-LAST frames (e.g. 0-60), not '" + args[i] + "'");
      }
    } else if (a == "--rest" || a == "--frames") {
      if (!parseList(args[++i], a == "--rest" ? &o->rest : &o->frames)) {
        return usageError(a + " takes frames separated by commas, not '" + args[i] + "'");
      }
    } else if (a == "--cells" || a == "--pile") {
      if (!parseInt(args[++i], a == "--cells" ? &o->cells : &o->pile)) {
        return usageError(a + " takes a frame number, not '" + args[i] + "'");
      }
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'");
    } else {
      o->positional.push_back(a);
    }
  }
  return 0;
}

// The crack phase over a run's sweep, reading Beauty and Motion of each frame.
bool sweep(const std::string& run, const Art& art, int first, int last, CrackPhase* phase,
           std::string* error) {
  for (int f = first; f <= last; ++f) {
    Plane beauty, motion;
    if (!readExr(framePath(run, f), {"R", "G", "B", "A"}, &beauty, error) ||
        !readExr(framePath(run, f), {"motion.X", "motion.Y"}, &motion, error)) {
      return false;
    }
    if (!beauty.sameSize(art.plate)) {
      *error = "'" + framePath(run, f) + "' is not the plate's size: render it from the run's art";
      return false;
    }
    phase->see(f, differs(beauty, art.plate), largestMotion(motion) > 0);
    if (phase->complete()) break;
  }
  return true;
}

std::string phaseCells(const CrackPhase& p, int last) {
  const std::string cracked = p.firstCracked >= 0 ? std::to_string(p.firstCracked) : "-";
  const std::string moving =
      p.firstMoving >= 0 ? std::to_string(p.firstMoving) : "> " + std::to_string(last);
  std::string length = "-";
  if (p.complete()) {
    length = std::to_string(p.length());
  } else if (p.firstCracked >= 0) {
    length = "> " + std::to_string(last - p.firstCracked);
  }
  return " " + cracked + " | " + moving + " | " + length + " |";
}

int run(const Options& o) {
  if (o.positional.size() != 1) return usageError("run takes one RUN folder");
  if (o.sweepLast < 0 || o.rest.empty()) return usageError("run needs --sweep and --rest");
  const std::string& dir = o.positional[0];
  if (o.header) {
    std::string h = "| plate | lines | first crack | pieces move | crack frames |";
    std::string rule = "|---|---:|---:|---:|---:|";
    for (int f : o.rest) h += " hole " + std::to_string(f) + " |", rule += "---:|";
    for (int f : o.rest) h += " mattes only " + std::to_string(f) + " |", rule += "---:|";
    h += " left out " + std::to_string(o.rest[0]) + " | motion " + std::to_string(o.rest[0]) + " |";
    rule += "---:|---:|";
    std::printf("%s\n%s\n", h.c_str(), rule.c_str());
  }
  Art art;
  std::string error;
  if (!readArt(dir + "/art", &art, &error)) return fail(error);
  CrackPhase phase;
  if (!sweep(dir, art, o.sweepFirst, o.sweepLast, &phase, &error)) return fail(error);
  const Holes holes = holesOf(art);
  std::vector<HoleShare> withShadow, mattesOnly;
  float motion = 0;
  for (int f : o.rest) {
    RestFrame r;
    if (!readRestFrame(framePath(dir, f), art.plate, &r, &error)) return fail(error);
    withShadow.push_back(
        holeShare(holes.withShadow, r.beauty, art.clean, r.fragmentsAlpha, r.shadow));
    mattesOnly.push_back(
        holeShare(holes.mattesOnly, r.beauty, art.clean, r.fragmentsAlpha, r.shadow));
    if (f == o.rest[0]) motion = largestMotion(r.motion);
  }
  std::string row = "| " + o.label + " | " + std::to_string(art.plate.height) + " |" +
                    phaseCells(phase, o.sweepLast);
  for (const HoleShare& s : withShadow) row += " " + percent(s.share()) + " |";
  for (const HoleShare& s : mattesOnly) row += " " + percent(s.share()) + " |";
  row += " " + percent(withShadow[0].leftOut()) + " | " + fixed(motion, 3) + " |";
  std::printf("%s\n", row.c_str());
  return 0;
}

int compare(const Options& o) {
  if (o.positional.size() != 2) return usageError("compare takes SMALL_RUN and LARGE_RUN");
  if (o.sweepLast < 0 || o.frames.empty() || o.cells < 0 || o.pile < 0) {
    return usageError("compare needs --sweep, --frames, --cells and --pile");
  }
  if (o.header) {
    std::string h = "| plate |", rule = "|---|";
    for (int f : o.frames) {
      h += " MAD " + std::to_string(f) + " | >0.06 " + std::to_string(f) + " |";
      rule += "---:|---:|";
    }
    h += " cells " + std::to_string(o.cells) + " same/matched | pile " + std::to_string(o.pile) +
         " same/matched | crack frames | difference |";
    rule += "---:|---:|---:|---:|";
    std::printf("%s\n%s\n", h.c_str(), rule.c_str());
  }
  const std::string& small = o.positional[0];
  const std::string& large = o.positional[1];
  Art a, b;
  std::string error;
  if (!readArt(small + "/art", &a, &error) || !readArt(large + "/art", &b, &error)) {
    return fail(error);
  }
  if (b.plate.height != 2 * a.plate.height || std::abs(b.plate.width - 2 * a.plate.width) > 1) {
    return fail("'" + large + "' must hold the plate at twice the size of '" + small +
                "': write the art at heights H and 2H");
  }
  // The pixels both sizes draw: the larger may be a column narrower than twice the smaller.
  const int width = std::min(a.plate.width, b.plate.width / 2), height = a.plate.height;
  const auto smallPart = [&](const Plane& p) { return crop(p, width, height); };
  const auto largePart = [&](const Plane& p) { return crop(p, 2 * width, 2 * height); };
  std::string row = "| " + o.label + " |";
  for (int f : o.frames) {
    Plane pa, pb;
    if (!readExr(framePath(small, f), {"R", "G", "B"}, &pa, &error) ||
        !readExr(framePath(large, f), {"R", "G", "B"}, &pb, &error)) {
      return fail(error);
    }
    const PictureDifference d = comparePictures(boxDownsize2(largePart(pb)), smallPart(pa));
    row += " " + fixed(d.meanAbsolute, 4) + " | " + percent(d.shareOver) + " |";
  }
  for (int f : {o.cells, o.pile}) {
    Plane ia, ib;
    if (!readExr(framePath(small, f), {"piece.id"}, &ia, &error) ||
        !readExr(framePath(large, f), {"piece.id"}, &ib, &error)) {
      return fail(error);
    }
    const CellAgreement c = compareCells(smallPart(ia), largePart(ib));
    row += " " + percent(c.sameIds) + " / " + percent(c.matched) + " |";
  }
  CrackPhase pa, pb;
  if (!sweep(small, a, o.sweepFirst, o.sweepLast, &pa, &error) ||
      !sweep(large, b, o.sweepFirst, o.sweepLast, &pb, &error)) {
    return fail(error);
  }
  const auto length = [&](const CrackPhase& p) {
    return p.complete() ? std::to_string(p.length()) : std::string("?");
  };
  row += " " + length(pa) + " / " + length(pb) + " | " +
         (pa.complete() && pb.complete() ? std::to_string(pb.length() - pa.length()) : "?") + " |";
  std::printf("%s\n", row.c_str());
  return 0;
}

int phase(const Options& o) {
  if (o.positional.size() != 1) return usageError("phase takes one RUN folder");
  if (o.sweepLast < 0) return usageError("phase needs --sweep");
  Art art;
  CrackPhase p;
  std::string error;
  if (!readArt(o.positional[0] + "/art", &art, &error) ||
      !sweep(o.positional[0], art, o.sweepFirst, o.sweepLast, &p, &error)) {
    return fail(error);
  }
  std::printf("%d %d\n", p.firstCracked, p.firstMoving);
  return 0;
}

int hole(const Options& o) {
  if (o.positional.size() != 2) return usageError("hole takes ART and FRAME.exr");
  Art art;
  RestFrame r;
  std::string error;
  if (!readArt(o.positional[0], &art, &error) ||
      !readRestFrame(o.positional[1], art.plate, &r, &error)) {
    return fail(error);
  }
  const Holes holes = holesOf(art);
  const auto print = [&](const char* name, const Plane& mask) {
    const HoleShare s = holeShare(mask, r.beauty, art.clean, r.fragmentsAlpha, r.shadow);
    std::printf("%s: %s of %lld counted pixels differ (%lld); %lld in the hole, %s left out\n",
                name, percent(s.share()).c_str(), s.counted, s.differing, s.hole,
                percent(s.leftOut()).c_str());
  };
  print("hole", holes.withShadow);
  print("mattes only", holes.mattesOnly);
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
  Options o;
  if (int rc = parseOptions({args.begin() + 1, args.end()}, &o); rc != 0) return rc;
  if (args[0] == "run") return run(o);
  if (args[0] == "compare") return compare(o);
  if (args[0] == "hole") return hole(o);
  if (args[0] == "phase") return phase(o);
  return usageError("unknown command '" + args[0] + "'");
}
