// A shot split for a render farm: the bake command, run once, and one render command per chunk
// of frames, each resuming (a rerun of a chunk renders only what it lacks), all with the same
// clips, parameters and shared cache folder. Pure text: the farm commands (cli/farm_command.cpp)
// print it, or wrap it in Slurm job scripts.
#pragma once

#include <string>
#include <vector>

namespace crackfx::job {

struct FarmChunk {
  int index = 0;            // 0, 1, ... in frame order: the Slurm array index
  std::vector<int> frames;  // in the order of the shot's frame list
  std::string framesText;   // as --frames takes them: "1-10", "1-19x2", "3,7,8"
};

struct FarmPlan {
  std::vector<std::string> program;     // the crackfx program on the nodes, as argv words
  std::vector<std::string> renderArgs;  // the render options, less --frames and --resume
  std::string cacheFolder;              // shared by every node; empty: none
  std::vector<FarmChunk> chunks;

  // argv of the bake, and of chunk `chunk`'s render (--frames CHUNK --resume).
  std::vector<std::string> bakeCommand() const;
  std::vector<std::string> chunkCommand(const FarmChunk& chunk) const;
};

// Consecutive runs of `size` frames of `frames`, in their order (the last may be shorter).
std::vector<FarmChunk> splitIntoChunks(const std::vector<int>& frames, int size);

// The shortest --frames text for `frames`: "a-b" or "a-bxk" for an evenly spaced increasing
// run, else a comma list.
std::string frameListText(const std::vector<int>& frames);

// `word` quoted for a POSIX shell: as is when it holds only safe characters, else in single
// quotes.
std::string shellQuote(const std::string& word);
std::string shellCommand(const std::vector<std::string>& argv);

}  // namespace crackfx::job
