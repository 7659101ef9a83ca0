#include "io/exr_header_check.h"

#include <OpenEXR/openexr.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "crackfx/memory_limit.h"

namespace crackfx::io {
namespace {

bool startsLikeExr(const std::string& path) {
  unsigned char magic[4] = {0, 0, 0, 0};
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return false;
  const bool read = std::fread(magic, 1, 4, file) == 4;
  std::fclose(file);
  return read && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01;
}

// The core library reports through a callback: keep its first message.
thread_local std::string tError;

extern "C" void keepError(exr_const_context_t, exr_result_t, const char* message) {
  if (tError.empty() && message != nullptr) tError = message;
}

// Opens the file's header with the core library; false when it cannot, or complains on the way
// (the core reads on past some damage, reporting it). `context` is finished by the caller.
bool startRead(const std::string& path, exr_context_t* context) {
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = keepError;
  tError.clear();
  return exr_start_read(context, path.c_str(), &init) == EXR_ERR_SUCCESS && tError.empty();
}

std::int64_t span(int low, int high) {
  return std::int64_t(high) - std::int64_t(low) + 1;
}

Status checkWindows(exr_context_t context, int parts, const std::string& what) {
  for (int part = 0; part < parts; ++part) {
    exr_attr_box2i_t data, display;
    if (exr_get_data_window(context, part, &data) != EXR_ERR_SUCCESS ||
        exr_get_display_window(context, part, &display) != EXR_ERR_SUCCESS) {
      return Status::error("cannot read " + what + ": a part has no data or display window");
    }
    // Decoding holds the data window's channels, the frame its display window.
    const std::int64_t dataW = span(data.min.x, data.max.x), dataH = span(data.min.y, data.max.y);
    const std::int64_t fullW = span(display.min.x, display.max.x);
    const std::int64_t fullH = span(display.min.y, display.max.y);
    if (dataW > 0 && dataH > 0) {
      if (Status s = checkImageSize(what, dataW, dataH, 16.0); !s) return s;
    }
    if (fullW > 0 && fullH > 0) {
      if (Status s = checkImageSize(what, fullW, fullH, 16.0); !s) return s;
    }
  }
  return Status::success();
}

// The part crackfx reads, the first, must be a flat image: a deep part holds a list of samples
// a pixel, which no flat reader takes.
Status checkFirstPartFlat(exr_context_t context, const std::string& what, const std::string& path) {
  exr_storage_t storage = EXR_STORAGE_SCANLINE;
  if (exr_get_storage(context, 0, &storage) != EXR_ERR_SUCCESS) return Status::success();
  if (storage != EXR_STORAGE_DEEP_SCANLINE && storage != EXR_STORAGE_DEEP_TILED) {
    return Status::success();
  }
  return Status::error(what + " is a deep EXR (a list of samples a pixel), which crackfx does " +
                       "not read; give it flattened (oiiotool '" + path +
                       "' --flatten -o flat.exr, or a DeepToImage node)");
}

}  // namespace

Status checkExrHeaders(const std::string& path, const std::string& what) {
  if (!startsLikeExr(path)) return Status::success();
  exr_context_t context = nullptr;
  if (!startRead(path, &context)) {  // a file the core complains about is refused
    exr_finish(&context);
    const std::string why = tError.empty() ? std::string("its header is damaged") : tError;
    return Status::error("cannot read " + what + ": " + why + "; the file is corrupt or truncated");
  }
  int parts = 0;
  Status status = exr_get_count(context, &parts) == EXR_ERR_SUCCESS
                      ? checkWindows(context, parts, what)
                      : Status::error("cannot read " + what + ": it has no parts");
  if (status.ok()) status = checkFirstPartFlat(context, what, path);
  exr_finish(&context);
  return status;
}

bool readExrFrameShape(const std::string& path, int* width, int* height, double* pixelAspectRatio) {
  if (!startsLikeExr(path)) return false;
  exr_context_t context = nullptr;
  exr_attr_box2i_t display;
  float par = 0;
  const bool read = startRead(path, &context) &&
                    exr_get_display_window(context, 0, &display) == EXR_ERR_SUCCESS &&
                    exr_get_pixel_aspect_ratio(context, 0, &par) == EXR_ERR_SUCCESS;
  exr_finish(&context);
  if (!read) return false;
  const std::int64_t w = span(display.min.x, display.max.x), h = span(display.min.y, display.max.y);
  if (w <= 0 || h <= 0 || w > INT32_MAX || h > INT32_MAX) return false;
  *width = int(w);
  *height = int(h);
  *pixelAspectRatio = double(par);
  return true;
}

bool exrDataOutsideDisplay(const std::string& path, std::string* windows) {
  if (!startsLikeExr(path)) return false;
  exr_context_t context = nullptr;
  exr_attr_box2i_t display, data;
  const bool read = startRead(path, &context) &&
                    exr_get_display_window(context, 0, &display) == EXR_ERR_SUCCESS &&
                    exr_get_data_window(context, 0, &data) == EXR_ERR_SUCCESS;
  exr_finish(&context);
  if (!read) return false;
  const bool outside = data.max.x < display.min.x || data.min.x > display.max.x ||
                       data.max.y < display.min.y || data.min.y > display.max.y;
  if (!outside) return false;
  auto box = [](const exr_attr_box2i_t& b) {
    return "(" + std::to_string(b.min.x) + ", " + std::to_string(b.min.y) + ")-(" +
           std::to_string(b.max.x) + ", " + std::to_string(b.max.y) + ")";
  };
  *windows = "data window " + box(data) + ", display window " + box(display);
  return true;
}

}  // namespace crackfx::io

namespace crackfx::io {

bool exrPartsNote(const std::string& path, std::string* note) {
  if (!startsLikeExr(path)) return false;
  exr_context_t context = nullptr;
  int parts = 0;
  std::vector<std::string> names;
  if (startRead(path, &context) && exr_get_count(context, &parts) == EXR_ERR_SUCCESS) {
    for (int part = 0; part < parts; ++part) {
      const char* name = nullptr;
      const bool named = exr_get_name(context, part, &name) == EXR_ERR_SUCCESS && name && *name;
      names.push_back(named ? "'" + std::string(name) + "'" : "part " + std::to_string(part));
    }
  }
  exr_finish(&context);
  if (names.size() < 2) return false;
  std::string list;
  for (std::size_t i = 1; i < names.size() && i <= 4; ++i) list += ", " + names[i];
  if (names.size() > 5) list += ", ...";
  *note = "has " + std::to_string(names.size()) + " parts: only the first, " + names[0] +
          ", is read (not " + list.substr(2) + ")";
  return true;
}

}  // namespace crackfx::io
