// Names of the GL backends (see gl_backend.hpp).
#include "dqanim/renderer/gl_backend.hpp"

#include <string>

namespace dqanim::renderer {

std::string_view toString(GlBackend backend) {
  switch (backend) {
    case GlBackend::kAuto:
      return "auto";
    case GlBackend::kOsmesa:
      return "osmesa";
    case GlBackend::kEgl:
      return "egl";
  }
  return "auto";
}

Result<GlBackend> parseGlBackend(std::string_view text) {
  if (text == "auto") return GlBackend::kAuto;
  if (text == "osmesa") return GlBackend::kOsmesa;
  if (text == "egl") return GlBackend::kEgl;
  return Error{"unknown GL backend \"" + std::string(text) +
               "\": expected \"osmesa\", \"egl\" or \"auto\""};
}

}  // namespace dqanim::renderer
