#pragma once
// A glTF accessor's elements checked against its buffer view and its buffer (glTF 2.0 §3.6.2,
// "Accessors" and "Data alignment"), once, for every reader of accessors in the scene library
// (gltf_reader.cpp: key times, values and vertex attributes; gltf_mesh_reader.cpp: indices).
// The view says where the bytes are; what they mean (float or normalized, SCALAR or VEC3) is the
// reader's to check. Private to the scene library.
#include <tiny_gltf.h>

#include <cstddef>
#include <string>

#include "dqanim/common/result.hpp"

namespace dqanim::scene::detail {

/// The elements of one accessor, all inside its buffer view and its buffer: element i
/// (i < count) is the element_size bytes at element(i); its components follow each other,
/// component_size bytes each, little-endian as glTF stores them (read with memcpy: nothing here
/// is aligned).
struct GltfAccessorView {
  const unsigned char* data = nullptr;  ///< element 0 (in the buffer, past both byte offsets)
  std::size_t count = 0;                ///< elements
  std::size_t component_size = 0;       ///< bytes of one component (1, 2, 4 or 8)
  std::size_t element_size = 0;         ///< bytes of one element: components × component_size
  std::size_t stride = 0;               ///< bytes from one element to the next, ≥ element_size
  int type = 0;                         ///< TINYGLTF_TYPE_SCALAR, …_VEC3, …
  int component_type = 0;               ///< TINYGLTF_COMPONENT_TYPE_FLOAT, …
  bool normalized = false;              ///< the accessor's `normalized` flag

  /// The first byte of element i; precondition: i < count.
  const unsigned char* element(std::size_t i) const { return data + i * stride; }
};

/// "WHAT (accessor 7)": how the view's errors, and the readers' own about the same accessor,
/// name it.
std::string gltfAccessorName(const std::string& what, int index);

/// Accessor `index` of `model` as a bounded view. Checked, in this order: the accessor exists,
/// is not sparse, has a buffer view, which names a buffer and lies inside it; its type and
/// component type are glTF's; the view's byteStride (0: tightly packed, the element size) is not
/// smaller than an element; the accessor's byteOffset is inside the view and its last element
/// ends inside it: (count − 1) · stride + element_size ≤ byteLength − byteOffset, computed
/// without overflow, so that no count, however large, wraps around to a small size. A count of
/// 0 is an empty view. Errors start with `what`: "WHAT: accessor 7 does not exist", otherwise
/// "WHAT (accessor 7): …" naming what is out of bounds (sparse accessors: "sparse accessors are
/// not supported").
Result<GltfAccessorView> gltfAccessorView(const tinygltf::Model& model, int index,
                                          const std::string& what);

}  // namespace dqanim::scene::detail
