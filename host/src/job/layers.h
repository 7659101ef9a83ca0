// `crackfx render --layers`: an effect renders one RGBA image per render, so a multi-pass EXR
// is made by rendering each frame once per option of a choice parameter (by default "output")
// and writing every option's image as named channels of one file.
//
//   --layers                      every option of "output"
//   --layers output=Beauty,Shadow  some options (labels or indices), rendered in option order
//   --layers view                 every option of another choice parameter
//
// Channel names: Beauty is R,G,B,A; known labels have standard names (Fragments
// fragments.R/G/B/A, Shadow shadow.Y from red, Crack Matte crack.A from alpha, Fragment ID
// id.R/G/B/A, Depth Z from red, Motion motion.X/motion.Y from red/green); any other label is
// <label lowercased, without spaces>.R/G/B/A, except that without a Beauty layer the first such
// layer is R,G,B,A. Depth and motion are always 32-bit float; the rest half unless --float.
#pragma once

#include <string>
#include <vector>

#include "crackfx/status.h"
#include "ofx/param.h"

namespace crackfx::job {

constexpr const char* kDefaultLayerParam = "output";

// What --layers asked for: a parameter and some of its options (empty: all of them).
struct LayerRequest {
  std::string param = kDefaultLayerParam;
  std::vector<std::string> options;  // as typed: labels or indices
  std::string text;                  // the option's value, for messages
};

// Parses the value of --layers ("" , "PARAM" or "PARAM=OPTION,OPTION...").
Status parseLayerRequest(const std::string& text, LayerRequest* request);

// One channel of the file: `component` (0 R, 1 G, 2 B, 3 A) of a layer's RGBA render.
struct LayerChannel {
  std::string name;  // EXR channel name, e.g. "shadow.Y"
  int component = 0;
  bool alwaysFloat = false;  // depth and motion: 32-bit float even when the file is half
};

struct Layer {
  int option = 0;     // the choice value rendered
  std::string label;  // its label, e.g. "Crack Matte"
  std::vector<LayerChannel> channels;
};

struct LayerPlan {
  std::string param;
  std::vector<Layer> layers;  // in option order: the order they are rendered in
};

// The channels of option `option`, labelled `label`; `rgba` makes it R,G,B,A whatever its label.
std::vector<LayerChannel> layerChannels(const std::string& label, int option, bool rgba);

// Checks the request against the effect's parameters (a choice parameter, options it has,
// none twice) and names every channel (no two the same).
Status planLayers(const host::ParamSet& params, const std::string& pluginId,
                  const LayerRequest& request, LayerPlan* plan);

// "output: Beauty=R,G,B,A; Shadow=shadow.Y; ..." (the file's crackfx:layers attribute).
std::string describeLayers(const LayerPlan& plan);

}  // namespace crackfx::job
