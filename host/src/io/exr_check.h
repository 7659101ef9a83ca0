// Reading a frame file back to tell whether it is finished: its header's attributes, and
// whether every pixel of it can be read (a file cut short by a full disk, a copy or a writer
// other than ours fails somewhere before its last scanline or tile).
#pragma once

#include <string>

namespace crackfx::io {

// The string attribute `name` of the OpenEXR file at `path`; empty when the file is missing, is
// not an OpenEXR file, or has no such string attribute.
std::string exrStringAttribute(const std::string& path, const std::string& name);

// True when the OpenEXR file at `path` reads to its end: every scanline (or tile) of every
// channel decodes.
bool exrReadsWhole(const std::string& path);

}  // namespace crackfx::io
