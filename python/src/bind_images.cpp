// Images: PNG in and out, and dqanim.diff (the comparison of `dqanim diff --json`).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "dqanim/image/bound_options.hpp"
#include "dqanim/image/image_compare.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/preview/comparison_json.hpp"
#include "errors.hpp"
#include "image_arrays.hpp"
#include "session_policy.hpp"

namespace dqanim::python {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// One side of a comparison: a PNG file, a folder of them, or an image in memory.
struct DiffSide {
  std::string name;  ///< the path as given, or "<array>"
  std::optional<image::Image> image;
};

DiffSide diffSide(py::handle value, const char* role) {
  if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__")) {
    return {py::str(py::module_::import("os").attr("fspath")(value)), std::nullopt};
  }
  return {"<array>", arrayImage(value, role)};
}

/// Both images of a file comparison (the policy's limits checked before decoding).
std::pair<image::Image, image::Image> loadPair(DiffSide expected, DiffSide actual,
                                               image::DiffImageRequest request) {
  const policy::Policy& limits = sessionPolicy();
  auto load = [&](DiffSide& side) -> std::optional<image::PngFile> {
    if (side.image) return std::nullopt;
    return unwrapInput(image::openPng(side.name, limits));
  };
  std::optional<image::PngFile> expected_file = load(expected);
  std::optional<image::PngFile> actual_file = load(actual);
  if (expected_file && actual_file) {
    unwrapInput(image::checkComparisonMemory(*expected_file, *actual_file, request, limits));
  }
  image::Image e = expected.image ? std::move(*expected.image)
                                  : unwrapInput(image::decodePng(*expected_file, limits));
  image::Image a =
      actual.image ? std::move(*actual.image) : unwrapInput(image::decodePng(*actual_file, limits));
  return {std::move(e), std::move(a)};
}

json diffFiles(DiffSide expected, DiffSide actual, const image::CompareOptions& options,
               const std::optional<fs::path>& diff_output, json document) {
  document["mode"] = "file";
  const std::string name = actual.name;
  const std::string expected_name = expected.name;
  const image::DiffImageRequest request =
      diff_output ? image::DiffImageRequest::kMake : image::DiffImageRequest::kNone;
  auto [e, a] = loadPair(std::move(expected), std::move(actual), request);
  image::ImageComparison comparison;
  {
    py::gil_scoped_release release;
    comparison = image::compareImages(e, a, options, request);
  }
  std::optional<fs::path> written;
  if (diff_output && !comparison.passed() && comparison.diff_image) {
    unwrap(image::writePng(*diff_output, *comparison.diff_image));
    written = diff_output;
  }
  document["images"].push_back(
      preview::comparisonJson(name, expected_name, name, comparison, options, written));
  for (const std::string& failure : comparison.failures) {
    document["failures"].push_back(name + ": " + failure);
  }
  document["result"] = comparison.passed() ? "pass" : "different";
  document["exit_code"] = comparison.passed() ? 0 : 1;
  return document;
}

json diffDirectories(const std::string& expected, const std::string& actual,
                     const image::CompareOptions& options,
                     const std::optional<fs::path>& diff_output, json document) {
  document["mode"] = "directory";
  image::DirectoryComparison result;
  {
    py::gil_scoped_release release;
    result = unwrapInput(
        image::compareDirectories(expected, actual, options, diff_output, sessionPolicy()));
  }
  for (const image::FrameComparison& frame : result.frames) {
    document["images"].push_back(preview::comparisonJson(frame.name, frame.expected_path,
                                                         frame.actual_path, frame.comparison,
                                                         options, frame.diff_path));
    for (const std::string& failure : frame.comparison.failures) {
      document["failures"].push_back(frame.name + ": " + failure);
    }
  }
  for (const std::string& name : result.missing) {
    document["missing"].push_back(name);
    document["failures"].push_back(name + ": missing: in " + expected + " but not in " + actual);
  }
  for (const std::string& name : result.extra) {
    document["extra"].push_back(name);
    document["failures"].push_back(name + ": extra: in " + actual + " but not in " + expected);
  }
  document["result"] = result.passed() ? "pass" : "different";
  document["exit_code"] = result.passed() ? 0 : 1;
  return document;
}

/// The document of `dqanim diff --json` (without --report), keys in the command's order.
std::string diffJson(py::handle expected_in, py::handle actual_in,
                     const image::BoundArguments& bounds, std::optional<fs::path> diff_output) {
  const image::CompareOptions options = unwrapInput(image::compareOptions(bounds));
  DiffSide expected = diffSide(expected_in, "expected");
  DiffSide actual = diffSide(actual_in, "actual");
  json document = preview::diffDocument(expected.name, actual.name, options);
  std::error_code ec;
  const bool expected_dir = !expected.image && fs::is_directory(expected.name, ec);
  const bool actual_dir = !actual.image && fs::is_directory(actual.name, ec);
  for (const DiffSide* side : {&expected, &actual}) {
    if (!side->image && !fs::exists(side->name, ec)) {
      throw BadInput(side->name + ": no such file or directory");
    }
  }
  if (expected_dir != actual_dir) {
    throw BadInput(
        "expected and actual must both be PNG files (or images) or both be "
        "directories, but " +
        (expected_dir ? expected.name : actual.name) + " is a directory and " +
        (expected_dir ? actual.name : expected.name) + " is not");
  }
  if (diff_output) {
    for (const DiffSide* side : {&expected, &actual}) {
      if (side->image) continue;
      std::error_code same_ec;
      const bool clash = fs::equivalent(*diff_output, side->name, same_ec) ||
                         (expected_dir && fs::weakly_canonical(*diff_output, same_ec) ==
                                              fs::weakly_canonical(side->name, same_ec));
      if (clash) {
        throw BadInput("diff=" + diff_output->string() + ": is " + side->name +
                       "; an output never replaces an input");
      }
    }
  }
  json result =
      expected_dir
          ? diffDirectories(expected.name, actual.name, options, diff_output, document)
          : diffFiles(std::move(expected), std::move(actual), options, diff_output, document);
  return result.dump();
}

}  // namespace

void bindImages(py::module_& m) {
  py::class_<image::BoundArguments>(m, "_Bounds")
      .def(py::init<>())
      .def_readwrite("max_delta", &image::BoundArguments::max_delta)
      .def_readwrite("mean_delta", &image::BoundArguments::mean_delta)
      .def_readwrite("max_pixels", &image::BoundArguments::max_pixels)
      .def_readwrite("threshold", &image::BoundArguments::threshold)
      .def_readwrite("ignore_aa", &image::BoundArguments::ignore_aa)
      .def_readwrite("metric", &image::BoundArguments::metric)
      .def_readwrite("min_ssim", &image::BoundArguments::min_ssim);
  m.def("_diff_json", &diffJson, py::arg("expected"), py::arg("actual"), py::arg("bounds"),
        py::arg("diff"));
  m.def(
      "_encode_png",
      [](py::handle array) {
        const image::Image picture = arrayImage(array, "image");
        std::vector<std::uint8_t> bytes = unwrap(image::encodePng(picture));
        return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      },
      py::arg("image"));
  m.def(
      "_write_png",
      [](py::handle array, const fs::path& path) {
        const image::Image picture = arrayImage(array, "image");
        py::gil_scoped_release release;
        unwrap(image::writePng(path, picture));
      },
      py::arg("image"), py::arg("path"));
  m.def(
      "_read_png",
      [](const fs::path& path) {
        image::Image picture;
        {
          const policy::Policy& limits = sessionPolicy();
          py::gil_scoped_release release;
          picture = unwrapInput(image::readPng(path, limits));
        }
        return imageArray(std::move(picture));
      },
      py::arg("path"));
}

}  // namespace dqanim::python
