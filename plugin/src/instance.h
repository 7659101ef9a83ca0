// Per-instance state (hung on kOfxPropInstanceData) and the instance actions other than render.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "clips.h"
#include "ofxImageEffect.h"
#include "output_cache.h"
#include "params_ofx.h"
#include "properties.h"

namespace crackfx::ofx {

// A sequence the host has begun (BeginSequenceRender) and not ended yet.
struct OpenSequence {
  double first = 0, last = 0;  // the host's frame range
  bool interactive = false;    // kOfxPropIsInteractive
  std::uint64_t id = 0;        // FrameRequest::sequence: never 0, never given twice
};

struct Instance {
  OfxImageEffectHandle handle = nullptr;
  bool general = false;                                // General context; else Filter
  std::array<OfxImageClipHandle, kClipCount> clips{};  // null: not in this context
  ParamHandles params;
  OutputCache outputs;  // the last frame's outputs, for a host going through the Output options
  InputHashMemo inputHashes;  // the content hash of each clip's last image
  // The sequences being rendered (BeginSequenceRender to EndSequenceRender: a host may render
  // an interactive one beside a sequence on another thread). A frame rendered within one lets
  // the simulation run ahead to its last frame (FrameRequest::sequenceEnd), for it alone.
  std::mutex sequencesMutex;
  std::vector<OpenSequence> sequences;
  // The warnings shown so far, on a host whose messages are transient (message suite v1 only):
  // each is shown once, then logged.
  std::mutex warnedMutex;
  std::set<std::string> warned;
  // DestroyInstance came while an action still held the instance (a host deleting a node whose
  // frame renders on another thread): that render stops at its next cancel check and tells
  // the host nothing more.
  std::atomic<bool> destroyed{false};

  OfxImageClipHandle clip(ClipId id) const { return clips[static_cast<std::size_t>(id)]; }
  // In this context and connected to something.
  bool connected(ClipId id) const;
};

// The instance data of `handle`, or null before CreateInstance / after DestroyInstance. An
// action holds it to its end, so that a DestroyInstance meanwhile frees it only then.
std::shared_ptr<Instance> instanceOf(OfxImageEffectHandle handle);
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
