// kOfxImageEffectActionRender: fetch images and parameter values at the render time, call
// crackfx::renderFrame, report its status to the user.
#pragma once

#include <functional>

#include "crackfx/effect.h"
#include "instance.h"
#include "param_table.h"
#include "properties.h"

namespace crackfx::ofx {

OfxStatus render(Instance& instance, const Properties& inArgs);

// kOfxImageEffectActionBeginSequenceRender: refuses a frame too big for the memory (as Render
// does) before the host has made an output image of the frame's size, so a render of a huge
// plate fails at once with its size and the memory it needs.
OfxStatus beginSequenceRender(Instance& instance, const Properties& inArgs);
OfxStatus endSequenceRender(Instance& instance, const Properties& inArgs);
// Ends every sequence of an instance the host destroys: their runs ahead stop.
void endSequences(Instance& instance);

// Fetches the inputs and every parameter's value at `time` and render `scale`, as a render then
// reads them, and calls `use` with them; the host's images are released when it returns. For the
// actions other than Render in which a plug-in may fetch images (InstanceChanged on a user edit).
Status withShotAt(const Instance& instance, OfxTime time, const double scale[2],
                  const std::function<Status(const EffectInputs&, const Settings&)>& use,
                  Diagnostics& diagnostics);

// CPUs the host lets the effect use (its multithread suite), 1 without one.
int hostThreadCount();

}  // namespace crackfx::ofx
