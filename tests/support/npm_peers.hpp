#pragma once
// The peers the image and glTF tests compare with (pixelmatch, pngjs, gltf-validator) and the
// Node.js that runs them, as tools/install-npm-peers.sh leaves them in BUILD/npm: node_modules/
// and `node`, a link to the first Node.js of version 18 or later it found (a node earlier on PATH
// may be older or broken; this one was run and answered).
#include <filesystem>
#include <initializer_list>
#include <string>

#include "support/run_cli.hpp"

namespace dqanim::test {

/// BUILD/npm/node for `modules` = BUILD/npm/node_modules.
inline std::filesystem::path npmPeersNode(const std::filesystem::path& modules) {
  return modules.parent_path() / "node";
}

/// Why the peers `packages` (folders of `modules`) cannot run here, or empty when they can.
inline std::string npmPeersMissing(const std::filesystem::path& modules,
                                   std::initializer_list<const char*> packages) {
  const std::string run_it =
      " (run tools/install-npm-peers.sh BUILD_DIR, as tools/dqanim test "
      "does, with Debian's nodejs and npm installed)";
  for (const char* package : packages) {
    if (!std::filesystem::exists(modules / package / "package.json")) {
      return std::string(package) + " is not installed in " + modules.string() + run_it;
    }
  }
  const std::filesystem::path node = npmPeersNode(modules);
  const CliRun version = runProgram(node, {"--version"});
  if (version.exit_code != 0) {
    return node.string() + " does not run (exit " + std::to_string(version.exit_code) +
           "): " + version.err + run_it;
  }
  return "";
}

}  // namespace dqanim::test
