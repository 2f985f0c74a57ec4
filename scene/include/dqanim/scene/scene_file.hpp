#pragma once
/// \file
/// The scene file as plain data: what `parseScene()` / `loadSceneFile()` (scene_parser.hpp) return
/// after validating a scene JSON file. docs/scene-format.md documents every field; the defaults
/// below are the ones a file gets when it leaves a field out.
///
/// Everything here is already checked: numbers are finite, colours are in [0, 1], sizes are
/// positive, rotations are unit quaternions, poses are unit dual quaternions, key times increase
/// strictly, parent names exist and form no cycle, mesh files exist. Motion polynomials are
/// checked for shape only (8 numbers per coefficient); their algebra is checked where they are
/// turned into motions.
///
/// Conventions are those of kinematics/: quaternions scalar first, poses v ↦ R v + t as
/// R + (ε/2) T R, 4×4 matrices [R t; 0 1] row-major in files. A body's motion gives
/// parent_T_body(t) (the world's frame for a body without parent).
///
/// Example:
///
///     auto loaded = scene::loadSceneFile("scenes/helix_cube.json");
///     const scene::Scene& s = loaded->scene;  // after checking loaded
///     for (const scene::Body& body : s.bodies) use(body.name, body.color);

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "dqanim/kinematics/dual_quaternion.hpp"
#include "dqanim/kinematics/joint_motion.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "dqanim/kinematics/quaternion.hpp"
#include "dqanim/scene/gltf_animation.hpp"

namespace dqanim::scene {

/// The largest |coordinate| of a pose's translation given in a scene (a static pose, a key): 1e18,
/// the mesh coordinate limit of the renderer (renderer::kMaxMeshCoordinate, whose reason applies:
/// the renderer works in float and squares differences of positions). A larger translation, or a
/// dual_quaternion whose dual part is so large that the translation 2 Q2 Q1* overflows, drew a
/// blank frame and printed null poses; it is refused.
inline constexpr double kMaxPoseCoordinate = 1e18;

/// An RGB colour, each channel in [0, 1].
using Rgb = Eigen::Vector3d;

/// "output": the image sequence.
struct OutputSettings {
  int width = 640;   ///< pixels, in [1, kMaxImageSide]
  int height = 480;  ///< pixels, in [1, kMaxImageSide]
  int frames = 120;  ///< number of frames N ≥ 1
  double fps = 30;   ///< frames per second, for videos only (> 0)
  int samples = 4;   ///< multisampling: 1 (off) or 4
  Rgb background = Rgb(1, 1, 1);
};

/// "time": the scene-time interval the frames sample, start ≤ end.
struct TimeRange {
  double start = 0;
  double end = 1;
};

/// Where a scene's TimeRange came from.
enum class TimeSource {
  kFile,     ///< the file's "time" key
  kMotions,  ///< no "time": the span of the motions that know theirs (sceneMotionSpan())
  kDefault,  ///< no "time" and no motion with a span: 0 … 1
};

enum class Projection { kPerspective, kOrthographic };

/// One directional light.
struct Light {
  /// The direction the light travels (from the light towards the scene), world coordinates, unit.
  Eigen::Vector3d direction = Eigen::Vector3d(-0.4, -0.6, -1).normalized();
  double intensity = 0.8;  ///< ≥ 0
  Rgb color = Rgb(1, 1, 1);
  /// true: `direction` is in camera coordinates (x right, y up, −z into the picture) and the
  /// light moves with the camera (`"space": "camera"`); false: world coordinates.
  bool camera_space = false;
};

/// Mesh primitives. All are centred at the body's origin; axial ones run along the body's z axis.
struct CubeMesh {
  double size = 2;  ///< edge length: the default is the cube [−1, 1]³ of Example 2.7
};
struct BoxMesh {
  Eigen::Vector3d size = Eigen::Vector3d(1, 1, 1);  ///< edge lengths along x, y, z
};
struct SphereMesh {
  double radius = 1;
};
struct CylinderMesh {
  double radius = 1;
  double height = 2;  ///< from z = −height/2 to z = +height/2
};
struct ConeMesh {
  double radius = 1;  ///< of the base disk at z = −height/2; the apex is at z = +height/2
  double height = 2;
};
struct ArrowMesh {
  double length = 2;    ///< from the origin to the tip, along +z
  double radius = 0.1;  ///< of the shaft; the head's size is the renderer's choice
};
struct PlaneMesh {
  Eigen::Vector2d size = Eigen::Vector2d(10, 10);  ///< a rectangle in the plane z = 0
};
/// A mesh file in any format assimp reads. The path is absolute, was resolved relative to the
/// scene file's directory and named an existing, non-empty, readable regular file when parsed.
struct FileMesh {
  std::filesystem::path path;
  double scale = 1;  ///< uniform scale applied to the file's coordinates, > 0
  /// The file's up axis: true for y-up files (glTF's convention, and of many exporters), which
  /// are turned +90° about x so that their up is dqanim's z; false: z-up, used as they are.
  bool y_up = false;
  /// "node": for a glTF file, the node whose own mesh is drawn, in the node's frame
  /// (scene/gltf_mesh.hpp; the companion of a "gltf" motion of that node); empty: the whole file,
  /// every node placed in the file's root frame.
  std::string node{};
};
/// One `visual` element of a URDF link (docs/robots.md): a box, cylinder, sphere or mesh file placed at
/// its origin in the link frame, with its scale and material colour.
struct UrdfVisual {
  /// BoxMesh (URDF size), CylinderMesh (radius, length along z, centred), SphereMesh, or FileMesh
  /// (the resolved file; its `scale` is 1: the URDF scale is `scale` below).
  std::variant<BoxMesh, CylinderMesh, SphereMesh, FileMesh> shape;
  DualQuaterniond link_T_visual;                     ///< the visual's `origin` element
  Eigen::Vector3d scale = Eigen::Vector3d(1, 1, 1);  ///< a mesh's scale="x y z", > 0
  /// The URDF material's rgb (inline or named at the robot level); none: the mesh file's own
  /// colours, else the default grey. A mesh file's own colours win over it (as RViz draws).
  std::optional<Rgb> color;
};
/// The visuals of a URDF link, drawn as one mesh in the link frame (empty: the link draws
/// nothing, like a URDF link without a `visual` element).
struct UrdfVisualsMesh {
  std::vector<UrdfVisual> visuals;
};
using MeshSpec = std::variant<CubeMesh, BoxMesh, SphereMesh, CylinderMesh, ConeMesh, ArrowMesh,
                              PlaneMesh, FileMesh, UrdfVisualsMesh>;

/// "helix": Example 2.7 with the scene time as t: γ(t) = (α cos t − α, α sin t, β t), rotation
/// about z by 2πt/T.
struct HelixSpec {
  double alpha = 2;
  double beta = 0.5;
  double period = 2 * std::numbers::pi;  ///< "T", > 0
};

/// "static": one constant pose.
struct StaticSpec {
  DualQuaterniond pose;  ///< unit
};

/// "keyframes": a track through poses at strictly increasing times; outside the keys the pose
/// clamps to the first or last key. A "trajectory" motion is read into one too: its file's rows
/// (trajectory_file.hpp) at their scene times are the keys. The interpolation, translation curve and shortest_path are
/// the kinematics' own KeyframeTrackOptions (keyframe_track.hpp), so the file's choices reach
/// the KeyframeTrack without a translation table.
struct KeyframesSpec {
  KeyframeTrackOptions options;
  /// Non-empty, times strictly increasing, poses unit. Each rotation keeps the sign the file gave
  /// (an axis-angle beyond π, a quaternion with negative w), which matters when
  /// options.shortest_path is false. Empty when `track` is set.
  std::vector<Keyframe> keys;
  /// The file a "trajectory" motion was read from (absolute, resolved like a mesh file); empty
  /// for "keyframes". Listed among the scene's inputs (scene_inputs.hpp), so that no output
  /// replaces it.
  std::filesystem::path file{};
  /// For a "trajectory" motion: the keyframe track of the file's rows at their scene times, made
  /// by the parser once and shared by every body (and the camera) that reads the same file with
  /// the same time mapping and options — the rows are then held once, in the track, not once per
  /// body (its keys are track->keys(); makeMotion() uses the track itself). Null otherwise.
  std::shared_ptr<const KeyframeTrack> track;

  /// The keys: track->keys() when there is a track, else `keys`.
  const std::vector<Keyframe>& keyframes() const { return track ? track->keys() : keys; }
};

/// Eight numbers [w, x, y, z, dw, dx, dy, dz] of a dual quaternion in a motion polynomial.
using DualQuaternionCoefficients = Eigen::Matrix<double, 8, 1>;

/// "motion_polynomial": P(t) = Σ A_i t^i (coefficients) or P(t) = (t − H1)⋯(t − Hn) (factors).
/// "drive": run the motion at a constant angular speed of one joint of the drawn factorization.
struct DriveSpec {
  int joint = 0;               ///< 0-based index of the factor (t − H_{joint+1})
  double speed_deg_per_s = 0;  ///< the joint's angle grows by this per second of scene time
};

struct MotionPolynomialSpec {
  enum class Form { kCoefficients, kFactors };
  Form form = Form::kCoefficients;
  /// Coefficients A_0, A_1, …, A_n in ascending powers (at least 2), or factors H_1, …, H_n in
  /// product order (at least 1). Only the shape is checked.
  std::vector<DualQuaternionCoefficients> values;
  /// true for "parameter": "full" (the whole closed motion, through t = ∞); otherwise the scene
  /// time start..end maps linearly onto parameter_start..parameter_end.
  bool full = true;
  double parameter_start = 0;
  double parameter_end = 1;
  /// "order": which factorization to draw (0-based index in the polynomial library's
  /// enumeration); empty when the file gives none.
  std::optional<int> order;
  bool linkage = false;  ///< draw the open revolute chain of the factorization
  /// Draw also the chain of factorization `loop_order` (index like "order"): together the two close
  /// the loop of the linkage (a "through_poses" motion's Bennett or 6R linkage).
  bool closed_loop = false;
  int loop_order = 1;
  /// Scene time drives one joint's angle (0 at the start: t = ∞) instead of the parameter sweep.
  std::optional<DriveSpec> drive;
};

/// "gltf": the motion of a node of a glTF 2.0 file (gltf_animation.hpp, docs/gltf.md), read and
/// checked when the scene is parsed.
struct GltfSpec {
  std::filesystem::path file;  ///< absolute, resolved like a mesh file
  /// The node's animation with its parent chain; never null in a parsed scene.
  std::shared_ptr<const GltfNodeAnimation> animation;
  /// "up": "y" (glTF's convention, the default): the file's world is turned by gltfYUpToZUp()
  /// so that its +Y is dqanim's +Z; false ("z"): the file's frame is used as it is.
  bool y_up = true;
  /// "resample": the node's poses at the union of its chain's key times, re-interpolated by a
  /// KeyframeTrack with this interpolation (and the other options' defaults); empty: evaluated as
  /// glTF does.
  std::optional<KeyframeTrackOptions> resample;
};

/// A URDF link's motion in its parent link's frame (a robot's joint, docs/robots.md):
/// parent_T_link(t) = origin · J(multiplier · q(t) + offset), kinematics/joint_motion.hpp.
struct RobotJointSpec {
  std::string joint;  ///< the URDF joint's name, for messages
  DualQuaterniond origin;
  JointType type = JointType::kFixed;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit
  /// The driving joint's values over time (the joint's own, or its `mimic` joint's); null: none,
  /// the joint stays at `offset`.
  std::shared_ptr<const JointCurve> value;
  double multiplier = 1;
  double offset = 0;
};

using MotionSpec = std::variant<HelixSpec, StaticSpec, KeyframesSpec, MotionPolynomialSpec,
                                GltfSpec, RobotJointSpec>;

/// "camera": a look-at camera. Without `follow` or `motion` its position, target and up are
/// world coordinates; with them they are coordinates of the camera rig's frame, which moves
/// (docs/scene-format.md, "Camera motion").
struct CameraSettings {
  Eigen::Vector3d position = Eigen::Vector3d(10, -12, 8);
  Eigen::Vector3d target = Eigen::Vector3d(0, 0, 0);
  Eigen::Vector3d up = Eigen::Vector3d(0, 0, 1);  ///< not parallel to target − position
  Projection projection = Projection::kPerspective;
  double fov_deg = 40;       ///< vertical field of view of the perspective camera, in (0, 180)
  double ortho_height = 10;  ///< world-space height of the orthographic view, > 0
  /// Whether the file gave `position` / `target`. A renderer may frame the motion itself for
  /// what the file leaves out (the defaults above are then only a fallback).
  bool position_given = false;
  bool target_given = false;
  bool ortho_height_given = false;  ///< false: an orthographic view is fitted to the motion
  /// "follow": the name of the body the camera rig rides with (empty: none) and its index in
  /// Scene::bodies. The rig frame is the body's origin with the world's axes, or the body's own
  /// frame when follow_rotation is true.
  std::string follow;
  std::optional<std::size_t> follow_index;
  bool follow_rotation = false;
  /// "look_at": the name of the body whose origin the camera looks at in every frame (empty:
  /// none; `target` is then not given) and its index in Scene::bodies.
  std::string look_at;
  std::optional<std::size_t> look_at_index;
  /// "motion": world_T_rig(t), the motion that carries the camera rig; never with `follow`.
  std::optional<MotionSpec> motion;

  /// Whether the camera moves: it follows a body, looks at one or rides on a motion.
  bool moves() const { return follow_index || look_at_index || motion; }
};

/// One entry of "bodies".
struct BodySpec {
  std::string name;  ///< non-empty, unique in the scene
  MeshSpec mesh = CubeMesh{};
  /// Where the mesh sits in the body frame (body_T_mesh): a link that rotates about its end has
  /// its mesh moved along it. Identity by default.
  DualQuaterniond mesh_offset;
  Rgb color = Rgb(0.8, 0.8, 0.8);
  double opacity = 1;  ///< in [0, 1]
  /// The material: Blinn–Phong specular weight in [0, 1] (0 matte) and exponent in [1, 1000],
  /// the dark edges on or off and their colour. Empty: the renderer's defaults (0.25, 48, the
  /// frame's outline colour).
  std::optional<double> specular;
  std::optional<double> shininess;
  bool outline = true;
  std::optional<Rgb> outline_color;
  bool axes = false;  ///< draw the body's moving frame
  /// The length of its frame's arrows, scene units; empty: Scene::axes_length or the default
  /// (preview::SceneView::axisLength()).
  std::optional<double> axes_length;
  bool trail = false;  ///< draw the path of the body's origin
  int ghosts = 0;      ///< number of faded earlier copies, ≥ 0
  /// Draw the screw axis of the current ScLerp segment ("keyframes" with "sclerp" only).
  bool screw_axis = false;
  std::string parent;  ///< empty: the world
  /// Index of the parent in Scene::bodies (set when `parent` is non-empty).
  std::optional<std::size_t> parent_index;
  /// "origin": a fixed pose between the parent and the motion, parent_T_motion (URDF's joint
  /// origin), so that the motion's keys hold only the joint's own motion: parent_T_body(t) =
  /// origin · motion(t). Empty: the identity (and no product is taken).
  std::optional<DualQuaterniond> origin;
  MotionSpec motion = StaticSpec{};
};

/// The corner of the image a label sits in.
enum class LabelCorner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };

/// "label": a caption drawn over every frame — a title and the frame's time and number
/// (preview/frame_label.hpp lays it out, image/text.hpp draws it). At least one of the three parts
/// is shown.
struct LabelSettings {
  std::string text;    ///< the title, on the first line; empty for none (UTF-8, no control chars)
  bool time = true;    ///< "t = 1.25 s"
  bool frame = false;  ///< "frame 12 of 120" (the number of its file, counted from 0)
  LabelCorner corner = LabelCorner::kTopLeft;
  /// The font size in pixels of a 480-pixel-high image, scaled with the image's height like the
  /// renderer's `_px` widths; in [kMinLabelSize, kMaxLabelSize].
  double size_px = 16;
  /// The text colour; none: dark grey on a light background, near white on a dark one.
  std::optional<Rgb> color;
};

/// The range of LabelSettings::size_px, and the longest title in bytes.
inline constexpr double kMinLabelSize = 4;
inline constexpr double kMaxLabelSize = 160;
inline constexpr std::size_t kMaxLabelTextBytes = 256;

/// One entry of "robots" (docs/robots.md): a URDF robot whose links are bodies named
/// ROBOT/LINK, Scene::bodies[first_body] (the root link) to [first_body + links − 1], parents
/// first.
struct RobotSpec {
  std::string name;
  std::filesystem::path urdf;  ///< absolute
  std::size_t first_body = 0;
  std::size_t links = 0;
};

/// A whole, validated scene.
struct Scene {
  OutputSettings output;
  TimeRange time;
  TimeSource time_source = TimeSource::kDefault;
  CameraSettings camera;
  /// The scene's lights. Empty with default_lights: the renderer's camera-relative rig
  /// (renderer::defaultLights(): a key light from the upper left, a fill from the right, a rim
  /// from behind), which lights what the camera sees from any position.
  std::vector<Light> lights;
  /// Whether an empty `lights` means the default rig (the file left `lights` out) rather than
  /// none (`"lights": []`, ambient only).
  bool default_lights = true;
  double ambient = 0.3;  ///< in [0, 1]
  bool ground = false;
  /// Whether each body casts a contact shadow straight down onto the ground plane (the plane of
  /// the ground grid, drawn or not).
  bool ground_shadow = false;
  bool world_axes = false;
  /// The length of every frame arrow (the bodies' axes and the world axes), scene units, in
  /// (0, kMaxPoseCoordinate]; empty: sized to the scene (preview::SceneView).
  std::optional<double> axes_length;
  /// The label drawn over every frame; none without a "label" key.
  std::optional<LabelSettings> label;
  /// The file's "bodies", then the links of every robot (RobotSpec), in that order.
  std::vector<BodySpec> bodies;
  std::vector<RobotSpec> robots;
};

/// The scene time of frame i of N: start + i·(end − start)/(N − 1), and start when N = 1.
///
/// Computed with std::lerp, so the last frame is exactly `end`. Precondition: 0 ≤ i < N
/// (scene.output.frames).
double frameTime(const Scene& scene, int i);

/// The scene-time interval a motion knows it covers: a "keyframes" or "trajectory" motion its
/// first … last key, a "gltf" motion the first … last key time of its node's chain, a robot link
/// the keys or trajectory rows of the joint that drives it. None for the
/// motions defined at every time the scene gives them (helix, static, motion polynomials, whose
/// parameter range is mapped onto the scene's time).
std::optional<TimeRange> motionTimeSpan(const MotionSpec& motion);

/// The union of motionTimeSpan() over the bodies' motions and the camera's; none when no motion
/// has a span. A scene file without "time" plays this span (TimeSource::kMotions).
std::optional<TimeRange> sceneMotionSpan(const Scene& scene);

/// The motion's "type" as a scene file names it: "helix", "static", "keyframes", "trajectory",
/// "motion_polynomial" (also for "through_poses", which is read into one), "gltf", or
/// "robot_joint" for a link of a "robots" entry.
std::string motionTypeName(const MotionSpec& motion);

/// The body indices ordered so that every parent comes before its children (bodies without
/// parent keep their file order first-come). Precondition: the parent links have no cycle (a
/// parsed scene's never do).
std::vector<std::size_t> parentsFirstOrder(const Scene& scene);

}  // namespace dqanim::scene
