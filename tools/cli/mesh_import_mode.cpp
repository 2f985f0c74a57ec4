// The isolated mesh import of the commands (see mesh_import_mode.hpp).
#include "cli/mesh_import_mode.hpp"

namespace dqanim::cli {

renderer::MeshImportOptions isolatedMeshImport() {
  renderer::MeshImportOptions options;
  // The running binary itself, even when it was started through a relative path or a link.
  options.helper_executable = "/proc/self/exe";
  options.helper_args = {kMeshImportMode};
  return options;
}

}  // namespace dqanim::cli
