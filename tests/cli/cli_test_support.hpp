#pragma once
// What the command-line tests share besides running the binary (support/run_cli.hpp): the
// files a run left and the example scenes.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/preview/render_manifest.hpp"
#include "image/image_test_support.hpp"
#include "support/run_cli.hpp"

namespace dqanim::test {

/// The names of the files in `dir`, sorted (empty when it does not exist), without a render's
/// manifest (preview::kManifestName) and its frame records (.dqanim-render.frames.*), which every
/// written render leaves beside its frames and the manifest and verify tests check on their own.
inline std::vector<std::string> fileNames(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(preview::kManifestName, 0) != 0) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

inline std::string sceneFile(const std::string& name) {
  return (std::filesystem::path(DQANIM_SOURCE_DIR) / "scenes" / name).string();
}

}  // namespace dqanim::test
