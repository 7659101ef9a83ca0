// Prints a 64-bit digest of a demo scene (its images' samples bit for bit, its parameters):
//   demo_scene_digest NAME WIDTH HEIGHT
// test_demo_scenes compares it with the digest it computes itself: the same scene in another
// process.
#include "scene_digest.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: demo_scene_digest NAME WIDTH HEIGHT\n");
    return 2;
  }
  crackfx::demo::DemoScene scene;
  std::string error;
  if (!crackfx::demo::makeDemoScene(argv[1], std::atoi(argv[2]), std::atoi(argv[3]), scene,
                                    error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::printf("%016llx\n", static_cast<unsigned long long>(crackfx::demo::sceneDigest(scene)));
  return 0;
}
