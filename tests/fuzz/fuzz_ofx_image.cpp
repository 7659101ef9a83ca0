// Images as an OFX host hands them to the plug-in: any bounds, region of definition, row
// bytes (negative too), components and depth over a buffer that holds exactly the rows the
// host says it has. checkLayout and copyToImage either refuse with the clip's name or copy
// without reading outside those rows (ASan watches) into a frame of the region's size; a region
// too big for the memory (256 MiB here) is refused before it is made.
#include <cstdlib>
#include <cstring>
#include <vector>

#include "fuzz_check.h"
#include "image_copy.h"

namespace {

int smallOrAny(crackfx::fuzz::Input& in) {
  const std::uint8_t how = in.byte();
  if (how < 200) return int(how % 40) - 8;  // mostly small, some negative
  return int(in.u32());                     // any int
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::setenv("CRACKFX_MEMORY_LIMIT", "256M", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  crackfx::fuzz::Input in(data, size);
  crackfx::ofx::OfxPixels px;
  px.bounds = {smallOrAny(in), smallOrAny(in), smallOrAny(in), smallOrAny(in)};
  px.rod = {0, 0, smallOrAny(in), smallOrAny(in)};
  const int componentChoices[] = {0, 1, 3, 4, 2};
  const int depthChoices[] = {4, 2, 1, 3, 0};
  px.components = componentChoices[in.byte() % 5];
  px.bytesPerSample = depthChoices[in.byte() % 5];
  const bool topFirst = in.flag();
  const std::int64_t rowBytes = std::int64_t(in.byte() % 200) + (in.flag() ? 0 : 1000);
  // The host's buffer: its rows as it declares them, when that is small enough to hold here.
  const std::int64_t rows = std::int64_t(px.bounds.y2) - px.bounds.y1;
  std::vector<unsigned char> buffer;
  if (rows > 0 && rows * rowBytes <= (1 << 20)) {
    buffer.resize(std::size_t(rows * rowBytes));
    for (std::size_t i = 0; i < buffer.size(); ++i) buffer[i] = in.byte();
    px.rowBytes = topFirst ? -rowBytes : rowBytes;
    px.data = topFirst ? buffer.data() + (rows - 1) * rowBytes : buffer.data();
  } else if (rows > 0 && px.bounds.x2 > px.bounds.x1) {
    return 0;  // a host cannot hand over a buffer it does not have
  }
  std::string note;
  const crackfx::Status layout = crackfx::ofx::checkLayout(px, "Fuzz", note);
  if (!layout.ok()) {
    FUZZ_CHECK(layout.message().find("Fuzz") == 0, layout.message());
    return 0;
  }
  crackfx::Image out;
  const crackfx::Status copied = crackfx::ofx::copyToImage(px, "Fuzz", regionFrame(px), out);
  if (!copied.ok()) {
    FUZZ_CHECK(copied.message().find("Fuzz") == 0, copied.message());
    return 0;
  }
  FUZZ_CHECK(out.width == px.rod.x2 && out.height == px.rod.y2, "frame size");
  FUZZ_CHECK(out.channels == (px.components == 1 ? 1 : 4), "channels");
  return 0;
}
