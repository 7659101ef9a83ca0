// Per-instance state (hung on kOfxPropInstanceData) and the instance actions other than render.
#pragma once

#include <array>
#include <atomic>
#include <limits>

#include "clips.h"
#include "ofxImageEffect.h"
#include "output_cache.h"
#include "params_ofx.h"
#include "properties.h"

namespace crackfx::ofx {

struct Instance {
  OfxImageEffectHandle handle = nullptr;
  bool general = false;                                // General context; else Filter
  std::array<OfxImageClipHandle, kClipCount> clips{};  // null: not in this context
  ParamHandles params;
  OutputCache outputs;  // the last frame's outputs, for a host going through the Output options
  InputHashMemo inputHashes;  // the content hash of each clip's last image
  // The host's frame range of the sequence being rendered (BeginSequenceRender to
  // EndSequenceRender); NaN outside one. A frame rendered within it lets the simulation run
  // ahead to its last frame (FrameRequest::sequenceEnd).
  std::atomic<double> sequenceFirst{std::numeric_limits<double>::quiet_NaN()};
  std::atomic<double> sequenceLast{std::numeric_limits<double>::quiet_NaN()};

  OfxImageClipHandle clip(ClipId id) const { return clips[static_cast<std::size_t>(id)]; }
  // In this context and connected to something.
  bool connected(ClipId id) const;
};

// The instance data of `handle`, or null before CreateInstance / after DestroyInstance.
Instance* instanceOf(OfxImageEffectHandle handle);
// Frees the instances a host never destroyed (at Unload: nothing can reach them after it).
void destroyAllInstances();

// The project's extent (kOfxImageEffectPropProjectExtent: canonical, from (0, 0)), the effect's
// frame; false when the host gives none that is positive and finite.
bool projectExtent(const Instance& instance, OfxPointD& extent);

OfxStatus createInstance(OfxImageEffectHandle handle);
OfxStatus destroyInstance(OfxImageEffectHandle handle);
OfxStatus getClipPreferences(Instance& instance, const Properties& outArgs);
OfxStatus getRegionOfDefinition(Instance& instance, const Properties& inArgs,
                                const Properties& outArgs);
OfxStatus getRegionsOfInterest(Instance& instance, const Properties& inArgs,
                               const Properties& outArgs);

}  // namespace crackfx::ofx
