// Frame lists as compositors type them: "1-96", "1-96x2", "1,5,9", "-5--1", mixed
// "1-10,20,30-40x5".
#pragma once

#include <string>
#include <vector>

#include "crackfx/status.h"

namespace crackfx::job {

// Parses `text` into frames in the order given, each frame once (a repeat is dropped).
// Fails with a message naming the bad part and the expected shape; a list of more than 100000
// frames (over an hour at 24 fps) is refused as a typo.
Status parseFrameList(const std::string& text, std::vector<int>* frames);

}  // namespace crackfx::job
