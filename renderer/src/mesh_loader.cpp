// Mesh files through assimp, in this process or isolated in a child (see mesh_loader.hpp).
#include "dqanim/renderer/mesh_loader.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <new>
#include <span>

#include "assimp_import.hpp"
#include "isolated_import.hpp"
#include "mesh_file_check.hpp"
#include "mesh_transfer.hpp"

namespace dqanim::renderer {
namespace {

/// The checks and assimp in this process; errors are the reason alone.
Result<Mesh> importHere(const std::filesystem::path& path) {
  if (auto checked = checkMeshFile(path); !checked) return checked.error();
  return importWithAssimp(path);
}

/// The checks in this process, assimp in the helper; errors are the reason alone.
Result<Mesh> importIsolated(const std::filesystem::path& path, const MeshImportOptions& options) {
  auto size = checkMeshFile(path);
  if (!size) return size.error();
  HelperLimits limits;
  limits.memory_bytes = options.memory_limit_bytes;
  limits.seconds =
      options.time_limit_s > 0 ? options.time_limit_s : defaultImportTimeLimitSeconds(*size);
  // The child cannot hold a larger mesh than its memory limit, so no valid answer is longer.
  limits.max_answer_bytes =
      options.memory_limit_bytes > 0 ? options.memory_limit_bytes : kDefaultImportMemoryLimitBytes;
  limits.announced_size = announcedAnswerSize;
  auto answer = runImportHelper(options.helper_executable, options.helper_args, path, limits);
  if (!answer) return answer.error();
  return decodeMeshAnswer(std::span<const std::uint8_t>(*answer));
}

bool writeAll(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

double defaultImportTimeLimitSeconds(std::uint64_t file_bytes) {
  return 20.0 + static_cast<double>(file_bytes) / static_cast<double>(std::uint64_t{1} << 20);
}

Result<Mesh> loadMesh(const std::filesystem::path& path, const MeshImportOptions& options) {
  const std::string name = path.string();
  const auto refused = [&](const std::string& reason) {
    return Error{name + ": could not be imported: " + reason};
  };
  try {
    Result<Mesh> mesh =
        options.helper_executable.empty() ? importHere(path) : importIsolated(path, options);
    if (!mesh) return refused(mesh.error().message);
    mesh->name = name;
    if (const std::string problem = validateMesh(*mesh); !problem.empty()) return refused(problem);
    if (mesh->indices.empty()) return refused("it holds no triangles");
    return mesh;
  } catch (const std::bad_alloc&) {
    return refused("there was not enough memory");
  }
}

int serveMeshImport(const std::filesystem::path& path) {
  // An allocation that fails under the memory limit ends the import at once, with a status the
  // parent reads as "ran out of the memory limit" (assimp would turn the std::bad_alloc into an
  // error text, or abort on it).
  std::set_new_handler([] { ::_exit(kMeshImportOutOfMemoryExit); });
  // The answer goes to the original stdout; while assimp runs, stdout is /dev/null, so that
  // nothing else can write into the answer.
  const int answer_fd = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  const int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (answer_fd < 0 || devnull < 0 || ::dup2(devnull, STDOUT_FILENO) < 0) return 1;
  ::close(devnull);
  const Result<Mesh> mesh = importHere(path);
  const std::vector<std::uint8_t> answer =
      mesh ? encodeMeshAnswer(*mesh) : encodeRefusalAnswer(mesh.error().message);
  const bool written = writeAll(answer_fd, answer);
  ::close(answer_fd);
  return written ? 0 : 1;
}

}  // namespace dqanim::renderer
