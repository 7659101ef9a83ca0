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

// render.sh: `crackfx render` of `frames` from the files beside it, into its argument (default
// ../rerender/NAME.####.exr). The program it runs: $CRACKFX when set, else `program` (the
// crackfx that wrote the files) when it still exists, else crackfx on the PATH; without any it
// fails saying how to name one.
std::string renderScript(const DemoScene& scene, const std::vector<int>& frames,
                         const std::string& program);

// Writes DIR/{plate,background,fh,bh,shadow}.{png,exr}, params.json and render.sh (above).
Status writeSceneInputs(const std::string& dir, const DemoScene& scene,
                        const std::vector<job::ParamSetting>& settings,
                        const std::vector<int>& frames, const std::string& program);

// "0-108" or "20,74,108": the frames as a --frames list.
std::string frameListText(const std::vector<int>& frames);

}  // namespace crackfx::demo
