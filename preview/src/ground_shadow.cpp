#include "ground_shadow.hpp"

namespace dqanim::preview {

renderer::MeshInstance groundShadow(const renderer::MeshInstance& body, float ground_z, float drop,
                                    const glm::vec3& background) {
  // z ↦ ground_z − drop + s·(z − ground_z): x and y unchanged, the height squashed to s of itself.
  glm::mat4 flatten(1.0f);
  flatten[2][2] = kShadowFlattening;
  flatten[3][2] = (1.0f - kShadowFlattening) * ground_z - drop;
  renderer::MeshInstance shadow;
  shadow.mesh = body.mesh;
  shadow.world_from_body = flatten * body.world_from_body;
  shadow.colour = (1.0f - kShadowDarkening) * background;
  shadow.lit = false;
  shadow.outline = false;
  return shadow;
}

}  // namespace dqanim::preview
