#pragma once
// The scene parser's insides, shared by its source files (scene_parser.cpp: the top level, the
// output, time, lights and the links between bodies; parse_camera.cpp, parse_label.cpp,
// parse_body.cpp, parse_motion.cpp, parse_pose.cpp: one kind of object each; parser_support.cpp:
// how values are described in messages, and the keys of an object). Private to the scene library.

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <new>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <vector>

#include "dqanim/common/message_text.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/number_text.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "dqanim/scene/design_input.hpp"
#include "dqanim/scene/image_size.hpp"
#include "dqanim/scene/json_document.hpp"
#include "dqanim/scene/scene_keys.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "dqanim/scene/suggest.hpp"
#include "dqanim/scene/trajectory_file.hpp"
#include "dqanim/scene/urdf_model.hpp"
#include "shared_reads.hpp"

namespace tinygltf {
class Model;
}

namespace dqanim::scene::parsing {

using json = nlohmann::ordered_json;
using Vec3 = Eigen::Vector3d;

// The first problem found; thrown inside this file only and turned into an Error by parseScene(),
// so the schema walk reads as a list of checks instead of a chain of early returns.
struct ParseFailure {
  std::string message;
};

// ---------------------------------------------------------------------------------------------
// Describing values in messages (parser_support.cpp).

/// A string value in double quotes, escaped, cut at kMaxShownNameBytes (40, "…"): quotedName().
std::string quoteString(const std::string& s);
/// What a value is, for "got …": the value itself when short, else its kind.
std::string describe(const json& v);
std::string describe(const Vec3& v);
/// A key or a body name in single quotes, cut like a quoted value: quotedName(key, '\'').
std::string quoteKey(std::string_view key);
/// Words in single quotes, separated by commas.
std::string joinQuoted(const std::vector<std::string>& words);
/// Every body's index by its name (names are unique once parsed).
std::map<std::string, std::size_t> bodyIndices(const Scene& scene);

// ---------------------------------------------------------------------------------------------
// A value and its JSON pointer.

struct Node {
  const json* value;
  std::string pointer;

  const json& operator*() const { return *value; }
  const json* operator->() const { return value; }
  Node child(std::string_view key) const {
    return Node{&value->at(std::string(key)), pointer + "/" + escapeJsonPointerToken(key)};
  }
  Node element(std::size_t i) const {
    return Node{&(*value)[i], pointer + "/" + std::to_string(i)};
  }
};

inline bool allFinite(const Vec3& v) { return v.allFinite(); }

class Parser;

// The keys of one JSON object, checked against the keys its kind of object may have (the table of
// scene_keys.cpp, which docs/scene.schema.json agrees with).
class Fields {
 public:
  Fields(const Parser& parser, Node node, SceneObject object);
  bool has(std::string_view key) const { return node_->contains(std::string(key)); }
  std::optional<Node> get(std::string_view key) const {
    if (!has(key)) return std::nullopt;
    return node_.child(key);
  }
  Node require(std::string_view key) const;
  const Node& node() const { return node_; }

 private:
  const Parser& parser_;
  Node node_;
};

class Parser {
 public:
  Parser(std::string display_name, std::filesystem::path base_dir, const policy::Policy& policy)
      : name_(std::move(display_name)),
        base_dir_(std::move(base_dir)),
        policy_(policy),
        gltf_models_(policy.get(policy::Limit::kGltfBytes)),
        trajectories_(policy::saturatingProduct(policy.get(policy::Limit::kTrajectoryRows),
                                                sizeof(Keyframe))),
        tracks_(UINT64_MAX) {}

  LoadedScene parse(const json& root);
  /// A `dqanim design` input document {"poses": [...], "parameters": [...], "comment": "..."}
  /// (parse_design_input.cpp), its warnings included.
  DesignInput parseDesignDocument(const json& root);

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw ParseFailure{prefix(pointer) + message};
  }
  [[noreturn]] void failGot(const Node& node, const std::string& expected) const {
    fail(node.pointer, "expected " + expected + ", got " + describe(*node));
  }
  void warn(const std::string& pointer, const std::string& message) {
    warnings_.push_back(prefix(pointer) + message);
  }

  // Requires an object; `expected` names what it should be in the message.
  void requireObject(const Node& node, const std::string& expected = "an object") const {
    if (!node->is_object()) failGot(node, expected);
  }

 private:
  std::string prefix(const std::string& pointer) const {
    return pointer.empty() ? name_ + ": " : name_ + ": " + sanitizeForMessage(pointer) + ": ";
  }

  // Scalars.
  double number(const Node& node) const {
    if (number_strings_ && node->is_string()) return numberString(node);
    if (!node->is_number()) failGot(node, number_strings_ ? kNumberOrFraction : "a number");
    const double v = node->get<double>();
    if (!std::isfinite(v)) failGot(node, "a finite number");
    return v;
  }
  /// A number written as a string ("-3/7", "0.25"), accepted where number_strings_ is set.
  double numberString(const Node& node) const {
    const Result<double> v = parseNumberText(node->get<std::string>());
    if (!v) fail(node.pointer, v.error().message);
    return *v;
  }
  double positive(const Node& node) const {
    if (!node->is_number() || !(node->get<double>() > 0) || !std::isfinite(node->get<double>())) {
      failGot(node, "a positive number");
    }
    return node->get<double>();
  }
  /// A length in scene units: positive and within the coordinates a pose may have.
  double length(const Node& node) const {
    const double v = positive(node);
    if (v > kMaxPoseCoordinate) failGot(node, "a positive number ≤ 1e18");
    return v;
  }
  double nonNegative(const Node& node) const {
    if (!node->is_number() || !(node->get<double>() >= 0) || !std::isfinite(node->get<double>())) {
      failGot(node, "a number ≥ 0");
    }
    return node->get<double>();
  }
  double unitInterval(const Node& node) const {
    if (!node->is_number() || !(node->get<double>() >= 0 && node->get<double>() <= 1)) {
      failGot(node, "a number in [0, 1]");
    }
    return node->get<double>();
  }
  int integer(const Node& node, long long lo, long long hi) const {
    const std::string expected =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!node->is_number()) failGot(node, expected);
    const double v = node->get<double>();
    // Integers, and numbers written with a fraction or exponent that are integral (640.0, 1e3).
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v)) {
      failGot(node, expected);
    }
    return static_cast<int>(v);
  }
  bool boolean(const Node& node) const {
    if (!node->is_boolean()) failGot(node, "true or false");
    return node->get<bool>();
  }
  std::string nonEmptyString(const Node& node) const {
    if (!node->is_string() || node->get_ref<const std::string&>().empty()) {
      failGot(node, "a non-empty string");
    }
    return node->get<std::string>();
  }
  // One of `choices`; the index of the match.
  std::size_t choice(const Node& node, const std::vector<std::string>& choices) const {
    const std::string expected = "one of " + joinQuoted(choices);
    if (!node->is_string()) failGot(node, expected);
    const std::string& s = node->get_ref<const std::string&>();
    for (std::size_t i = 0; i < choices.size(); ++i) {
      if (s == choices[i]) return i;
    }
    std::string message = "expected " + expected + ", got " + describe(*node);
    if (const auto match = closestMatch(s, choices))
      message += " — did you mean \"" + *match + "\"?";
    fail(node.pointer, message);
  }

  // Fixed-size arrays of numbers.
  template <int N>
  Eigen::Matrix<double, N, 1> numbers(const Node& node, const std::string& expected) const {
    if (!node->is_array() || node->size() != static_cast<std::size_t>(N)) failGot(node, expected);
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) {
      const json& e = (*node)[static_cast<std::size_t>(i)];
      if (number_strings_ && e.is_string()) {
        out[i] = numberString(node.element(static_cast<std::size_t>(i)));
        continue;
      }
      if (!e.is_number() || !std::isfinite(e.get<double>())) failGot(node, expected);
      out[i] = e.get<double>();
    }
    return out;
  }
  Vec3 vector3(const Node& node) const { return numbers<3>(node, "an array of 3 numbers"); }
  Vec3 nonZeroVector(const Node& node, const std::string& noun) const {
    const Vec3 v = vector3(node);
    if (v.cwiseAbs().maxCoeff() == 0) fail(node.pointer, "the " + noun + " is zero");
    return v;
  }
  Rgb color(const Node& node) const {
    const std::string expected = "an array of 3 numbers in [0, 1]";
    if (!node->is_array() || node->size() != 3) failGot(node, expected);
    Rgb out;
    for (std::size_t i = 0; i < 3; ++i) {
      const json& e = (*node)[i];
      if (!e.is_number() || !(e.get<double>() >= 0 && e.get<double>() <= 1)) {
        failGot(node, expected);
      }
      out[static_cast<Eigen::Index>(i)] = e.get<double>();
    }
    return out;
  }
  template <int N>
  Eigen::Matrix<double, N, N> matrix(const Node& node, const std::string& expected) const {
    if (!node->is_array() || node->size() != static_cast<std::size_t>(N)) failGot(node, expected);
    Eigen::Matrix<double, N, N> m;
    for (int r = 0; r < N; ++r) {
      const Node row = node.element(static_cast<std::size_t>(r));
      m.row(r) = numbers<N>(row, "an array of " + std::to_string(N) + " numbers (row " +
                                     std::to_string(r) + " of " + expected + ")")
                     .transpose();
    }
    return m;
  }
  void checkRotationBlock(const Node& node, const Eigen::Matrix3d& r) const {
    if (isRotationMatrix(r, kUnitTolerance)) return;
    const double det = r.determinant();
    if (!(det > 0)) {
      fail(node.pointer, "expected a rotation matrix, got one with determinant " +
                             formatShortest(det) + (det < 0 ? " (a reflection)" : ""));
    }
    const double error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    fail(node.pointer, "expected a rotation matrix (max |RᵀR − I| ≤ " +
                           formatShortest(kUnitTolerance) +
                           "), got one with max |RᵀR − I| = " + formatShortest(error));
  }

  // Sections.
  OutputSettings parseOutput(const Node& node) const;
  TimeRange parseTime(const Node& node) const;
  CameraSettings parseCamera(const Node& node);
  /// The keys that move the camera: follow, follow_rotation, look_at, motion.
  void parseCameraMotion(const Fields& fields, CameraSettings& camera);
  /// The static checks of the camera rig: a target apart from the position, an up vector not
  /// along the view (left to the frames when the camera looks at a moving body).
  void checkCameraRig(const Node& node, const CameraSettings& camera) const;
  std::vector<Light> parseLights(const Node& node) const;
  LabelSettings parseLabel(const Node& node) const;
  std::string labelText(const Node& node) const;
  BodySpec parseBody(const Node& node);
  MeshSpec parseMesh(const Node& node) const;
  FileMesh parseMeshFile(const Node& node) const;
  MotionSpec parseMotion(const Node& node);
  /// An interpolation's name ("sclerp", "slerp", …): a keyframes motion's "interpolation" and a
  /// glTF motion's "resample".
  KeyframeInterpolation interpolationName(const Node& node) const;
  /// A "gltf" motion: a node's animation read from a glTF file (parse_gltf_motion.cpp).
  GltfSpec parseGltfMotion(const Fields& fields);
  /// "interpolation", "translation" and "shortest_path" of a keyframes or trajectory motion.
  KeyframeTrackOptions parseKeyframeOptions(const Fields& fields) const;
  KeyframesSpec parseKeyframes(const Fields& fields);
  /// A "trajectory" motion: the file's rows as the keys of a keyframe track (parse_trajectory.cpp).
  KeyframesSpec parseTrajectory(const Fields& fields);
  /// The rows of a trajectory file, read once per scene (trajectories_).
  std::shared_ptr<const Trajectory> readTrajectory(const Node& file,
                                                   const std::filesystem::path& path,
                                                   TrajectoryFormat format,
                                                   const std::string& given);
  /// The glTF model of a "gltf" motion's file, read once per scene (gltf_models_); errors are the
  /// loader's sentences.
  Result<std::shared_ptr<const tinygltf::Model>> readGltfModel(const std::filesystem::path& path);
  /// Refuses a "spline" track (`options`) through more keys than the policy's `spline_keys`:
  /// its C² solve holds about a kilobyte a key (keyframes, trajectories, a glTF's "resample").
  void checkSplineKeys(const std::string& pointer, const KeyframeTrackOptions& options,
                       std::size_t keys) const {
    if (options.interpolation != KeyframeInterpolation::kSpline) return;
    if (auto ok = policy_.check(policy::Limit::kSplineKeys, keys, "the \"spline\" track"); !ok) {
      fail(pointer, ok.error().message + "; or use \"sclerp\" or \"bspline\"");
    }
  }
  /// The absolute path of the input file named by the string at `node`, resolved against the
  /// scene file's directory; it must be an existing, non-empty (when `nonempty`), readable regular
  /// file. `noun` names it in messages ("mesh file").
  std::filesystem::path inputFile(const Node& node, const std::string& noun, bool nonempty) const;
  MotionPolynomialSpec parseMotionPolynomial(const Fields& fields) const;
  /// "parameter", "order" (below degree!) and "linkage" of a polynomial motion of that degree.
  void parsePolynomialOptions(const Fields& fields, std::size_t degree,
                              MotionPolynomialSpec& spec) const;
  /// A "through_poses" motion: the design's curve through the poses (kinematics'
  /// interpolatePoses()) as a motion polynomial with coefficients (parse_design_input.cpp).
  MotionPolynomialSpec parseThroughPoses(const Fields& fields);
  /// The "poses" array (3 or 4 pose objects in any pose form; a "dual_quaternion" may be any non-zero
  /// multiple of a pose) and the optional "parameters" array (a number or null = ∞ per pose).
  DesignInput parseDesignPoses(const Node& poses, const std::optional<Node>& parameters,
                               const std::optional<Node>& free_parameter);
  /// "parameters" of `poses` poses: one per pose (four poses: or the first three), each a number,
  /// a number string or null for t = ∞.
  std::vector<ProjectiveParameter> parseDesignParameters(const Node& t, std::size_t poses);
  /// A pose in any of its forms (parsePoseForm()), its translation within ±kMaxPoseCoordinate.
  DualQuaterniond parsePose(const Fields& fields);
  DualQuaterniond parsePoseForm(const Fields& fields);
  Quaterniond parseRotation(const Node& node);
  DualQuaterniond parseDualQuaternion(const Node& node);
  /// Design inputs are Study numbers: a "dual_quaternion" may then be any non-zero multiple of a
  /// unit one without a warning (parseDesignPoses() sets it while it parses).
  bool pose_multiples_ = false;
  /// Inside a design input (poses, parameters, free parameter): numbers may also be strings such
  /// as "-3/7" or "0.25", which `dqanim design --exact` reads as the exact fractions they spell.
  bool number_strings_ = false;
  static constexpr const char* kNumberOrFraction = "a number or a string such as \"-3/7\"";
  /// "robots" (parse_robot.cpp): each robot's links appended to scene.bodies as ROBOT/LINK.
  void parseRobots(const Node& node, Scene& scene);
  RobotSpec parseRobot(const Node& node, Scene& scene);
  /// A robot's "links": per link name the overlays of its body (axes, trail, ghosts, opacity).
  void parseRobotLinks(const Node& node, const UrdfModelData& model, Scene& scene,
                       const RobotSpec& robot) const;
  struct RobotJoints;
  /// "joints": constants and keys; "joint_trajectory": a CSV of joint columns. Each value is
  /// checked against the joint's limits (and its mimics').
  void parseJointValues(const Node& node, RobotJoints& joints);
  void parseJointTrajectory(const Node& node, RobotJoints& joints);
  /// The index of the joint a value is given for, refused unless it is movable, no mimic and
  /// not given yet.
  std::size_t drivenJoint(const RobotJoints& joints, const std::string& name,
                          const std::string& pointer) const;
  void checkJointValue(const RobotJoints& joints, std::size_t j, double value,
                       const std::string& pointer, const std::string& where) const;
  /// The motion of the link that joint j moves.
  RobotJointSpec jointMotion(const RobotJoints& joints, std::size_t j) const;
  void resolveParents(Scene& scene, const Node& bodies) const;
  /// The index of the body named `name` (at `pointer`), with a did-you-mean when there is none.
  /// `index_of` maps every body name to its index.
  std::size_t bodyIndex(const Scene& scene, const std::map<std::string, std::size_t>& index_of,
                        const std::string& name, const std::string& pointer) const;
  void resolveCameraBodies(Scene& scene, const Node& camera) const;
  /// The mesh draws of one frame, Σ (1 + ghosts), against the policy's `draws_per_frame`.
  void checkDraws(const Scene& scene, const std::string& pointer) const {
    std::uint64_t draws = 0;
    for (const BodySpec& body : scene.bodies) draws += 1 + static_cast<std::uint64_t>(body.ghosts);
    if (auto ok = policy_.check(policy::Limit::kDrawsPerFrame, draws,
                                std::to_string(scene.bodies.size()) + " bodies with their ghosts");
        !ok) {
      fail(pointer, ok.error().message);
    }
  }

  std::string name_;
  std::filesystem::path base_dir_;
  const policy::Policy& policy_;
  std::vector<std::string> warnings_;
  /// What the motions read from files, shared by the bodies that name the same file
  /// (shared_reads.hpp): glTF models, trajectory rows (by file and format), and the keyframe
  /// tracks made of the rows (by file, format, time mapping and options: the scene holds them).
  SharedReads<FileIdentity, tinygltf::Model> gltf_models_;
  /// A node's animation by file and "#INDEX" or "=NAME" of the animation, a NUL, the node.
  SharedReads<std::pair<FileIdentity, std::string>, GltfNodeAnimation> gltf_animations_{UINT64_MAX};
  SharedReads<std::pair<FileIdentity, int>, Trajectory> trajectories_;
  using TrackKey = std::tuple<FileIdentity, int, std::optional<double>, double, int, int, bool>;
  SharedReads<TrackKey, KeyframeTrack> tracks_;
};

}  // namespace dqanim::scene::parsing
