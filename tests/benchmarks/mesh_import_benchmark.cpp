// The cost of robust mesh import, per example mesh: the checks before assimp alone, the import
// in this process (checks + assimp + validation), and the isolated import through the real
// `dqanim __import-mesh` child (fork, exec, assimp, answer over a pipe, validation). Built, not
// run by ctest:
//   build/default/tests/benchmarks/mesh_import_benchmark
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "dqanim/renderer/mesh_loader.hpp"
#include "mesh_file_check.hpp"

namespace dqanim {
namespace {

const std::filesystem::path kAssets = DQANIM_ASSETS_DIR;
constexpr const char* kMeshes[] = {"tetrahedron.obj", "wedge.stl", "octahedron.ply", "pyramid.gltf",
                                   "pyramid.glb"};

void checksOnly(benchmark::State& state, const char* name) {
  const std::filesystem::path path = kAssets / name;
  for (auto _ : state) {
    auto checked = renderer::checkMeshFile(path);
    if (!checked) state.SkipWithError(checked.error().message.c_str());
    benchmark::DoNotOptimize(checked);
  }
}

void importMesh(benchmark::State& state, const char* name, bool isolated) {
  renderer::MeshImportOptions options;
  if (isolated) {
    options.helper_executable = DQANIM_BINARY;
    options.helper_args = {"__import-mesh"};
  }
  const std::filesystem::path path = kAssets / name;
  for (auto _ : state) {
    auto mesh = renderer::loadMesh(path, options);
    if (!mesh) state.SkipWithError(mesh.error().message.c_str());
    benchmark::DoNotOptimize(mesh);
  }
}

void registerAll() {
  for (const char* name : kMeshes) {
    benchmark::RegisterBenchmark((std::string("checks/") + name).c_str(), checksOnly, name)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("in_process/") + name).c_str(), importMesh, name,
                                 false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("isolated/") + name).c_str(), importMesh, name, true)
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace dqanim

int main(int argc, char** argv) {
  dqanim::registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
