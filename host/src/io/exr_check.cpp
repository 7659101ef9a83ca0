#include "io/exr_check.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTestFile.h>

#include <algorithm>
#include <exception>
#include <vector>

#include "io/exr_threads.h"

namespace crackfx::io {
namespace {

// Rows decoded per call: a few of OpenEXR's 16-line ZIP blocks (memory stays small).
constexpr int kStripRows = 64;

bool readAllPixels(Imf::InputFile& file) {
  if (!file.isComplete()) return false;
  const Imath::Box2i window = file.header().dataWindow();
  const int width = window.max.x - window.min.x + 1;
  std::vector<std::string> names;
  for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
    names.push_back(it.name());
  }
  if (names.empty() || width <= 0) return false;
  const std::size_t pixel = names.size() * sizeof(float);
  std::vector<float> strip(std::size_t(width) * kStripRows * names.size());
  for (int y0 = window.min.y; y0 <= window.max.y; y0 += kStripRows) {
    const int y1 = std::min(window.max.y, y0 + kStripRows - 1);
    // Slices address pixel (x, y) as base + x * xStride + y * yStride: the strip holds rows
    // y0 ... y1 of columns min.x ... max.x.
    char* base =
        reinterpret_cast<char*>(strip.data()) -
        (std::ptrdiff_t(window.min.x) + std::ptrdiff_t(y0) * width) * std::ptrdiff_t(pixel);
    Imf::FrameBuffer frameBuffer;
    for (std::size_t c = 0; c < names.size(); ++c) {
      frameBuffer.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), pixel,
                                              pixel * std::size_t(width)));
    }
    file.setFrameBuffer(frameBuffer);
    file.readPixels(y0, y1);
  }
  return true;
}

}  // namespace

std::string exrStringAttribute(const std::string& path, const std::string& name) {
  if (!Imf::isOpenExrFile(path.c_str())) return "";
  try {
    Imf::InputFile file(path.c_str());
    const auto* attribute = file.header().findTypedAttribute<Imf::StringAttribute>(name);
    return attribute ? attribute->value() : "";
  } catch (const std::exception&) {
    return "";
  }
}

bool exrReadsWhole(const std::string& path) {
  if (!Imf::isOpenExrFile(path.c_str())) return false;
  useEveryCoreForExr();
  try {
    Imf::InputFile file(path.c_str());
    return readAllPixels(file);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace crackfx::io
