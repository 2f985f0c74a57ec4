// A glTF accessor checked against its buffer view and buffer (gltf_accessor_view.hpp).
#include "gltf_accessor_view.hpp"

#include <cstdint>
#include <vector>

namespace dqanim::scene::detail {

std::string gltfAccessorName(const std::string& what, int index) {
  return what + " (accessor " + std::to_string(index) + ")";
}

Result<GltfAccessorView> gltfAccessorView(const tinygltf::Model& model, int index,
                                          const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    return Error{what + ": accessor " + std::to_string(index) + " does not exist"};
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  const std::string name = gltfAccessorName(what, index);
  if (a.sparse.isSparse) return Error{name + ": sparse accessors are not supported"};
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size()) {
    return Error{name + ": has no buffer view"};
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  const std::string view_name = "buffer view " + std::to_string(a.bufferView);
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    return Error{name + ": its buffer view names no buffer"};
  }
  const std::vector<unsigned char>& data =
      model.buffers[static_cast<std::size_t>(view.buffer)].data;
  // The view inside the buffer: byteOffset + byteLength ≤ size, without overflow.
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    return Error{name + ": its " + view_name + " (byteOffset " + std::to_string(view.byteOffset) +
                 ", byteLength " + std::to_string(view.byteLength) + ") reaches beyond buffer " +
                 std::to_string(view.buffer) + " (" + std::to_string(data.size()) + " bytes)"};
  }
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (components <= 0) return Error{name + ": unknown type " + std::to_string(a.type)};
  const int component_size =
      tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  if (component_size <= 0) {
    return Error{name + ": unknown component type " + std::to_string(a.componentType)};
  }
  GltfAccessorView out;
  out.count = a.count;
  out.component_size = static_cast<std::size_t>(component_size);
  out.element_size = out.component_size * static_cast<std::size_t>(components);
  out.stride = view.byteStride > 0 ? view.byteStride : out.element_size;
  out.type = a.type;
  out.component_type = a.componentType;
  out.normalized = a.normalized;
  if (out.stride < out.element_size) {
    return Error{name + ": its " + view_name + "'s byteStride " + std::to_string(out.stride) +
                 " is smaller than an element (" + std::to_string(out.element_size) + " bytes)"};
  }
  if (a.byteOffset > view.byteLength) {
    return Error{name + ": its byteOffset " + std::to_string(a.byteOffset) + " is beyond its " +
                 view_name + " (" + std::to_string(view.byteLength) + " bytes)"};
  }
  // The last element ends inside the view: (count − 1) · stride + element_size ≤ room, tested as
  // count − 1 ≤ (room − element_size) / stride so that no product can overflow.
  const std::size_t room = view.byteLength - a.byteOffset;
  if (a.count > 0 &&
      (out.element_size > room || a.count - 1 > (room - out.element_size) / out.stride)) {
    return Error{name + ": its " + std::to_string(a.count) + " elements (" +
                 std::to_string(out.element_size) + " bytes each, " + std::to_string(out.stride) +
                 " apart, from byteOffset " + std::to_string(a.byteOffset) + ") reach beyond its " +
                 view_name + " (" + std::to_string(view.byteLength) + " bytes)"};
  }
  out.data = data.data() + view.byteOffset + a.byteOffset;
  return out;
}

}  // namespace dqanim::scene::detail
