// What a demo scene feeds the effect, as files anyone can reuse: the plate, clean background
// and mattes (PNG to look at, float EXR to render from), the parameter values as a --params
// file, and render.sh, which renders the same frames from those files with `crackfx render`.
#pragma once

#include <string>
#include <vector>

#include "crackfx/status.h"
#include "demo_scenes.h"
#include "job/param_text.h"

namespace crackfx::demo {

// The settings as a `crackfx render --params` file: numbers, booleans, arrays for points and
// colours, strings for choices; keyed settings as {"FRAME": value} objects.
std::string paramsJson(const std::vector<job::ParamSetting>& settings);

// Writes DIR/{plate,background,fh,bh,shadow}.{png,exr}, params.json and render.sh, which
// renders `frames` into its argument (default DIR/../rerender/NAME.####.exr).
Status writeSceneInputs(const std::string& dir, const DemoScene& scene,
                        const std::vector<job::ParamSetting>& settings,
                        const std::vector<int>& frames);

// "0-108" or "20,74,108": the frames as a --frames list.
std::string frameListText(const std::vector<int>& frames);

}  // namespace crackfx::demo
