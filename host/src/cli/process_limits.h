// What a process needs before it renders a frame, checked against the limits a farm sets on it
// (ulimit -v, ulimit -d), so that a limit too low is refused at once, in words, rather than
// crashing, aborting or hanging a render half way. The frame's own memory is checked by the
// effect too, against what the limits leave.
#pragma once

#include "crackfx/status.h"

namespace crackfx::cli {

// What a command will do, as far as it is known when it is checked.
struct ProcessNeeds {
  int cpus = 1;                         // the threads it renders on
  int frameWidth = 0, frameHeight = 0;  // the frame as rendered; 0: not known yet
  bool imageModule = false;  // it loads OpenImageIO's module (a PNG, TIFF... clip, a proxy, the
                             // demo's pictures): some 250 libraries mapped
};

// Ok when the address-space limit (RLIMIT_AS) and the data-size limit (RLIMIT_DATA) leave what
// `needs` takes, or there are none; else an error naming the limit, what is needed and the fix.
Status checkProcessLimits(const ProcessNeeds& needs);

}  // namespace crackfx::cli
