// `dqanim design`: the motion polynomial through three or four poses and its Bennett or 6R
// linkage, exactly where it can be (docs/motion-polynomials.md, "Design").
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "dqanim/common/number_format.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/mechanism/design_report.hpp"

namespace dqanim::cli {
namespace {

constexpr const char* kDesignHelpFooter = R"(Input (a JSON file, or - / nothing for stdin):
  {"poses": [POSE, POSE, POSE], "parameters": [t0, t1, t2]}           a quadratic (Bennett)
  {"poses": [POSE, POSE, POSE, POSE], "parameters": [t0, t1, t2(, t3)],
   "free_parameter": mu}                                               a cubic (6R)
each POSE in any of the scene's pose forms ({"translation": [x,y,z], "rotation": {...}},
{"dual_quaternion": [w,x,y,z,dw,dx,dy,dz]} - any non-zero multiple, 8 Study numbers -, or
{"matrix4": [[...], ...]}); "parameters" is optional (default 0, 1, null), null meaning t = infinity.
Four poses: t3 follows from t0, t1, t2 (two values; by default the smaller); the cubic has a free
parameter mu (default: the one keeping the weights of the four poses most balanced).
Numbers may also be strings such as "-3/7" (read exactly by --exact).
Example (scenes/design_three_poses.json's poses):
  {"poses": [{"translation": [0, 0, 0]},
             {"translation": [1, 0, 0.5], "rotation": {"axis": [0, 0, 1], "angle_deg": 90}},
             {"translation": [1, 1, 1], "rotation": {"axis": [1, 0, 0], "angle_deg": 180}}]}

Output (--format json, the default) has the stable keys
  polynomial      C(t) ascending, C0 first, 8 numbers each: the input of `dqanim factor`;
                  C(ti) is a multiple of pose i, the leading Cn has a unit primal part
  parameters      the t of each pose (null for infinity)
  factorizations  the factorizations of the monic Cn^-1 C (2 or 6), as `dqanim factor` prints
                  them: C = Cn (t - H1)...(t - Hn)
  linkage         kind ("bennett" or "6R"), configuration (pose 0's t: the end effector at pose
                  0), joint_axes (loop order H1..Hn of one factorization, Kn..K1 of another that
                  shares no axis; Pluecker lines: unit direction, moment = point x direction, world
                  frame) and denavit_hartenberg (per joint i: d, theta; per link i from joint i to
                  joint i+1: a, alpha; radians)
and free_parameter (mu of a cubic, null for three poses), warnings (e.g. a dual quaternion
slightly off the Study quadric that was projected), and with --exact the key exact: {"split":
true, "polynomial", "parameters", "free_parameter", "monic", "norm_polynomial",
"quadratic_factors", "factorizations"} with every number a string "p/q", or {"split": false,
"message": "... falling back to floating point"} (plus the exact curve when only the factoring
failed). Exact poses: numbers as written (0.1 is 1/10), rotations as a quaternion, an exactly
orthogonal matrix or a multiple of 90 degrees about an axis of rational length. A cubic's exact mu
refers to the exact poses' Study numbers; without "free_parameter" it is the simplest fraction
within the default's accuracy, and the floating design uses the same curve.
--format text writes the same for people (angles in degrees).

Exit codes: 0 success; 2 unusable input (unreadable file, malformed JSON - the message names the
JSON location such as /poses/1/rotation -, or no motion through the poses, with the reason: two
equal poses, equal parameters, two poses whose relative displacement has zero pitch (the line
joining them lies in the Study quadric), the plane of the poses inside the Study quadric, a curve
with a real factor, which makes the linkage degenerate; four poses in a plane, no real lines on
their quadric, a t3 the others do not allow, a free parameter that drops a pose); 1 standard
output cannot be written. Errors go to stderr; stdout then stays empty.)";

struct DesignOptions {
  std::string file = "-";
  std::string format = "json";
  std::string urdf;
  mechanism::DesignOptions job;
};

int runDesign(const DesignOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.urdf.empty() && options.file != "-" && sameFile(options.urdf, options.file)) {
    err << "dqanim design: --urdf: " << options.urdf << " is the input file\n";
    return kExitBadInput;
  }
  const Result<std::string> text =
      options.file == "-"
          ? readDescriptorBounded(STDIN_FILENO, mechanism::kMaxDesignInputBytes, "<stdin>",
                                  "a JSON file")
          : readFileBounded(options.file, mechanism::kMaxDesignInputBytes, "a JSON file");
  if (!text) {
    err << "dqanim design: " << text.error().message << "\n";
    return kExitBadInput;
  }
  const Result<mechanism::DesignInput> input =
      mechanism::parseDesignInput(*text, options.file, commandPolicy());
  if (!input) {
    err << "dqanim design: " << input.error().message << "\n";
    return kExitBadInput;
  }
  const Result<mechanism::DesignReport> report = mechanism::designMotion(*input, options.job);
  if (!report) {
    err << "dqanim design: " << report.error().message << "\n";
    return kExitBadInput;
  }
  if (report->exact && !report->exact->exact) {
    err << "dqanim design: " << input->name << ": "
        << mechanism::exactFallbackMessage(*report->exact) << "\n";
  }
  if (!options.urdf.empty()) {
    // Every numbered file too: chain.urdf writes chain-1.urdf, which may be the input.
    std::vector<InputFile> inputs;
    if (options.file != "-") inputs.push_back({options.file, "the input file"});
    const auto written = mechanism::writeDesignUrdfs(options.urdf, *report, inputs);
    if (!written) {
      const bool refused = written.error().kind == ErrorKind::kBadInput;
      err << "dqanim design: " << (refused ? "" : "--urdf: ") << written.error().message << "\n";
      return refused ? kExitBadInput : kExitFailure;
    }
    err << "dqanim design: wrote " << countText(written->size(), "URDF file") << ": "
        << pathList(*written) << "\n";
  }
  out << (options.format == "text" ? mechanism::formatDesignText(*report)
                                   : mechanism::formatDesignJson(*report));
  out.flush();
  // A failed write to standard output is reported once, by cli::run() (standard_streams.hpp).
  return out ? kExitSuccess : kExitFailure;
}

}  // namespace

void addDesignCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<DesignOptions>();
  CLI::App* cmd = app.add_subcommand(
      "design",
      "Design a rational motion through three or four poses: the quadratic (Brunnthaler-"
      "Schroecker-Husty) or cubic (Hegedues-Schicho-Schroecker) motion polynomial through them, "
      "its factorizations and its Bennett or 6R linkage.");
  cmd->add_option("file", options->file, "Input JSON file, or - for stdin (the default)");
  cmd->add_option("--format", options->format, "json (default) or text")
      ->check(CLI::IsMember({"json", "text"}));
  cmd->add_option("--urdf", options->urdf,
                  "Also write each factorization's open chain of revolute joints as URDF (FILE, "
                  "or FILE-1, FILE-2, ... for several), based at the leading coefficient so the "
                  "end effector passes through the given poses; docs/motion-polynomials.md")
      ->type_name("FILE");
  cmd->add_flag("--exact", options->job.exact,
                "Also design in exact rational arithmetic (GMP) when the poses are rational "
                "(numbers as written, \"p/q\" strings allowed; rotations as quaternions, exact "
                "rotation matrices or multiples of 90 degrees) and the norm polynomial splits "
                "over Q; else say so and fall back to floating point");
  cmd->footer(kDesignHelpFooter);
  cmd->callback([options, &exit_code]() { exit_code = runDesign(*options, std::cout, std::cerr); });
}

}  // namespace dqanim::cli
