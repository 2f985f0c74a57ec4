// dqanim.RenderCheck and dqanim._core._check_render: whether a folder holds a whole render
// (preview/render_check.hpp), what `dqanim verify` reports. python/dqanim/_verify.py is the
// Python entry, dqanim.verify(); with a scene it calls _Scene.verify (bind_scene.cpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>

#include "bindings.hpp"
#include "dqanim/preview/render_check.hpp"
#include "errors.hpp"

namespace dqanim::python {
namespace {

namespace fs = std::filesystem;
using preview::RenderCheck;

py::dict identityDict(const preview::RenderIdentity& id) {
  py::dict d;
  d["dqanim_version"] = id.dqanim_version;
  d["scene"] = id.scene;
  d["size"] = py::make_tuple(id.width, id.height);
  d["samples"] = id.samples;
  d["frames"] = id.frames;
  d["png"] = id.png;
  d["antialiasing"] = id.antialiasing;
  return d;
}

/// "complete, all 40 frames" / "incomplete, 15 of 120 frames need rendering": the first line of
/// `dqanim verify`'s report, for repr().
std::string summary(const RenderCheck& check) {
  if (check.complete()) return "complete, all " + std::to_string(check.frames) + " frames";
  const std::size_t bad = check.toRedo().size();
  return "incomplete, " + std::to_string(bad) + " of " + std::to_string(check.frames) + " frames " +
         (bad == 1 ? "needs" : "need") + " rendering (" + preview::frameRangesText(check.toRedo()) +
         ")";
}

RenderCheck checkRender(const fs::path& directory) {
  py::gil_scoped_release release;
  return unwrap(preview::checkRender(directory));
}

}  // namespace

void bindRenderCheck(py::module_& m) {
  py::class_<RenderCheck>(m, "RenderCheck",
                          "What dqanim.verify() found: every frame of the render the folder's "
                          "manifest names, each judged by its recorded SHA-256 (or, without a "
                          "record, by decoding it). Frame lists are increasing frame numbers.")
      .def_property_readonly("complete", &RenderCheck::complete,
                             "no frame missing, damaged or foreign")
      .def_readonly("frames", &RenderCheck::frames, "the render's frame count")
      .def_readonly("missing", &RenderCheck::missing, "frames with no file")
      .def_readonly("damaged", &RenderCheck::damaged,
                    "frames whose bytes are other than recorded (or drawn again), or not a "
                    "complete PNG")
      .def_readonly("foreign", &RenderCheck::foreign,
                    "frames of another render (another scene or options)")
      .def_readonly("recorded", &RenderCheck::recorded,
                    "good frames checked by their recorded SHA-256")
      .def_readonly("unrecorded", &RenderCheck::unrecorded,
                    "good frames with no record (a render killed before its end), checked by "
                    "decoding")
      .def_readonly("sampled", &RenderCheck::sampled, "frames drawn again and compared (sample)")
      .def_readonly("difference", &RenderCheck::difference,
                    "how the expected render differs from the manifest's (then every frame there "
                    "is foreign); empty when they are the same or none was expected")
      .def_property_readonly(
          "identity", [](const RenderCheck& c) { return identityDict(c.identity); },
          "the manifest's render: dqanim_version, scene (fingerprint), size, samples, frames, "
          "png, antialiasing")
      .def_property_readonly("to_redo", &RenderCheck::toRedo,
                             "missing, damaged and foreign together, increasing")
      .def_property_readonly(
          "redo_frames", [](const RenderCheck& c) { return preview::frameRangesText(c.toRedo()); },
          "to_redo as --frames-style ranges: \"5:9, 20, 30:31\"")
      .def("__repr__",
           [](const RenderCheck& c) { return "<dqanim.RenderCheck: " + summary(c) + ">"; });
  m.def("_check_render", &checkRender, py::arg("directory"),
        "preview::checkRender(): the folder against its own manifest.");
}

}  // namespace dqanim::python
