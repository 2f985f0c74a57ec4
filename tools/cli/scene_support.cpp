// Shared pieces of the scene commands (see scene_support.hpp).
#include "cli/scene_support.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <variant>

#include "cli/commands.hpp"
#include "cli/mesh_import_mode.hpp"
#include "dqanim/common/output_path.hpp"
#include "dqanim/common/read_file.hpp"
#include "dqanim/renderer/gl_backend.hpp"
#include "dqanim/scene/image_size.hpp"
#include "dqanim/scene/scene_parser.hpp"

namespace dqanim::cli {

namespace fs = std::filesystem;

namespace {

/// The scene on standard input, its relative paths resolved against the current directory.
std::optional<SceneInput> loadStandardInputScene() {
  const char* name = "<stdin>";
  Result<std::string> text =
      readDescriptorBounded(STDIN_FILENO, scene::kMaxSceneFileBytes, name, "a scene file");
  if (!text) {
    std::cerr << "dqanim: " << text.error().message << "\n";
    return std::nullopt;
  }
  std::error_code ec;
  const fs::path here = fs::current_path(ec);
  auto loaded = scene::parseScene(*text, name, ec ? fs::path(".") : here, commandPolicy());
  if (!loaded) {
    std::cerr << "dqanim: " << loaded.error().message << "\n";
    return std::nullopt;
  }
  for (const std::string& warning : loaded->warnings) std::cerr << "dqanim: " << warning << "\n";
  SceneInput input;
  input.name = name;
  input.stem = "stdin";
  input.text = std::move(*text);
  input.scene = std::move(loaded->scene);
  return input;
}

}  // namespace

std::filesystem::path docsLocation() {
  std::error_code ec;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  const fs::path installed = (executable.parent_path() / DQANIM_DOC_DIR).lexically_normal();
  if (!executable.empty() && fs::exists(installed / "docs", ec)) return installed;
  return fs::path(DQANIM_SOURCE_DIR);
}

std::optional<SceneInput> loadSceneInput(const std::string& given) {
  if (given == kStandardInputScene) return loadStandardInputScene();
  fs::path path = given.empty() ? fs::path(kDefaultScene) : fs::path(given);
  std::error_code ec;
  if (given.empty() && !fs::exists(path, ec)) {
    // The scenes installed beside the binary (<prefix>/bin/../share/dqanim), then the source tree.
    const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
    const fs::path installed =
        (executable.parent_path() / DQANIM_DATA_DIR / kDefaultScene).lexically_normal();
    const fs::path in_source = fs::path(DQANIM_SOURCE_DIR) / kDefaultScene;
    if (!executable.empty() && fs::exists(installed, ec)) {
      path = installed;
    } else if (fs::exists(in_source, ec)) {
      path = in_source;
    }
  }
  auto loaded = scene::loadSceneFile(path, commandPolicy());
  if (!loaded) {
    std::cerr << "dqanim: " << loaded.error().message << "\n";
    return std::nullopt;
  }
  for (const std::string& warning : loaded->warnings) std::cerr << "dqanim: " << warning << "\n";
  SceneInput input;
  input.path = path;
  input.name = path.string();
  input.stem = path.stem().string();
  input.scene = std::move(loaded->scene);
  return input;
}

std::vector<scene::InputFile> sceneInputFiles(const SceneInput& input) {
  return scene::sceneInputFiles(input.scene, input.path);
}

bool outputFileUsable(const fs::path& file, const std::vector<scene::InputFile>& inputs) {
  if (auto usable = checkOutputFile(file); !usable) {
    std::cerr << "dqanim: " << usable.error().message << "\n";
    return false;
  }
  if (auto ok = scene::checkOutputIsNoInput("-o", file, inputs); !ok) {
    std::cerr << "dqanim: " << ok.error().message << "\n";
    return false;
  }
  return true;
}

std::optional<scene::FrameRange> selectFrames(const std::string& text, int frame_count) {
  if (text.empty()) return scene::FrameRange{0, frame_count - 1};
  auto parsed = parseFrameRange(text, frame_count);
  if (!parsed) {
    std::cerr << "dqanim: " << parsed.error().message << "\n";
    return std::nullopt;
  }
  return *parsed;
}

std::optional<scene::SceneMotion> buildSceneMotion(const SceneInput& input) {
  auto motion = scene::SceneMotion::build(input.scene);
  if (!motion) {
    std::cerr << "dqanim: " << input.name << ": " << motion.error().message << "\n";
    return std::nullopt;
  }
  return std::move(*motion);
}

bool applyOutputOptions(scene::Scene& scene, const std::string& size, int samples) {
  if (!applySizeOptions(scene, size, samples)) return false;
  if (size.empty() && samples <= 0) return true;  // the parser judged the scene's own output
  const scene::OutputSettings& out = scene.output;
  auto ok = scene::checkImagePixels(out.width, out.height, out.samples, commandPolicy());
  if (!ok) {
    std::string option = size.empty() ? "" : "--size " + size;
    if (samples > 0)
      option += (option.empty() ? "" : " ") + std::string("--samples ") + std::to_string(samples);
    std::cerr << "dqanim: " << option << ": " << ok.error().message << "\n";
    return false;
  }
  return true;
}

bool applySizeOptions(scene::Scene& scene, const std::string& size, int samples) {
  if (!size.empty()) {
    auto parsed = scene::parseImageSize(size);
    if (!parsed) {
      std::cerr << "dqanim: " << parsed.error().message << "\n";
      return false;
    }
    scene.output.width = parsed->width;
    scene.output.height = parsed->height;
  }
  if (samples > 0) scene.output.samples = samples;
  return true;
}

std::optional<renderer::GlBackend> glBackendOption(const std::string& gl) {
  if (gl.empty()) return renderer::GlBackend::kAuto;
  auto parsed = renderer::parseGlBackend(gl);
  if (!parsed) {
    std::cerr << "dqanim: --gl: " << parsed.error().message << "\n";
    return std::nullopt;
  }
  return *parsed;
}

int reportSceneError(const SceneInput& input, const Error& error) {
  if (error.kind == ErrorKind::kBadInput) {
    std::cerr << "dqanim: " << input.name << ": " << error.message << "\n";
    return kExitBadInput;
  }
  std::cerr << "dqanim: " << error.message << "\n";
  return kExitFailure;
}

std::optional<preview::SceneRenderer> openSceneRenderer(SceneInput& input, const std::string& gl) {
  const std::optional<renderer::GlBackend> backend = glBackendOption(gl);
  if (!backend) return std::nullopt;
  preview::SceneRendererOptions options;
  options.backend = *backend;
  options.mesh_import = isolatedMeshImport();
  options.policy = commandPolicy();
  auto renderer = preview::SceneRenderer::open(std::move(input.scene), options, input.source());
  if (!renderer) {
    std::cerr << "dqanim: " << renderer.error().message << "\n";
    return std::nullopt;
  }
  return std::move(*renderer);
}

int reportRendererError(const Error& error) {
  std::cerr << "dqanim: " << error.message << "\n";
  return error.kind == ErrorKind::kBadInput ? kExitBadInput : kExitFailure;
}

namespace {
volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

extern "C" void onInterrupt(int sig) {
  g_signal = sig;
  // The next signal of this kind ends the process (SA_RESETHAND).
}
}  // namespace

InterruptGuard::InterruptGuard() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

int InterruptGuard::signal() { return static_cast<int>(g_signal); }

const char* signalName(int sig) { return sig == SIGINT ? "SIGINT" : "SIGTERM"; }

int reportInterrupted(const std::string& what, const std::string& command) {
  std::cerr << "dqanim" << (command.empty() ? "" : " " + command) << ": interrupted by "
            << signalName(InterruptGuard::signal()) << "; " << what << "\n";
  return kExitFailure;
}

Progress::Progress(int total, bool enabled)
    : total_(total),
      active_(enabled && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_ - std::chrono::seconds(1)) {}

void Progress::update(int done) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const int width = 30;
  const int filled = total_ > 0 ? width * done / total_ : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(static_cast<std::size_t>(width), '.');
  char eta[32] = "--:--";
  if (rate > 0) {
    const int remaining = static_cast<int>((total_ - done) / rate + 0.5);
    std::snprintf(eta, sizeof eta, "%d:%02d", remaining / 60, remaining % 60);
  }
  std::fprintf(stderr, "\r[%s] %d/%d frames  %.1f frames/s  ETA %s ", bar.c_str(), done, total_,
               rate, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!active_) return;
  std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

long long peakRssBytes() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

std::string formatSeconds(double seconds, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << seconds << " s";
  return out.str();
}

}  // namespace dqanim::cli
