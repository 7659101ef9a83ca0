// Clip files: readImage on any bytes, as a file of the format the first byte picks (OpenEXR's
// own reader for EXRs, OpenImageIO for the rest), read as a plate, a matte or a matte's alpha
// alone. It either gives a frame of finite samples, of the file's display size, or a message;
// never a crash, a hang or an allocation the header alone asked for (the memory limit is 256 MiB
// here, so large declared sizes meet the refusal).
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>

#include "fuzz_check.h"
#include "io/colour.h"
#include "io/image_read.h"

namespace {

std::unique_ptr<crackfx::io::ColourConfig> gColour;
std::string gFolder;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::setenv("CRACKFX_MEMORY_LIMIT", "256M", 1);
  ::unsetenv("OCIO");
  char pattern[] = "/tmp/crackfx_fuzz_image_XXXXXX";
  if (::mkdtemp(pattern) == nullptr) std::abort();
  gFolder = pattern;
  if (!crackfx::io::ColourConfig::loadDefault("", &gColour).ok()) std::abort();
  std::atexit([] { std::system(("rm -rf '" + gFolder + "'").c_str()); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2 || size > 1 << 20) return -1;
  static const char* const kExtensions[] = {".exr", ".png", ".tif", ".hdr", ".ppm", ".exr"};
  const std::uint8_t how = data[0];
  const std::string path = gFolder + "/clip" + kExtensions[(how & 7) % 6];
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), size - 1);

  crackfx::io::ReadRequest request;
  request.path = path;
  request.what = "clip Fuzz";
  request.matte = (how & 8) != 0;
  request.alphaOnly = request.matte && (how & 16) != 0;
  if (how & 32) request.colourSpace = (how & 64) ? "sRGB" : "raw";
  crackfx::io::ReadResult result;
  const crackfx::Status status = crackfx::io::readImage(*gColour, request, &result);
  std::remove(path.c_str());
  if (!status.ok()) {
    FUZZ_CHECK(status.message().find("clip Fuzz") != std::string::npos, status.message());
    return 0;
  }
  const crackfx::Image& image = result.image;
  FUZZ_CHECK(!image.empty(), "an empty image read");
  FUZZ_CHECK(image.channels == (request.alphaOnly ? 1 : 4), std::to_string(image.channels));
  FUZZ_CHECK(image.pixels.size() == image.sampleCount(), "samples");
  for (float v : image.pixels) FUZZ_CHECK(std::isfinite(v), "a sample not finite");
  FUZZ_CHECK(std::isfinite(result.pixelAspectRatio) && result.pixelAspectRatio > 0, "PAR");
  return 0;
}
