// A first look at an EXR's headers with OpenEXR's core library, which checks every attribute's
// size against the file and reads no pixel: what it refuses (a string attribute declaring 1.6
// GB, a window beyond the memory) never reaches OpenEXR's C++ reader, which allocates what a
// header declares before it checks it (seconds and gigabytes for a 400-byte file).
#pragma once

#include <string>

#include "crackfx/status.h"

namespace crackfx::io {

// Ok for a file that is not an EXR (other readers check it). `what` names the file in messages,
// e.g. "clip Source image 'plate.exr'".
Status checkExrHeaders(const std::string& path, const std::string& what);

// The frame an EXR declares (its first part's display window) and its pixel aspect ratio, read
// without a pixel; false for a file that is not an EXR or whose header cannot say.
bool readExrFrameShape(const std::string& path, int* width, int* height, double* pixelAspectRatio);

// True for an EXR whose first part's data window lies wholly outside its display window: none
// of its pixels is in the picture, which reads as transparent black. `windows` says both, as
// "data window (x1, y1)-(x2, y2), display window (...)".
bool exrDataOutsideDisplay(const std::string& path, std::string* windows);

// True for an EXR of several parts (Nuke's and renderers' multi-part files: one part a layer or
// a view): only the first is read, and `note` says which and names the others, as "has 3 parts:
// only the first, 'beauty', is read (not 'diffuse', 'depth')".
bool exrPartsNote(const std::string& path, std::string* note);

}  // namespace crackfx::io
