// OpenEXR's worker threads: none by default (every file is compressed and decompressed in the
// calling thread). The program asks for one per core before its first EXR file; the bytes and
// samples do not depend on it.
#pragma once

namespace crackfx::io {

// Sets OpenEXR's global thread count once; call before opening an EXR file.
void useEveryCoreForExr();

}  // namespace crackfx::io
