// importWithAssimp() through the assimp module, loaded on first use (see assimp_module.hpp).
#include <dlfcn.h>
#include <unistd.h>

#include <mutex>
#include <string>
#include <vector>

#include "assimp_import.hpp"
#include "assimp_module.hpp"

namespace dqanim::renderer {
namespace {

#define DQANIM_STRINGIFY_(x) #x
#define DQANIM_STRINGIFY(x) DQANIM_STRINGIFY_(x)

using Entry = void (*)(const char*, Result<Mesh>*);

/// Where the module may be, in this order: beside the running program's libraries when it is
/// installed (<prefix>/lib/dqanim/, from /proc/self/exe's <prefix>/bin/); in this build's tree
/// (a program run where it was built, the tests); the install path this build was configured
/// with (a program elsewhere that links the installed library). The first that exists is taken.
std::vector<std::string> candidates() {
  std::vector<std::string> paths;
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    const std::filesystem::path bin = std::filesystem::path(std::string(exe, n)).parent_path();
    paths.push_back((bin / DQANIM_ASSIMP_MODULE_FROM_BIN).lexically_normal().string());
  }
  paths.push_back(DQANIM_ASSIMP_MODULE_BUILT);
  paths.push_back(DQANIM_ASSIMP_MODULE_INSTALLED);
  return paths;
}

/// The module's entry point, or why it could not be loaded.
struct Module {
  Entry entry = nullptr;
  std::string error;
};

/// Loads the module (once per process).
const Module& module() {
  static std::once_flag once;
  static Module loaded;
  std::call_once(once, [] {
    std::string tried;
    for (const std::string& path : candidates()) {
      void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) {
        tried += (tried.empty() ? "" : "; ") + std::string(::dlerror());
        continue;
      }
      loaded.entry =
          reinterpret_cast<Entry>(::dlsym(handle, DQANIM_STRINGIFY(DQANIM_ASSIMP_MODULE_ENTRY)));
      if (loaded.entry != nullptr) return;
      tried += (tried.empty() ? "" : "; ") + path + " is not this build's module";
    }
    loaded.error =
        "dqanim's mesh importer (the assimp module dqanim_assimp_import.so) could not be "
        "loaded: " +
        tried;
  });
  return loaded;
}

}  // namespace

Result<Mesh> importWithAssimp(const std::filesystem::path& path) {
  const Module& loaded = module();
  if (loaded.entry == nullptr) return Error{loaded.error};
  Result<Mesh> mesh = Error{"the importer gave no answer"};
  loaded.entry(path.c_str(), &mesh);
  return mesh;
}

}  // namespace dqanim::renderer
