// Colour conversion to scene-linear through OpenColorIO. OCIO types stay in colour.cpp.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "crackfx/status.h"

namespace crackfx::io {

class ColourConfig {
 public:
  ~ColourConfig();
  ColourConfig(const ColourConfig&) = delete;
  ColourConfig& operator=(const ColourConfig&) = delete;

  // The config a render uses: $OCIO when set, else crackfx's config.ocio beside the executable
  // (<exeDir>/ocio/config.ocio in a build tree, <exeDir>/../share/crackfx/ocio/config.ocio once
  // installed), else the copy of that file built into the program.
  static Status loadDefault(const std::string& exeDir, std::unique_ptr<ColourConfig>* out);
  static Status loadFile(const std::string& path, std::unique_ptr<ColourConfig>* out);
  static Status loadText(const std::string& text, const std::string& origin,
                         std::unique_ptr<ColourConfig>* out);

  // Where the config came from (a path, or "built-in").
  const std::string& origin() const { return origin_; }
  bool hasColourSpace(const std::string& name) const;
  bool isData(const std::string& name) const;
  // True when converting `name` to scene-linear changes no value (data, or the same space).
  bool isNoOp(const std::string& name) const;
  std::vector<std::string> colourSpaceNames() const;

  // Converts `pixels` RGBA pixels in place from `colourSpace` to the scene-linear role; alpha
  // is untouched. Colour values must be unassociated (not premultiplied).
  // Thread safety: may be called from several threads at once.
  Status toSceneLinear(const std::string& colourSpace, float* rgba, std::size_t pixels) const;

 private:
  struct Impl;
  ColourConfig(std::unique_ptr<Impl> impl, std::string origin);
  std::unique_ptr<Impl> impl_;
  std::string origin_;
};

}  // namespace crackfx::io
