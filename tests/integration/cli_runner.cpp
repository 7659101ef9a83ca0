#include "cli_runner.h"

#include <OpenImageIO/imageio.h>
#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace crackfx::test {
namespace {

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

RunResult runCrackfx(const std::vector<std::string>& args, const std::string& workDir,
                     const std::vector<std::string>& env) {
  std::string outFile = workDir + "/.stdout", errFile = workDir + "/.stderr";
  std::string command = "cd " + quote(workDir) + " && env -u OFX_PLUGIN_PATH -u OCIO ";
  for (const auto& assignment : env) command += quote(assignment) + " ";
  command += quote(CRACKFX_EXE);
  for (const auto& arg : args) command += " " + quote(arg);
  command += " >" + quote(outFile) + " 2>" + quote(errFile) + " </dev/null";
  int status = std::system(command.c_str());
  RunResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readFile(outFile);
  result.err = readFile(errFile);
  ::unlink(outFile.c_str());
  ::unlink(errFile.c_str());
  return result;
}

std::string makeTempDir() {
  char pattern[] = "/tmp/crackfx_cli_XXXXXX";
  const char* dir = ::mkdtemp(pattern);
  return dir ? dir : "";
}

void removeTree(const std::string& dir) {
  if (dir.rfind("/tmp/crackfx_cli_", 0) == 0) std::system(("rm -rf " + quote(dir)).c_str());
}

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  if (!d) return names;
  while (dirent* e = ::readdir(d)) {
    std::string name = e->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

bool readExr(const std::string& path, ExrImage* image, std::string* attribute,
             const std::string& attributeName) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return false;
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.nchannels != 4) return false;
  image->width = spec.width;
  image->height = spec.height;
  image->pixelType = spec.format == OIIO::TypeDesc::HALF ? "half" : spec.format.c_str();
  image->rgba.resize(std::size_t(spec.width) * spec.height * 4);
  // Channels in R, G, B, A order whatever the file's order.
  if (!in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, image->rgba.data())) return false;
  if (attribute) *attribute = spec.get_string_attribute(attributeName);
  return true;
}

bool readExrChannels(const std::string& path, ExrChannels* channels) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return false;
  const OIIO::ImageSpec& spec = in->spec();
  *channels = ExrChannels();
  channels->width = spec.width;
  channels->height = spec.height;
  std::size_t n = std::size_t(spec.nchannels);
  std::vector<float> all(std::size_t(spec.width) * std::size_t(spec.height) * n);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) return false;
  for (std::size_t c = 0; c < n; ++c) {
    const std::string& name = spec.channelnames[c];
    OIIO::TypeDesc type = spec.channelformat(int(c));
    channels->names.push_back(name);
    channels->types[name] = type == OIIO::TypeDesc::HALF ? "half" : type.c_str();
    std::vector<float>& v = channels->values[name];
    for (std::size_t i = c; i < all.size(); i += n) v.push_back(all[i]);
  }
  return true;
}

void writePng(const std::string& path, int width, int height, int channels,
              const std::vector<int>& values) {
  std::vector<unsigned char> bytes(values.begin(), values.end());
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  if (channels == 4) spec.attribute("oiio:UnassociatedAlpha", 1);
  auto out = OIIO::ImageOutput::create(path);
  out->open(path, spec);
  out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  out->close();
}

}  // namespace crackfx::test
