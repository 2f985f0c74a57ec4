// dqanim._Scene: a preview::SceneRenderer (the front door) for Python; python/dqanim/_scene.py
// wraps it as dqanim.Scene (sizes, progress bar, images that show themselves).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <climits>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "dqanim/preview/render_check.hpp"
#include "dqanim/preview/scene_renderer.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "errors.hpp"
#include "image_arrays.hpp"
#include "session_policy.hpp"

namespace dqanim::python {
namespace {

namespace fs = std::filesystem;
using preview::SceneRenderer;

/// How a scene is opened from Python: the size and samples (0: the scene's), and the program
/// that imports mesh files in a child process (the installed `dqanim`, as the command line
/// does; empty: in this process).
struct OpenOptions {
  int width = 0;
  int height = 0;
  int samples = 0;
  fs::path mesh_helper;
};

SceneRenderer::Options rendererOptions(const OpenOptions& open) {
  SceneRenderer::Options options;
  options.width = open.width;
  options.height = open.height;
  options.samples = open.samples;
  options.policy = sessionPolicy();
  if (!open.mesh_helper.empty()) {
    options.mesh_import.helper_executable = open.mesh_helper;
    options.mesh_import.helper_args = {"__import-mesh"};
  }
  return options;
}

/// The Python side of one SceneRenderer. Drawing calls release the GIL; the renderer's own lock
/// makes two Python threads take turns on it.
class PyScene {
 public:
  explicit PyScene(SceneRenderer renderer) : renderer_(std::move(renderer)) {}

  static PyScene openPath(const fs::path& path, const OpenOptions& open) {
    SceneRenderer::Options options = rendererOptions(open);
    py::gil_scoped_release release;
    return PyScene(unwrapInput(SceneRenderer::open(path, std::move(options))));
  }
  static PyScene openJson(const std::string& text, const fs::path& base_dir,
                          const std::string& name, const OpenOptions& open) {
    SceneRenderer::Options options = rendererOptions(open);
    py::gil_scoped_release release;
    return PyScene(unwrapInput(SceneRenderer::openJson(text, base_dir, name, std::move(options))));
  }

  std::vector<std::string> bodyNames() const {
    std::vector<std::string> names;
    for (const scene::BodySpec& body : renderer_.scene().bodies) names.push_back(body.name);
    return names;
  }
  int frameCount() const { return renderer_.frameCount(); }
  py::tuple size() const {
    return py::make_tuple(renderer_.scene().output.width, renderer_.scene().output.height);
  }
  int samples() const { return renderer_.scene().output.samples; }
  py::tuple timeRange() const {
    return py::make_tuple(renderer_.scene().time.start, renderer_.scene().time.end);
  }
  const std::string& name() const { return renderer_.source().name; }
  const std::vector<std::string>& warnings() const { return renderer_.warnings(); }
  std::vector<fs::path> inputFiles() const {
    std::vector<fs::path> paths;
    for (const scene::InputFile& file : renderer_.inputFiles()) paths.push_back(file.path);
    return paths;
  }

  DoubleArray times() const {
    const std::vector<double> t = renderer_.times();
    DoubleArray out(static_cast<py::ssize_t>(t.size()));
    std::copy(t.begin(), t.end(), out.mutable_data());
    return out;
  }

  /// (F, B, 8): at the given frames, or times, or every frame.
  DoubleArray poses(py::object frames, py::object times) const {
    if (!frames.is_none() && !times.is_none()) {
      throw BadInput("poses(): give frames or times, not both");
    }
    const std::size_t bodies = renderer_.scene().bodies.size();
    std::vector<std::vector<DualQuaterniond>> rows;
    if (!times.is_none()) {
      const Values t = asValues(times, "times");
      for (std::size_t i = 0; i < t.count; ++i) {
        if (!std::isfinite(t.data[i])) {
          throw BadInput("times[" + std::to_string(i) + "]: not a finite time");
        }
        rows.push_back(renderer_.poses(t.data[i]));
      }
    } else {
      for (int frame : frameList(frames)) rows.push_back(renderer_.poses(frame));
    }
    DoubleArray out(
        {static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(bodies), py::ssize_t{8}});
    double* data = out.mutable_data();
    for (std::size_t f = 0; f < rows.size(); ++f) {
      for (std::size_t b = 0; b < bodies; ++b) storePose(data, f * bodies + b, rows[f][b]);
    }
    return out;
  }

  py::array frame(py::handle i) {
    const int frame_number = checkedFrame(frameNumber(i));
    image::Image picture;
    {
      py::gil_scoped_release release;
      picture = unwrap(renderer_.frame(frame_number));
    }
    return imageArray(std::move(picture));
  }

  void writeFrame(py::handle i, const fs::path& path) {
    const int frame = checkedFrame(frameNumber(i));
    py::gil_scoped_release release;
    unwrap(renderer_.writeFrame(frame, path));
  }

  py::dict renderFrames(const fs::path& directory, std::optional<std::pair<int, int>> range,
                        bool resume, bool force, py::object progress);

  py::array strobe(int count) {
    if (count < 1) throw BadInput("strobe(): n must be at least 1, got " + std::to_string(count));
    image::Image picture;
    {
      py::gil_scoped_release release;
      picture = unwrap(renderer_.strobe(count));
    }
    return imageArray(std::move(picture));
  }

  py::array sheet(int columns, int rows, int tile_width, int tile_height) {
    image::Image picture;
    {
      py::gil_scoped_release release;
      picture = unwrap(renderer_.sheet(columns, rows, tile_width, tile_height));
    }
    return imageArray(std::move(picture));
  }

  void exportGltf(const fs::path& path) {
    py::gil_scoped_release release;
    unwrap(renderer_.exportGltf(path));
  }

  /// preview::checkRenderOf(): `directory` against this scene's render with `png` ("fast" or
  /// "small"), `sample` frames drawn again.
  preview::RenderCheck verify(const fs::path& directory, const std::string& png, int sample) {
    if (png != "fast" && png != "small") {
      throw BadInput("png: expected \"fast\" or \"small\", got \"" + png + "\"");
    }
    if (sample < 0) throw BadInput("sample: expected 0 or more, got " + std::to_string(sample));
    py::gil_scoped_release release;
    return unwrap(preview::checkRenderOf(
        renderer_, directory,
        png == "small" ? image::PngCompressor::kZlib : image::PngCompressor::kRuns, sample));
  }

 private:
  /// A frame number given by Python: anything with __index__ (int, numpy integers), else a
  /// dqanim.Error; any size (checkedFrame() judges the range).
  static long long frameNumber(py::handle value) {
    if (!py::hasattr(value, "__index__")) {
      throw BadInput("frames: expected frame numbers, got " +
                     std::string(py::str(value.get_type().attr("__name__"))));
    }
    PyObject* number = PyNumber_Index(value.ptr());
    if (number == nullptr) throw py::error_already_set();
    const py::int_ index = py::reinterpret_steal<py::int_>(number);
    int overflow = 0;
    const long long n = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
    return overflow != 0 ? (overflow > 0 ? LLONG_MAX : LLONG_MIN) : n;
  }

  int checkedFrame(long long i) const {
    const int n = renderer_.frameCount();
    if (i < 0 || i >= n) {
      throw BadInput(renderer_.source().name + ": frame " + std::to_string(i) +
                     " does not exist (the scene has frames 0 to " + std::to_string(n - 1) + ")");
    }
    return i;
  }

  std::vector<int> frameList(py::object frames) const {
    std::vector<int> list;
    if (frames.is_none()) {
      for (int i = 0; i < renderer_.frameCount(); ++i) list.push_back(i);
      return list;
    }
    if (py::hasattr(frames, "__index__")) return {checkedFrame(frameNumber(frames))};
    for (py::handle f : frames) list.push_back(checkedFrame(frameNumber(f)));
    return list;
  }

  SceneRenderer renderer_;
};

py::dict statsDict(const preview::RenderJobStats& s) {
  py::dict d;
  d["rendered"] = s.rendered;
  d["kept"] = s.kept;
  d["written"] = s.written;
  d["stopped"] = s.stopped;
  d["wall_s"] = s.wall_s;
  d["draw_s"] = s.draw_s;
  d["encode_s"] = s.encode_s;
  d["write_s"] = s.write_s;
  d["bytes"] = s.bytes;
  d["renderers"] = s.renderers;
  d["samples"] = s.samples;
  d["gl"] = s.gl_description;
  return d;
}

py::dict PyScene::renderFrames(const fs::path& directory, std::optional<std::pair<int, int>> range,
                               bool resume, bool force, py::object progress) {
  if (resume && force) throw BadInput("render_frames(): resume and force exclude each other");
  preview::FrameFilesOptions files;
  files.directory = directory;
  if (range)
    files.frames = scene::FrameRange{checkedFrame(range->first), checkedFrame(range->second)};
  if (range && range->first > range->second) {
    throw BadInput("frames: the first frame " + std::to_string(range->first) +
                   " is after the last " + std::to_string(range->second));
  }
  files.existing = resume  ? preview::ExistingFramePolicy::kResume
                   : force ? preview::ExistingFramePolicy::kOverwrite
                           : preview::ExistingFramePolicy::kRefuse;
  // The callbacks run on the job's threads: each takes the GIL for its moment in Python. An
  // exception there (KeyboardInterrupt from the progress bar, say) stops the run and is raised
  // after it; so is a signal (Ctrl-C) seen between frames.
  std::optional<py::error_already_set> raised;
  std::mutex raised_mutex;
  preview::RenderJobCallbacks callbacks;
  callbacks.progress = [&](int done, int total) {
    if (progress.is_none()) return;
    py::gil_scoped_acquire acquire;
    try {
      progress(done, total);
    } catch (py::error_already_set& e) {
      std::lock_guard lock(raised_mutex);
      if (!raised) raised.emplace(std::move(e));
    }
  };
  callbacks.stop = [&] {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) {
      std::lock_guard lock(raised_mutex);
      if (!raised) raised.emplace();
    }
    std::lock_guard lock(raised_mutex);
    return raised.has_value();
  };
  Result<preview::RenderJobStats> stats = preview::RenderJobStats{};
  {
    py::gil_scoped_release release;
    stats = renderer_.render(files, callbacks);
  }
  if (raised) throw std::move(*raised);
  return statsDict(unwrap(std::move(stats)));
}

}  // namespace

void bindScene(py::module_& m) {
  py::class_<OpenOptions>(m, "_OpenOptions")
      .def(py::init<>())
      .def_readwrite("width", &OpenOptions::width)
      .def_readwrite("height", &OpenOptions::height)
      .def_readwrite("samples", &OpenOptions::samples)
      .def_readwrite("mesh_helper", &OpenOptions::mesh_helper);
  py::class_<PyScene>(m, "_Scene")
      .def_static("open_path", &PyScene::openPath, py::arg("path"), py::arg("options"))
      .def_static("open_json", &PyScene::openJson, py::arg("text"), py::arg("base_dir"),
                  py::arg("name"), py::arg("options"))
      .def_property_readonly("body_names", &PyScene::bodyNames)
      .def_property_readonly("frame_count", &PyScene::frameCount)
      .def_property_readonly("size", &PyScene::size)
      .def_property_readonly("samples", &PyScene::samples)
      .def_property_readonly("time_range", &PyScene::timeRange)
      .def_property_readonly("name", &PyScene::name)
      .def_property_readonly("warnings", &PyScene::warnings)
      .def_property_readonly("input_files", &PyScene::inputFiles)
      .def("times", &PyScene::times)
      .def("poses", &PyScene::poses, py::arg("frames") = py::none(), py::arg("times") = py::none())
      .def("frame", &PyScene::frame, py::arg("frame"))
      .def("write_frame", &PyScene::writeFrame, py::arg("frame"), py::arg("path"))
      .def("render_frames", &PyScene::renderFrames, py::arg("directory"), py::arg("frames"),
           py::arg("resume"), py::arg("force"), py::arg("progress"))
      .def("strobe", &PyScene::strobe, py::arg("n"))
      .def("sheet", &PyScene::sheet, py::arg("columns"), py::arg("rows"), py::arg("tile_width"),
           py::arg("tile_height"))
      .def("export_gltf", &PyScene::exportGltf, py::arg("path"))
      .def("verify", &PyScene::verify, py::arg("directory"), py::arg("png"), py::arg("sample"));
}

}  // namespace dqanim::python
