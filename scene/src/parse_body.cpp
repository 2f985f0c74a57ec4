#include "parser.hpp"

namespace dqanim::scene::parsing {

// ---------------------------------------------------------------------------------------------
// Bodies and meshes.

BodySpec Parser::parseBody(const Node& node) {
  const Fields fields(*this, node, SceneObject::kBody);
  BodySpec body;
  body.name = nonEmptyString(fields.require("name"));
  body.mesh = parseMesh(fields.require("mesh"));
  if (const auto n = fields.get("mesh_offset")) {
    body.mesh_offset = parsePose(Fields(*this, *n, SceneObject::kPose));
  }
  if (const auto n = fields.get("origin")) {
    body.origin = parsePose(Fields(*this, *n, SceneObject::kPose));
  }
  if (const auto n = fields.get("color")) body.color = color(*n);
  if (const auto n = fields.get("opacity")) body.opacity = unitInterval(*n);
  if (const auto n = fields.get("specular")) body.specular = unitInterval(*n);
  if (const auto n = fields.get("shininess")) {
    if (!(*n)->is_number() || !((*n)->get<double>() >= 1 && (*n)->get<double>() <= 1000)) {
      failGot(*n, "a number in [1, 1000]");
    }
    body.shininess = (*n)->get<double>();
  }
  if (const auto n = fields.get("outline")) body.outline = boolean(*n);
  if (const auto n = fields.get("outline_color")) body.outline_color = color(*n);
  if (const auto n = fields.get("axes")) body.axes = boolean(*n);
  if (const auto n = fields.get("axes_length")) body.axes_length = length(*n);
  if (const auto n = fields.get("trail")) body.trail = boolean(*n);
  if (const auto n = fields.get("ghosts")) body.ghosts = integer(*n, 0, kMaxGhosts);
  if (const auto n = fields.get("parent")) body.parent = nonEmptyString(*n);
  if (const auto n = fields.get("motion")) body.motion = parseMotion(*n);
  if (const auto n = fields.get("screw_axis")) {
    body.screw_axis = boolean(*n);
    const auto* keys = std::get_if<KeyframesSpec>(&body.motion);
    if (body.screw_axis &&
        (keys == nullptr || keys->options.interpolation != KeyframeInterpolation::kScLerp)) {
      fail(n->pointer,
           "'screw_axis' applies only to a \"keyframes\" or \"trajectory\" motion with \"sclerp\" "
           "interpolation");
    }
  }
  return body;
}

const std::vector<std::string> kPrimitives = {"cube", "box",   "sphere", "cylinder",
                                              "cone", "arrow", "plane"};

MeshSpec Parser::parseMesh(const Node& node) const {
  if (node->is_string()) return parseMeshFile(node);
  requireObject(node,
                "a primitive such as {\"primitive\": \"cube\", \"size\": 2} or the path of a mesh "
                "file");
  const bool has_primitive = node->contains("primitive");
  const bool has_file = node->contains("file");
  if (has_primitive && has_file) fail(node.pointer, "give 'primitive' or 'file', not both");
  if (has_file) {
    const Fields fields(*this, node, SceneObject::kMeshFile);
    FileMesh mesh = parseMeshFile(fields.require("file"));
    if (const auto n = fields.get("scale")) mesh.scale = positive(*n);
    if (const auto n = fields.get("up")) mesh.y_up = choice(*n, {"z", "y"}) == 1;
    if (const auto n = fields.get("node")) mesh.node = nonEmptyString(*n);
    // A node's mesh is drawn in the node's own frame; the file's up axis is the "gltf" motion's
    // business (its "up" turns the node's world pose). Turning the mesh too turned it twice.
    if (const auto n = fields.get("up"); n && mesh.y_up && !mesh.node.empty()) {
      fail(n->pointer,
           "a glTF node's mesh is drawn in the node's own frame, where the file's up axis does not "
           "apply: the \"gltf\" motion's \"up\" (\"y\" by default) already turns the node; "
           "leave \"up\" out here");
    }
    return mesh;
  }
  if (!has_primitive) {
    fail(node.pointer, "missing required key 'primitive' (or 'file' for a mesh file)");
  }
  switch (choice(node.child("primitive"), kPrimitives)) {
    case 0: {
      const Fields fields(*this, node, SceneObject::kMeshCube);
      CubeMesh mesh;
      if (const auto n = fields.get("size")) mesh.size = positive(*n);
      return mesh;
    }
    case 1: {
      const Fields fields(*this, node, SceneObject::kMeshBox);
      BoxMesh mesh;
      if (const auto n = fields.get("size")) {
        mesh.size = numbers<3>(*n, "an array of 3 positive numbers");
        if (!(mesh.size.minCoeff() > 0)) failGot(*n, "an array of 3 positive numbers");
      }
      return mesh;
    }
    case 2: {
      const Fields fields(*this, node, SceneObject::kMeshSphere);
      SphereMesh mesh;
      if (const auto n = fields.get("radius")) mesh.radius = positive(*n);
      return mesh;
    }
    case 3: {
      const Fields fields(*this, node, SceneObject::kMeshCylinder);
      CylinderMesh mesh;
      if (const auto n = fields.get("radius")) mesh.radius = positive(*n);
      if (const auto n = fields.get("height")) mesh.height = positive(*n);
      return mesh;
    }
    case 4: {
      const Fields fields(*this, node, SceneObject::kMeshCone);
      ConeMesh mesh;
      if (const auto n = fields.get("radius")) mesh.radius = positive(*n);
      if (const auto n = fields.get("height")) mesh.height = positive(*n);
      return mesh;
    }
    case 5: {
      const Fields fields(*this, node, SceneObject::kMeshArrow);
      ArrowMesh mesh;
      if (const auto n = fields.get("length")) mesh.length = positive(*n);
      if (const auto n = fields.get("radius")) mesh.radius = positive(*n);
      return mesh;
    }
    default: {
      const Fields fields(*this, node, SceneObject::kMeshPlane);
      PlaneMesh mesh;
      if (const auto n = fields.get("size")) {
        mesh.size = numbers<2>(*n, "an array of 2 positive numbers");
        if (!(mesh.size.minCoeff() > 0)) failGot(*n, "an array of 2 positive numbers");
      }
      return mesh;
    }
  }
}

FileMesh Parser::parseMeshFile(const Node& node) const {
  FileMesh mesh;
  mesh.path = inputFile(node, "mesh file", /*nonempty=*/true);
  return mesh;
}

std::filesystem::path Parser::inputFile(const Node& node, const std::string& noun,
                                        bool nonempty) const {
  const std::string given = nonEmptyString(node);
  if (given.find('\0') != std::string::npos) {
    fail(node.pointer, "the " + noun.substr(0, noun.find(' ')) + " path contains a NUL character");
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path path = fs::path(given);
  if (path.is_relative()) path = base_dir_ / path;
  const fs::path absolute = fs::absolute(path, ec);
  if (!ec) path = absolute;
  path = path.lexically_normal();
  const std::string shown = quoteString(given) + " (" + sanitizeForMessage(path.string()) + ")";
  const fs::file_status status = fs::status(path, ec);
  // status() fails without saying "not found" for a loop or an unreadable parent directory.
  if (ec == std::errc::too_many_symbolic_link_levels) {
    fail(node.pointer, noun + " " + shown + " is a symbolic link loop (it cannot be resolved)");
  }
  if (ec && status.type() == fs::file_type::none) {
    fail(node.pointer, noun + " " + shown + " cannot be resolved: " + ec.message());
  }
  if (!fs::exists(status)) fail(node.pointer, noun + " " + shown + " does not exist");
  if (fs::is_directory(status)) fail(node.pointer, noun + " " + shown + " is a directory");
  if (!fs::is_regular_file(status)) {
    fail(node.pointer, noun + " " + shown + " is not a regular file");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) fail(node.pointer, noun + " " + shown + " cannot be read: " + ec.message());
  if (size == 0 && nonempty) fail(node.pointer, noun + " " + shown + " is empty");
  std::ifstream probe(path, std::ios::binary);
  if (!probe || (nonempty && probe.peek() == std::ifstream::traits_type::eof())) {
    fail(node.pointer, noun + " " + shown + " cannot be read");
  }
  return path;
}

}  // namespace dqanim::scene::parsing
