// The simulation cache's files: the plug-in's SimulationStore, one file per whole run in the
// Cache Folder. Core encodes, checks and names the runs; this keeps the bytes, creating the
// folder when it is missing and writing each file atomically (a uniquely named temporary file
// in the same folder, then a rename), so readers on any farm node see a whole file or none and
// nodes writing the same run at once are harmless.
#pragma once

#include <memory>
#include <string>

#include "crackfx/simulation.h"

namespace crackfx::ofx {

class FolderStore final : public SimulationStore {
 public:
  explicit FolderStore(std::string folder) : folder_(std::move(folder)) {}
  bool load(const std::string& name, std::vector<unsigned char>& bytes) override;
  Status save(const std::string& name, const std::vector<unsigned char>& bytes) override;
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_;
};

// The store of the Cache Folder parameter; null (memory only) for an empty folder.
std::shared_ptr<SimulationStore> folderStore(const std::string& folder);

// Success when this process can keep a simulation in `folder`: it is empty (memory only), a
// folder it may write, or one it may create; else why not, and what to do.
Status checkCacheFolderWritable(const std::string& folder);

}  // namespace crackfx::ofx
