// The OpenFX headers compile as C++17, with C linkage for the entry points, and pass the ABI
// checks (ofx_abi_checks.h).
#include <cstdio>
#include <type_traits>

#include "ofx_string_checks.h"

// The entry points a plug-in exports have the standard signatures.
static_assert(std::is_same_v<decltype(&OfxGetPlugin), OfxPlugin* (*)(int)>);
static_assert(std::is_same_v<decltype(&OfxGetNumberOfPlugins), int (*)()>);
static_assert(std::is_same_v<decltype(&OfxSetHost), OfxStatus (*)(const OfxHost*)>);

int main() {
  int failures = ofxStringMismatches();
  std::printf("ofx headers from C++: %d mismatches\n", failures);
  return failures == 0 ? 0 : 1;
}
