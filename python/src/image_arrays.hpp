#pragma once
/// \file
/// dqanim images ↔ numpy: an image::Image becomes an (H, W, C) uint8 array that owns its pixels
/// (no copy), and an (H, W, 3|4) or (H, W) uint8 array becomes an image::Image.

#include <pybind11/numpy.h>

#include <string>

#include "dqanim/image/image.hpp"

namespace dqanim::python {

/// The image as an (H, W, C) uint8 array (C = channels; 1-channel images (H, W, 1)), owning it.
pybind11::array imageArray(image::Image image);
/// An (H, W), (H, W, 1), (H, W, 3) or (H, W, 4) array of 8-bit values as an Image; a
/// dqanim.Error naming `name` for another shape or for values outside 0–255.
image::Image arrayImage(pybind11::handle array, const std::string& name);

}  // namespace dqanim::python
