// Isolated mesh import: the child's answer is the in-process mesh bit for bit, and whatever the
// child does (crash, abort, hang, exhaust its memory, flood or lie on its pipe) becomes an error
// naming the file, in the time limit. The child is tests/renderer/mesh_import_probe.cpp.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "dqanim/common/sanitizers.hpp"
#include "dqanim/renderer/mesh_loader.hpp"
#include "image/image_test_support.hpp"

namespace dqanim::renderer {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = DQANIM_ASSETS_DIR;

constexpr bool kMemoryLimitApplies = !kSanitizerShadowMemory;

/// Import through the probe in `mode` (tests/renderer/mesh_import_probe.cpp).
MeshImportOptions probe(const std::string& mode, double seconds = 10.0) {
  MeshImportOptions options;
  options.helper_executable = DQANIM_MESH_IMPORT_PROBE;
  options.helper_args = {mode};
  options.time_limit_s = seconds;
  return options;
}

std::string errorOf(const Result<Mesh>& m) { return m.ok() ? "(no error)" : m.error().message; }

/// Bit-for-bit equality of every array (== on floats would call -0 and 0 equal, NaN unequal).
template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

TEST(IsolatedMeshImport, EveryAssetIsTheInProcessMeshBitForBit) {
  for (const char* name :
       {"tetrahedron.obj", "wedge.stl", "octahedron.ply", "pyramid.gltf", "pyramid.glb"}) {
    const auto here = loadMesh(kAssets / name);
    const auto isolated = loadMesh(kAssets / name, probe("serve"));
    ASSERT_TRUE(here.ok()) << errorOf(here);
    ASSERT_TRUE(isolated.ok()) << errorOf(isolated);
    EXPECT_EQ(isolated->name, here->name);
    EXPECT_TRUE(sameBytes(isolated->positions, here->positions)) << name;
    EXPECT_TRUE(sameBytes(isolated->normals, here->normals)) << name;
    EXPECT_TRUE(sameBytes(isolated->colours, here->colours)) << name;
    EXPECT_TRUE(sameBytes(isolated->indices, here->indices)) << name;
  }
}

TEST(IsolatedMeshImport, TheChildsRefusalIsTheInProcessMessage) {
  test::ScratchDir dir;
  const fs::path path = dir / "points.obj";
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(errorOf(loadMesh(path, probe("serve"))), errorOf(loadMesh(path)));
  EXPECT_EQ(errorOf(loadMesh(path)).rfind(path.string() + ": could not be imported: ", 0), 0u);
  // A refusal of the checks, made in the child, reads the same too.
  const fs::path empty = dir / "empty.ply";
  std::ofstream(empty) << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n";
  EXPECT_EQ(errorOf(loadMesh(empty, probe("serve"))),
            empty.string() + ": could not be imported: the PLY header has no end_header line");
}

TEST(IsolatedMeshImport, ACrashIsAnErrorNamingTheSignal) {
  const fs::path path = kAssets / "wedge.stl";
  EXPECT_EQ(errorOf(loadMesh(path, probe("crash"))),
            path.string() + ": could not be imported: the importer crashed (SIGSEGV)");
  EXPECT_EQ(errorOf(loadMesh(path, probe("abort"))),
            path.string() + ": could not be imported: the importer crashed (SIGABRT)");
}

// The child sleeps (no CPU time: its RLIMIT_CPU never fires), so only the parent's deadline can
// end it: the message proves that path ran. That it ran at the deadline and not later is bounded
// below here (never sooner than the limit) and above by the test's own ctest timeout, not by a
// clock that a loaded machine slows.
TEST(IsolatedMeshImport, AHangEndsAtTheTimeLimit) {
  const fs::path path = kAssets / "wedge.stl";
  for (const char* mode : {"hang", "close-and-hang"}) {
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(errorOf(loadMesh(path, probe(mode, 0.5))),
              path.string() + ": could not be imported: the import took longer than 0.5 s")
        << mode;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GE(seconds, 0.5) << mode << ": ended before its deadline";
  }
}

TEST(IsolatedMeshImport, RunningOutOfTheMemoryLimitIsNamed) {
  if (!kMemoryLimitApplies) GTEST_SKIP() << "no RLIMIT_AS under a sanitizer";
  MeshImportOptions options = probe("allocate");
  options.memory_limit_bytes = std::uint64_t{512} << 20;
  const fs::path path = kAssets / "wedge.stl";
  EXPECT_EQ(
      errorOf(loadMesh(path, options)),
      path.string() + ": could not be imported: the import ran out of the 512 MiB memory limit");
}

TEST(IsolatedMeshImport, AnAnswerLongerThanTheMemoryLimitIsCutOff) {
  // (The probe needs some address space of its own just to start.)
  MeshImportOptions options = probe("flood");
  options.memory_limit_bytes = std::uint64_t{64} << 20;
  const fs::path path = kAssets / "wedge.stl";
  EXPECT_EQ(errorOf(loadMesh(path, options)),
            path.string() + ": could not be imported: the importer's answer is longer than 64 MiB");
}

TEST(IsolatedMeshImport, ALyingOrForeignAnswerIsRefused) {
  const fs::path path = kAssets / "wedge.stl";
  EXPECT_EQ(errorOf(loadMesh(path, probe("lie"))),
            path.string() +
                ": could not be imported: the importer's answer is not valid (1000000000 vertices "
                "and 3 indices do not fill its 10 bytes)");
  EXPECT_EQ(errorOf(loadMesh(path, probe("garbage"))),
            path.string() +
                ": could not be imported: the importer's answer is not valid (wrong "
                "magic bytes)");
  EXPECT_EQ(errorOf(loadMesh(path, probe("exit7"))),
            path.string() + ": could not be imported: the importer failed (exit status 7)");
}

TEST(IsolatedMeshImport, AHelperThatCannotStartIsNamed) {
  MeshImportOptions options;
  options.helper_executable = "/nonexistent/dqanim-helper";
  const fs::path path = kAssets / "wedge.stl";
  EXPECT_EQ(errorOf(loadMesh(path, options)),
            path.string() +
                ": could not be imported: the import helper /nonexistent/dqanim-helper could not "
                "be started (No such file or directory)");
}

TEST(IsolatedMeshImport, TheChecksRunBeforeAnyChildIsStarted) {
  // A helper that cannot start is never reached: the FIFO is refused first, in this process.
  test::ScratchDir dir;
  const fs::path fifo = dir / "mesh.stl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  MeshImportOptions options;
  options.helper_executable = "/nonexistent/dqanim-helper";
  EXPECT_EQ(
      errorOf(loadMesh(fifo, options)),
      fifo.string() + ": could not be imported: the file is not a regular file (it is a FIFO)");
}

TEST(IsolatedMeshImport, RegressionDeepColladaNestingCrashesTheChildNotTheProcess) {
  // 20,000 nested <node> elements overflowed the stack inside assimp's COLLADA parser (SIGSEGV):
  // it took the whole program down. Isolated, it is an error naming the file.
  test::ScratchDir dir;
  const fs::path path = dir / "deep.dae";
  {
    std::ofstream out(path);
    out << "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/"
           "COLLADASchema\" version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\">";
    for (int i = 0; i < 20000; ++i) out << "<node>";
    for (int i = 0; i < 20000; ++i) out << "</node>";
    out << "</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#s\"/>"
           "</scene></COLLADA>";
  }
  EXPECT_EQ(errorOf(loadMesh(path, probe("serve"))),
            path.string() + ": could not be imported: the importer crashed (SIGSEGV)");
}

TEST(IsolatedMeshImport, DefaultTimeLimitGrowsWithTheFile) {
  EXPECT_DOUBLE_EQ(defaultImportTimeLimitSeconds(0), 20.0);
  EXPECT_DOUBLE_EQ(defaultImportTimeLimitSeconds(std::uint64_t{100} << 20), 120.0);
}

}  // namespace
}  // namespace dqanim::renderer
