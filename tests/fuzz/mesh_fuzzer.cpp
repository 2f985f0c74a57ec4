// libFuzzer harness for mesh import in this process — the checks before assimp, assimp and the
// validation (renderer/mesh_loader.hpp without a helper): any byte string, written to a file,
// must be imported as a valid mesh or refused with "FILE: could not be imported: …", never hang,
// nor exhaust memory. Built by the `fuzz` preset (clang); tools/fuzz.sh runs it with the seeds
// assets/ and tests/bad_inputs/mesh/meshes.
//
// A crash inside assimp is a finding for the in-process import only: the command line imports
// isolated in a child, where it is an error naming the file (tests/renderer/mesh_import_test.cpp).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "dqanim/renderer/mesh_loader.hpp"
#include "fuzz_scratch.hpp"

namespace {

/// The extension assimp would need to pick the importer the bytes are written for (it chooses by
/// extension first), from their start, so that the seeds need no prefix.
const char* extensionFor(std::string_view bytes) {
  if (bytes.substr(0, 3) == "ply") return ".ply";
  if (bytes.substr(0, 4) == "glTF") return ".glb";
  if (bytes.substr(0, 1) == "{") return ".gltf";
  if (bytes.substr(0, 3) == "OFF") return ".off";
  if (bytes.substr(0, 5) == "solid" || (bytes.size() >= 84 && bytes.find('\0') < 84)) return ".stl";
  return ".obj";
}

const std::filesystem::path& scratchDirectory() {
  static const dqanim::fuzz::ScratchDirectory dir("dqanim-mesh-fuzz");
  return dir.path();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path path =
      scratchDirectory() / (std::string("mesh") + extensionFor(bytes));
  dqanim::fuzz::writeInput(path, bytes);
  const dqanim::Result<dqanim::renderer::Mesh> mesh = dqanim::renderer::loadMesh(path);
  std::filesystem::remove(path);
  if (!mesh.ok()) {
    if (mesh.error().message.rfind(path.string() + ": could not be imported: ", 0) != 0) {
      std::abort();
    }
    return 0;
  }
  // What loadMesh() returns is valid and has a triangle.
  if (!dqanim::renderer::validateMesh(*mesh).empty() || mesh->indices.empty()) std::abort();
  return 0;
}
