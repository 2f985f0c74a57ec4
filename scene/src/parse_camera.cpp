#include "parser.hpp"

namespace dqanim::scene::parsing {

CameraSettings Parser::parseCamera(const Node& node) {
  const Fields fields(*this, node, SceneObject::kCamera);
  CameraSettings camera;
  if (const auto n = fields.get("position")) {
    camera.position = vector3(*n);
    camera.position_given = true;
  }
  if (const auto n = fields.get("target")) {
    camera.target = vector3(*n);
    camera.target_given = true;
  }
  if (const auto n = fields.get("up")) camera.up = nonZeroVector(*n, "up vector");
  if (const auto n = fields.get("projection")) {
    camera.projection = choice(*n, {"perspective", "orthographic"}) == 0
                            ? Projection::kPerspective
                            : Projection::kOrthographic;
  }
  if (const auto n = fields.get("fov_deg")) {
    if (camera.projection != Projection::kPerspective) {
      fail(n->pointer, "'fov_deg' applies only to \"projection\": \"perspective\"");
    }
    if (!(*n)->is_number() || !((*n)->get<double>() > 0 && (*n)->get<double>() < 180)) {
      failGot(*n, "a number of degrees in (0, 180)");
    }
    camera.fov_deg = (*n)->get<double>();
  }
  if (const auto n = fields.get("ortho_height")) {
    if (camera.projection != Projection::kOrthographic) {
      fail(n->pointer, "'ortho_height' applies only to \"projection\": \"orthographic\"");
    }
    camera.ortho_height = positive(*n);
    camera.ortho_height_given = true;
  }
  parseCameraMotion(fields, camera);
  checkCameraRig(node, camera);
  return camera;
}

void Parser::parseCameraMotion(const Fields& fields, CameraSettings& camera) {
  const Node& node = fields.node();
  if (fields.has("follow") && fields.has("motion")) {
    fail(node.pointer,
         "give 'follow' or 'motion', not both (a followed camera rides with the body's motion)");
  }
  if (fields.has("follow") && fields.has("look_at")) {
    fail(node.pointer,
         "give 'follow' or 'look_at', not both (a followed camera looks at its 'target' in the "
         "body's frame, whose origin is [0, 0, 0])");
  }
  if (const auto n = fields.get("follow")) camera.follow = nonEmptyString(*n);
  if (const auto n = fields.get("follow_rotation")) {
    if (camera.follow.empty()) fail(n->pointer, "'follow_rotation' applies only with 'follow'");
    camera.follow_rotation = boolean(*n);
  }
  if (const auto n = fields.get("look_at")) {
    if (fields.has("target")) {
      fail(node.pointer + "/target",
           "give 'target' or 'look_at', not both (the camera looks at the body's origin)");
    }
    camera.look_at = nonEmptyString(*n);
  }
  if (const auto n = fields.get("motion")) {
    camera.motion = parseMotion(*n);
    const auto* polynomial = std::get_if<MotionPolynomialSpec>(&*camera.motion);
    if (polynomial != nullptr && polynomial->linkage) {
      fail(n->pointer + "/linkage", "the camera's motion draws no linkage");
    }
  }
}

void Parser::checkCameraRig(const Node& node, const CameraSettings& camera) const {
  // A camera that looks at a body has a target that moves; it is checked by no frame here.
  if (!camera.look_at.empty()) return;
  const Vec3 view = camera.target - camera.position;
  const std::string target_pointer = node.pointer + "/target";
  if (!allFinite(view)) fail(target_pointer, "the target is too far from the camera position");
  if (view.cwiseAbs().maxCoeff() == 0) {
    fail(target_pointer, "the target equals the camera position " + describe(camera.position));
  }
  const Vec3 direction = view / view.stableNorm();
  const Vec3 up = camera.up / camera.up.stableNorm();
  if (direction.cross(up).norm() < 1e-9) {
    fail(node.pointer + "/up", "the up vector " + describe(camera.up) +
                                   " is parallel to the viewing direction " + describe(view));
  }
}

}  // namespace dqanim::scene::parsing
