// What each EXR compression costs on a real frame: the time to write it as the render writes it
// (half or float channels as in the file, atomically, synced to disk), its size, and the time
// to read all of it back. The frame is the file named by CRACKFX_BENCH_EXR (a frame of
// `crackfx render`, e.g. with --layers); without it every case is skipped. Writes go to
// CRACKFX_BENCH_DIR (default /tmp). Argument: the compression (io::ExrCompression order). CPU
// time is the whole process's (OpenEXR compresses on its worker threads).
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <benchmark/benchmark.h>
#include <glob.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "io/exr_layers.h"
#include "io/exr_repeat.h"
#include "io/exr_threads.h"

namespace crackfx {
namespace {

const char* const kNames[] = {"none", "rle", "zips", "zip", "piz", "dwaa", "dwab"};

// The frame's channels as 1-channel float images, with the sample type each had in the file.
struct Frame {
  std::vector<std::string> names;
  std::vector<bool> isFloat;
  std::vector<Image> images;
  std::string problem;  // why there is no frame
};

Status readFrame(const std::string& path, Frame& frame) {
  try {
    io::useEveryCoreForExr();
    Imf::InputFile file(path.c_str());
    const Imath::Box2i box = file.header().dataWindow();
    const int width = box.max.x - box.min.x + 1, height = box.max.y - box.min.y + 1;
    Imf::FrameBuffer buffer;
    for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c) {
      frame.names.push_back(c.name());
      frame.isFloat.push_back(c.channel().type == Imf::FLOAT);
      frame.images.emplace_back(width, height, 1);
    }
    for (std::size_t i = 0; i < frame.images.size(); ++i) {
      // Images keep rows bottom first: file row y is image row height - 1 - y.
      // Slices address file row y at base + y * yStride, from the data window's first row.
      const std::ptrdiff_t yStride = -std::ptrdiff_t(sizeof(float)) * width;
      char* top = reinterpret_cast<char*>(frame.images[i].row(height - 1));
      buffer.insert(frame.names[i], Imf::Slice(Imf::FLOAT, top - box.min.y * yStride, sizeof(float),
                                               std::size_t(yStride)));
    }
    file.setFrameBuffer(buffer);
    file.readPixels(box.min.y, box.max.y);
  } catch (const std::exception& e) {
    return Status::error(std::string("cannot read CRACKFX_BENCH_EXR '") + path + "': " + e.what());
  }
  return Status::success();
}

const Frame& frame() {
  static Frame f = [] {
    Frame out;
    const char* path = std::getenv("CRACKFX_BENCH_EXR");
    if (!path) {
      out.problem = "set CRACKFX_BENCH_EXR to a frame of crackfx render (an EXR file)";
      return out;
    }
    Status status = readFrame(path, out);
    if (!status.ok()) out.problem = status.message();
    return out;
  }();
  return f;
}

std::string outputPath(int compression) {
  const char* dir = std::getenv("CRACKFX_BENCH_DIR");
  return std::string(dir ? dir : "/tmp") + "/crackfx_bench_exr_" + kNames[compression] + "_" +
         std::to_string(::getpid()) + ".exr";
}

Status write(int compression, const std::string& path, const Frame& f = frame(),
             const std::shared_ptr<io::ExrRepeats>& repeats = nullptr) {
  std::vector<io::ExrChannel> channels;
  for (std::size_t i = 0; i < f.images.size(); ++i) {
    channels.push_back({f.names[i], &f.images[i], 0, bool(f.isFloat[i])});
  }
  io::ExrWriteOptions options;
  options.compression = io::ExrCompression(compression);
  options.repeats = repeats;
  return io::writeChannelsExrAtomic(path, channels, options);
}

// True, after skipping the case, when there is no frame to write.
bool noFrame(benchmark::State& state) {
  if (frame().problem.empty()) return false;
  state.SkipWithError(frame().problem.c_str());
  return true;
}

void BM_WriteExr(benchmark::State& state) {
  const int compression = int(state.range(0));
  if (noFrame(state)) return;
  const std::string path = outputPath(compression);
  for (auto _ : state) {
    Status status = write(compression, path);
    if (!status.ok()) {
      state.SkipWithError(status.message().c_str());
      break;
    }
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) state.counters["MB"] = double(st.st_size) / 1e6;
  state.SetLabel(kNames[compression]);
  std::remove(path.c_str());
}

void BM_ReadExr(benchmark::State& state) {
  const int compression = int(state.range(0));
  if (noFrame(state)) return;
  const std::string path = outputPath(compression);
  if (Status status = write(compression, path); !status.ok()) {
    state.SkipWithError(status.message().c_str());
    return;
  }
  for (auto _ : state) {
    Frame back;
    Status status = readFrame(path, back);
    if (!status.ok()) {
      state.SkipWithError(status.message().c_str());
      break;
    }
    benchmark::DoNotOptimize(back.images.data());
  }
  state.SetLabel(kNames[compression]);
  std::remove(path.c_str());
}

double processSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// A whole sequence written as crackfx render writes it: the frames named by the glob pattern
// CRACKFX_BENCH_EXR_SEQUENCE (e.g. a shot's frames), in name order, each read (not timed) and
// written with the sequence's ExrRepeats, so that a frame that repeats the one before, or ZIP
// chunks that do, are not compressed again. Counters: the writes' process CPU time per frame
// and for the sequence. Argument: the compression. Measured on the heavily loaded 2-core
// machine, ZIP, the 121 frames of the 1080p house shot: Beauty 5.3 s (44 ms a frame, against
// 73 ms for a frame written alone), --passes 35.0 s (289 ms a frame, against 343 ms). Again
// with nothing else running, Beauty: ZIP 11.4 s of write CPU (93.8 ms a frame), none 6.2 s
// (50.9 ms), RLE 8.0 s (66.4 ms), each file synced to disk.
void BM_WriteSequence(benchmark::State& state) {
  const int compression = int(state.range(0));
  const char* pattern = std::getenv("CRACKFX_BENCH_EXR_SEQUENCE");
  if (pattern == nullptr) {
    state.SkipWithError("set CRACKFX_BENCH_EXR_SEQUENCE to a glob of frames (quoted)");
    return;
  }
  glob_t found{};
  if (::glob(pattern, 0, nullptr, &found) != 0 || found.gl_pathc == 0) {
    state.SkipWithError("CRACKFX_BENCH_EXR_SEQUENCE names no file");
    return;
  }
  const std::string path = outputPath(compression);
  double cpu = 0;
  for (auto _ : state) {
    auto repeats = std::make_shared<io::ExrRepeats>();
    for (std::size_t i = 0; i < found.gl_pathc; ++i) {
      Frame f;
      Status status = readFrame(found.gl_pathv[i], f);
      const double start = processSeconds();
      if (status.ok()) status = write(compression, path, f, repeats);
      cpu += processSeconds() - start;
      if (!status.ok()) {
        state.SkipWithError(status.message().c_str());
        break;
      }
    }
  }
  const double n = double(state.iterations());
  state.counters["frames"] = double(found.gl_pathc);
  state.counters["writeCpuS"] = cpu / n;
  state.counters["writeCpuMsPerFrame"] = 1e3 * cpu / n / double(found.gl_pathc);
  state.SetLabel(kNames[compression]);
  globfree(&found);
  std::remove(path.c_str());
}

void compressions(benchmark::internal::Benchmark* b) {
  b->ArgName("compression");
  for (int c = 0; c < int(std::size(kNames)); ++c) b->Arg(c);
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
}

BENCHMARK(BM_WriteExr)->Apply(compressions);
BENCHMARK(BM_ReadExr)->Apply(compressions);
BENCHMARK(BM_WriteSequence)
    ->ArgName("compression")
    ->Arg(3)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace crackfx
