// `dqanim poses SCENE [--frames A:B] [--derivatives]`: every body's world pose at every frame, as JSON on stdout.
// The poses come from dqanim::scene::SceneMotion::worldPoses(), the function `render` draws with.
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/frame_range.hpp"
#include "cli/scene_support.hpp"
#include "dqanim/kinematics/homogeneous_matrix.hpp"

namespace dqanim::cli {
namespace {

using nlohmann::ordered_json;

struct PosesArguments {
  std::string scene;
  std::string frames;
  bool derivatives = false;
};

constexpr const char* kPosesDescription =
    "Print every body's world pose at every frame as JSON on stdout: exactly the poses that\n"
    "`dqanim render` draws (world_T_body = world_T_parent * parent_T_body for bodies with a\n"
    "parent). Frame i of N is at time start + i*(end - start)/(N - 1).\n"
    "\n"
    "Output (one frame per line):\n"
    "  {\"frames\": [\n"
    "  {\"index\": 0, \"time\": 0.0, \"bodies\": [{\"name\": \"cube\",\n"
    "    \"dual_quaternion\": [w, x, y, z, dw, dx, dy, dz],\n"
    "    \"matrix\": [[r00, r01, r02, tx], [r10, r11, r12, ty], [r20, r21, r22, tz], [0, 0, 0, "
    "1]]}]},\n"
    "  ...]}\n"
    "dual_quaternion is the unit dual quaternion R + (e/2) T R, primal then dual part, scalar\n"
    "first; matrix is the same pose row-major in the graphics convention [R t; 0 1]. Bodies are "
    "in\n"
    "the scene file's order. Numbers are printed with enough digits to read back exactly.\n"
    "\n"
    "With --derivatives each body also has\n"
    "    \"body_twist\": [wx, wy, wz, vx, vy, vz],\n"
    "    \"body_twist_derivative\": [...]:\n"
    "the body twist (w, v) with X* dX/dt = (w + e v)/2: w the angular velocity (rad per unit\n"
    "of scene time) and v the velocity of the body origin (scene length units per unit of scene\n"
    "time), both in the body's own frame; and its time derivative (per unit of scene time\n"
    "squared). World motion: a body with a parent is composed through the chain. Exact for\n"
    "keyframes, trajectories, helix, static and motion polynomials (through_poses too); central\n"
    "differences of the poses (about 1e-7 relative) for glTF motions without resample.\n"
    "Keyframe tracks: at a key the right-hand derivatives (the left-hand ones at the last\n"
    "key), zero outside the key times.\n"
    "\n"
    "Limit: frames x bodies at most 100000000 poses (DQANIM_POLICY=FILE or\n"
    "DQANIM_LIMIT_POSES=N raise it; docs/robustness.md, \"Resource policy\").\n"
    "\n"
    "Exit status: 0 success, 1 standard output cannot be written (e.g. a full disk), 2 bad\n"
    "input (unreadable or invalid scene, bad --frames).\n"
    "\n"
    "Examples:\n"
    "  dqanim poses scenes/helix_cube.json > poses.json\n"
    "  dqanim poses scenes/helix_cube.json --frames 10:12\n"
    "  dqanim poses scenes/spline_compare.json --derivatives --frames 30\n"
    "  dqanim poses scenes/parent_child.json --frames 0 | jq '.frames[0].bodies[1].matrix'";

/// One line of the output: frame `index` at `time` with the bodies' world poses.
/// A 6-vector as a JSON array.
ordered_json vectorJson(const Vector6d& v) {
  ordered_json a = ordered_json::array();
  for (int k = 0; k < 6; ++k) a.push_back(v[k]);
  return a;
}

ordered_json frameJson(const scene::Scene& s, int index, double time,
                       const std::vector<DualQuaterniond>& poses,
                       const std::vector<PoseDerivatives>* derivatives) {
  ordered_json frame;
  frame["index"] = index;
  frame["time"] = time;
  frame["bodies"] = ordered_json::array();
  for (std::size_t b = 0; b < poses.size(); ++b) {
    ordered_json body;
    body["name"] = s.bodies[b].name;
    const auto c = poses[b].coefficients();
    body["dual_quaternion"] = ordered_json::array();
    for (int k = 0; k < 8; ++k) body["dual_quaternion"].push_back(c[k]);
    const Eigen::Matrix4d m = toGraphicsMatrix(poses[b]);
    body["matrix"] = ordered_json::array();
    for (int r = 0; r < 4; ++r) {
      ordered_json row = ordered_json::array();
      for (int col = 0; col < 4; ++col) row.push_back(m(r, col));
      body["matrix"].push_back(std::move(row));
    }
    if (derivatives != nullptr) {
      body["body_twist"] = vectorJson((*derivatives)[b].body_twist);
      body["body_twist_derivative"] = vectorJson((*derivatives)[b].body_twist_derivative);
    }
    frame["bodies"].push_back(std::move(body));
  }
  return frame;
}

int runPoses(const PosesArguments& args) {
  auto input = loadSceneInput(args.scene);
  if (!input) return kExitBadInput;
  const scene::Scene& s = input->scene;
  const std::optional<scene::FrameRange> selected = selectFrames(args.frames, s.output.frames);
  if (!selected) return kExitBadInput;
  const scene::FrameRange range = *selected;
  const auto frame_count = static_cast<std::uint64_t>(range.last - range.first + 1);
  if (auto ok = commandPolicy().check(
          policy::Limit::kPoses, policy::saturatingProduct(frame_count, s.bodies.size()),
          std::to_string(frame_count) + " frames × " + std::to_string(s.bodies.size()) + " bodies");
      !ok) {
    std::cerr << "dqanim: " << input->name << ": "
              << (args.frames.empty() ? std::string() : "--frames " + args.frames + ": ")
              << ok.error().message << "\n";
    return kExitBadInput;
  }
  auto motion = buildSceneMotion(*input);
  if (!motion) return kExitBadInput;

  // Streamed: the output of 10,000 bodies × 10⁶ frames is hundreds of GB, so it is written a
  // chunk at a time (kFlushBytes) and never held whole; a write error ends the command at once.
  constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  std::string out = "{\"frames\": [";
  const auto flush = [&out] {
    std::cout.write(out.data(), static_cast<std::streamsize>(out.size()));
    std::cout.flush();
    out.clear();
    return static_cast<bool>(std::cout);
  };
  // SIGINT/SIGTERM: the output stops at a whole frame line, unclosed (not JSON), and exit 1.
  const InterruptGuard guard;
  for (int i = range.first; i <= range.last; ++i) {
    if (interrupted()) {
      flush();
      return reportInterrupted("the poses on standard output stop before frame " +
                               std::to_string(i) + " (not a complete JSON document)");
    }
    const double t = scene::frameTime(s, i);
    out += i == range.first ? "\n" : ",\n";
    std::vector<PoseDerivatives> derivatives;
    if (args.derivatives) derivatives = motion->worldDerivatives(t);
    out +=
        frameJson(s, i, t, motion->worldPoses(t), args.derivatives ? &derivatives : nullptr).dump();
    if (out.size() >= kFlushBytes && !flush()) break;
  }
  if (std::cout) {
    out += "\n]}\n";
    flush();
  }
  // A failed write is reported once, by cli::run() (standard_streams.hpp).
  return std::cout ? kExitSuccess : kExitFailure;
}

}  // namespace

void addPosesCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PosesArguments>();
  CLI::App* sub = app.add_subcommand("poses", kPosesDescription);
  sub->add_option("SCENE", args->scene,
                  "scene file (JSON, docs/scene-format.md); - reads it from standard input, its "
                  "relative paths resolved against the current directory")
      ->required();
  sub->add_option("--frames", args->frames,
                  "frames A:B, both included, counted from 0 (also A:, :B, N); default all");
  sub->add_flag("--derivatives", args->derivatives,
                "also print each body's body_twist [wx,wy,wz,vx,vy,vz] (body frame, per unit of "
                "scene time) and body_twist_derivative");
  sub->callback([args, &exit_code] { exit_code = runPoses(*args); });
}

}  // namespace dqanim::cli
