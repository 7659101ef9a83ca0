// One demo scene through the OFX plugin: the scene's images become in-memory clips, its tuned
// values (then the user's overrides) become parameter values, and the frames go to EXR files.
#pragma once

#include <string>
#include <vector>

#include "crackfx/status.h"
#include "demo_scenes.h"
#include "job/param_text.h"
#include "job/render_job.h"
#include "job/session.h"

namespace crackfx::demo {

// A rendered frame and the file that holds it.
struct FrameFile {
  int frame = 0;
  std::string path;
};

struct SceneRenderOptions {
  std::string framePattern;              // "out/demo/bowl/frames/bowl.####.exr"
  std::vector<int> frames;               // in render order; empty: the scene's whole range
  int tiles = 1;                         // horizontal strips per frame (same bits as whole)
  std::vector<job::ParamSetting> extra;  // --set values, applied after the scene's own
};

// The scene's tuned values as settings, with `extra` replacing same-named unkeyed values and
// keyed ones added after them.
std::vector<job::ParamSetting> sceneSettings(const DemoScene& scene,
                                             const std::vector<job::ParamSetting>& extra);

// The frames rendered when none are asked for: the scene's range, in order.
std::vector<int> sceneFrames(const DemoScene& scene);

// Renders the scene with crackfx's own effect from `session`. `observer` (may be null) is told
// about each frame; `written` gets every frame written, in render order, even on failure.
Status renderScene(job::Session& session, const DemoScene& scene, const SceneRenderOptions& options,
                   job::FrameObserver* observer, std::vector<FrameFile>* written);

}  // namespace crackfx::demo
