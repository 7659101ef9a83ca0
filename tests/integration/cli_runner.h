// Runs the crackfx executable the way a user or a farm does, and reads what it wrote.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "crackfx/image.h"

namespace crackfx::test {

struct RunResult {
  int exitCode = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

// Runs `crackfx ARGS...` in `workDir` with OFX_PLUGIN_PATH and OCIO unset (so only --plugin and
// the build's own plug-in folder count), then with `env` ("NAME=value" entries) set.
RunResult runCrackfx(const std::vector<std::string>& args, const std::string& workDir,
                     const std::vector<std::string>& env = {});

// A fresh empty folder under /tmp, removed by removeTree.
std::string makeTempDir();
void removeTree(const std::string& dir);
std::vector<std::string> listDir(const std::string& dir);  // sorted, without . and ..
std::string readFile(const std::string& path);
bool exists(const std::string& path);

// An EXR read back as RGBA float, row 0 = the top row of the file.
struct ExrImage {
  int width = 0, height = 0;
  std::vector<float> rgba;
  std::string pixelType;  // "half" or "float"
  const float* at(int x, int yFromTop) const {
    return rgba.data() + (std::size_t(yFromTop) * width + x) * 4;
  }
};
bool readExr(const std::string& path, ExrImage* image, std::string* attribute = nullptr,
             const std::string& attributeName = "");

// Every channel of an EXR by name, as float (row 0 = the top row), with its stored type.
struct ExrChannels {
  int width = 0, height = 0;
  std::vector<std::string> names;  // in the file's order
  std::map<std::string, std::vector<float>> values;
  std::map<std::string, std::string> types;  // "half" or "float"
  float at(const std::string& name, int x, int yFromTop) const {
    return values.at(name)[std::size_t(yFromTop) * std::size_t(width) + std::size_t(x)];
  }
};
bool readExrChannels(const std::string& path, ExrChannels* channels);

// Writes an 8-bit PNG (RGB or RGBA) whose rows are given top first, values 0..255.
void writePng(const std::string& path, int width, int height, int channels,
              const std::vector<int>& values);

}  // namespace crackfx::test
