// dqanim images ↔ numpy (see image_arrays.hpp).
#include "image_arrays.hpp"

#include <cstring>
#include <memory>

#include "arrays.hpp"
#include "errors.hpp"

namespace dqanim::python {

namespace py = pybind11;

py::array imageArray(image::Image image) {
  auto owner = std::make_unique<image::Image>(std::move(image));
  image::Image* held = owner.get();
  py::capsule free_when_done(owner.release(),
                             [](void* p) { delete static_cast<image::Image*>(p); });
  const py::ssize_t c = held->channels;
  return py::array_t<std::uint8_t>(
      {static_cast<py::ssize_t>(held->height), static_cast<py::ssize_t>(held->width), c},
      held->pixels.data(), free_when_done);
}

image::Image arrayImage(py::handle value, const std::string& name) {
  py::array any = py::module_::import("numpy").attr("asarray")(value);
  const py::ssize_t ndim = any.ndim();
  const py::ssize_t channels = ndim == 3 ? any.shape(2) : 1;
  if (!(ndim == 2 || (ndim == 3 && (channels == 1 || channels == 3 || channels == 4)))) {
    throw BadInput(name + ": expected an image of shape (H, W), (H, W, 3) or (H, W, 4), got " +
                   shapeText(any));
  }
  if (!py::isinstance<py::array_t<std::uint8_t>>(any) || any.dtype().kind() != 'u' ||
      any.itemsize() != 1) {
    throw BadInput(name + ": expected 8-bit values (dtype uint8), got dtype " +
                   std::string(py::str(any.dtype())));
  }
  auto pixels = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(any);
  image::Image image(static_cast<int>(any.shape(1)), static_cast<int>(any.shape(0)),
                     static_cast<int>(channels));
  std::memcpy(image.pixels.data(), pixels.data(), image.pixels.size());
  return image;
}

}  // namespace dqanim::python
