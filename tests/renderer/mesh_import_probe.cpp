// A stand-in for the import helper that the isolated-import tests start as a child process:
// `mesh_import_probe MODE FILE`. MODE `serve` answers as `dqanim __import-mesh FILE` does; every
// other mode misbehaves in one way the parent must survive and name.
#include <signal.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string_view>
#include <vector>

#include "dqanim/renderer/mesh_loader.hpp"

namespace {

void writeAll(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(STDOUT_FILENO, bytes, size);
    if (n <= 0) std::exit(1);
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return 64;
  const std::string_view mode = argv[1];
  if (mode == "serve") return dqanim::renderer::serveMeshImport(argv[2]);
  if (mode == "crash") ::raise(SIGSEGV);
  if (mode == "abort") std::abort();
  if (mode == "exit7") return 7;
  if (mode == "hang") {
    for (;;) ::pause();
  }
  if (mode == "close-and-hang") {
    ::close(STDOUT_FILENO);
    for (;;) ::pause();
  }
  if (mode == "allocate") {
    // As serveMeshImport(): a failed allocation ends the process with the out-of-memory status.
    std::set_new_handler([] { ::_exit(dqanim::renderer::kMeshImportOutOfMemoryExit); });
    // 64 blocks of 64 MiB, never touched: far above the tests' limit, resident nowhere.
    std::vector<char*> blocks;
    for (int i = 0; i < 64; ++i) blocks.push_back(new char[std::size_t{64} << 20]);
    return 0;  // no limit applied: no answer, which the test sees
  }
  if (mode == "flood") {
    const std::vector<char> chunk(1 << 20, 'x');
    for (;;) writeAll(chunk.data(), chunk.size());
  }
  if (mode == "lie") {
    // A mesh header claiming 10⁹ vertices, followed by a few bytes.
    const char magic[8] = {'d', 'q', 'a', 'm', 'e', 's', 'h', '\0'};
    const std::uint32_t version = 1, kind = 1, colours = 0, reserved = 0;
    const std::uint64_t vertices = 1'000'000'000, indices = 3;
    writeAll(magic, sizeof magic);
    writeAll(&version, sizeof version);
    writeAll(&kind, sizeof kind);
    writeAll(&vertices, sizeof vertices);
    writeAll(&indices, sizeof indices);
    writeAll(&colours, sizeof colours);
    writeAll(&reserved, sizeof reserved);
    writeAll("0123456789", 10);
    return 0;
  }
  if (mode == "garbage") {
    std::printf("hello, I am not a mesh\n");
    return 0;
  }
  return 64;
}
