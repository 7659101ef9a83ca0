// `crackfx render --passes`: an effect renders one RGBA image per render, so a multi-pass EXR
// is made by rendering each frame once per option of a choice parameter (by default "output")
// and writing every option's image as named channels of one file.
//
//   --passes                      every option of "output"
//   --passes output=Beauty,Shadow  some options (labels or indices), rendered in option order
//   --passes view                 every option of another choice parameter
//
// Channel names: Beauty is R,G,B,A; known labels have standard names (Fragments
// fragments.R/G/B/A, Shadow shadow.Y from red, Crack Matte crack.A from alpha, Fragment ID
// id.R/G/B/A, Depth Z from red, Motion motion.X/motion.Y from red/green); any other label is
// <label lowercased, without spaces>.R/G/B/A, except that without a Beauty pass the first such
// pass is R,G,B,A. Depth and motion are always 32-bit float; the rest half unless --float.
#pragma once

#include <string>
#include <vector>

#include "crackfx/status.h"
#include "ofx/param.h"

namespace crackfx::job {

constexpr const char* kDefaultPassParam = "output";

// What --passes asked for: a parameter and some of its options (empty: all of them).
struct PassRequest {
  std::string param = kDefaultPassParam;
  std::vector<std::string> options;  // as typed: labels or indices
  std::string text;                  // the option's value, for messages
};

// Parses the value of --passes ("" , "PARAM" or "PARAM=OPTION,OPTION...").
Status parsePassRequest(const std::string& text, PassRequest* request);

// One channel of the file: `component` (0 R, 1 G, 2 B, 3 A) of a pass's RGBA render.
struct PassChannel {
  std::string name;  // EXR channel name, e.g. "shadow.Y"
  int component = 0;
  bool alwaysFloat = false;  // depth and motion: 32-bit float even when the file is half
};

struct Pass {
  int option = 0;     // the choice value rendered
  std::string label;  // its label, e.g. "Crack Matte"
  std::vector<PassChannel> channels;
};

struct PassPlan {
  std::string param;
  std::vector<Pass> passes;  // in option order: the order they are rendered in
};

// The channels of option `option`, labelled `label`; `rgba` makes it R,G,B,A whatever its label.
std::vector<PassChannel> passChannels(const std::string& label, int option, bool rgba);

// Checks the request against the effect's parameters (a choice parameter, options it has,
// none twice) and names every channel (no two the same).
Status planPasses(const host::ParamSet& params, const std::string& pluginId,
                  const PassRequest& request, PassPlan* plan);

// "output: Beauty=R,G,B,A; Shadow=shadow.Y; ..." (the file's crackfx:passes attribute).
std::string describePasses(const PassPlan& plan);

}  // namespace crackfx::job
