// The bounded view of a glTF accessor (scene/src/gltf_accessor_view.hpp), on models built here
// field by field (tinygltf parses nothing): a good accessor whose last element ends exactly at
// the end of its view, one element more, the buffer view beyond its buffer, a byteOffset beyond
// the view, a byteStride smaller than an element, a count whose byte size wraps around in size_t
// arithmetic, an empty accessor, and the accessors that name nothing.
#include "gltf_accessor_view.hpp"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace dqanim::scene::detail {
namespace {

/// One buffer of 64 bytes holding the floats 0, 1, 2, … (float i at byte 4 i); buffer view 0:
/// bytes 8 … 55 (byteLength 48) with a byteStride of 16; accessor 0: VEC3 floats from the view's
/// byte 4, 3 elements. Its last element ends at (3 − 1) · 16 + 12 = 44 = 48 − 4: exactly at the
/// end of the view.
tinygltf::Model modelWithOneAccessor() {
  tinygltf::Model model;
  tinygltf::Buffer buffer;
  for (int i = 0; i < 16; ++i) {
    const float f = static_cast<float>(i);
    unsigned char bytes[4];
    std::memcpy(bytes, &f, sizeof f);
    buffer.data.insert(buffer.data.end(), bytes, bytes + 4);
  }
  model.buffers.push_back(buffer);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = 8;
  view.byteLength = 48;
  view.byteStride = 16;
  model.bufferViews.push_back(view);
  tinygltf::Accessor accessor;
  accessor.bufferView = 0;
  accessor.byteOffset = 4;
  accessor.count = 3;
  accessor.type = TINYGLTF_TYPE_VEC3;
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.normalized = false;
  model.accessors.push_back(accessor);
  return model;
}

float floatAt(const unsigned char* p) {
  float f;
  std::memcpy(&f, p, sizeof f);
  return f;
}

/// The view's error message, or a note that there was none.
std::string errorOf(const tinygltf::Model& model, int index) {
  const auto view = gltfAccessorView(model, index, "the values");
  return view ? std::string("(no error)") : view.error().message;
}

TEST(GltfAccessorView, AGoodAccessorEndingExactlyAtItsViewsEndIsViewedWhole) {
  const tinygltf::Model model = modelWithOneAccessor();
  const auto view = gltfAccessorView(model, 0, "the values");
  ASSERT_TRUE(view.ok()) << view.error().message;
  EXPECT_EQ(view->data, model.buffers[0].data.data() + 8 + 4);
  EXPECT_EQ(view->count, 3u);
  EXPECT_EQ(view->component_size, 4u);
  EXPECT_EQ(view->element_size, 12u);
  EXPECT_EQ(view->stride, 16u);
  EXPECT_EQ(view->type, TINYGLTF_TYPE_VEC3);
  EXPECT_EQ(view->component_type, TINYGLTF_COMPONENT_TYPE_FLOAT);
  EXPECT_FALSE(view->normalized);
  // Element i starts at buffer byte 12 + 16 i: the float 3 + 4 i, then the next two.
  for (std::size_t i = 0; i < view->count; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(floatAt(view->element(i) + 4 * c), static_cast<float>(3 + 4 * i + c))
          << "element " << i << ", component " << c;
    }
  }
}

TEST(GltfAccessorView, WithoutAByteStrideElementsAreTightlyPackedAndNormalizedIsKept) {
  tinygltf::Model model = modelWithOneAccessor();
  model.bufferViews[0].byteStride = 0;
  model.accessors[0].componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  model.accessors[0].normalized = true;
  model.accessors[0].count = 7;  // 7 · 6 = 42 ≤ 44 bytes
  const auto view = gltfAccessorView(model, 0, "the values");
  ASSERT_TRUE(view.ok()) << view.error().message;
  EXPECT_EQ(view->element_size, 6u);
  EXPECT_EQ(view->stride, 6u);
  EXPECT_TRUE(view->normalized);
  EXPECT_EQ(view->element(6), view->data + 36);
  model.accessors[0].count = 8;  // 48 bytes: 4 too many
  EXPECT_EQ(errorOf(model, 0),
            "the values (accessor 0): its 8 elements (6 bytes each, 6 apart, from byteOffset 4) "
            "reach beyond its buffer view 0 (48 bytes)");
}

TEST(GltfAccessorView, OneElementBeyondTheViewIsRefused) {
  tinygltf::Model model = modelWithOneAccessor();
  model.accessors[0].count = 4;  // ends at 3 · 16 + 12 = 60 > 44
  EXPECT_EQ(errorOf(model, 0),
            "the values (accessor 0): its 4 elements (12 bytes each, 16 apart, from byteOffset "
            "4) reach beyond its buffer view 0 (48 bytes)");
}

TEST(GltfAccessorView, AByteOffsetBeyondTheViewIsRefusedEvenForNoElements) {
  tinygltf::Model model = modelWithOneAccessor();
  model.accessors[0].byteOffset = 49;
  EXPECT_EQ(errorOf(model, 0),
            "the values (accessor 0): its byteOffset 49 is beyond its buffer view 0 (48 bytes)");
  model.accessors[0].count = 0;
  EXPECT_EQ(errorOf(model, 0),
            "the values (accessor 0): its byteOffset 49 is beyond its buffer view 0 (48 bytes)");
  // At the very end, no element fits, but an empty accessor is fine.
  model.accessors[0].byteOffset = 48;
  const auto empty = gltfAccessorView(model, 0, "the values");
  ASSERT_TRUE(empty.ok()) << empty.error().message;
  EXPECT_EQ(empty->count, 0u);
  EXPECT_EQ(empty->data, model.buffers[0].data.data() + 8 + 48);
}

TEST(GltfAccessorView, ABufferViewBeyondItsBufferIsRefused) {
  tinygltf::Model model = modelWithOneAccessor();
  model.bufferViews[0].byteLength = 57;  // 8 + 57 = 65 > 64
  EXPECT_EQ(errorOf(model, 0),
            "the values (accessor 0): its buffer view 0 (byteOffset 8, byteLength 57) reaches "
            "beyond buffer 0 (64 bytes)");
  // byteOffset + byteLength would wrap around to 7 in size_t: still beyond.
  model.bufferViews[0].byteLength = std::numeric_limits<std::size_t>::max();
  EXPECT_EQ(model.bufferViews[0].byteOffset + model.bufferViews[0].byteLength, 7u);
  EXPECT_EQ(errorOf(model, 0),
            "the values (accessor 0): its buffer view 0 (byteOffset 8, byteLength " +
                std::to_string(std::numeric_limits<std::size_t>::max()) +
                ") reaches beyond buffer 0 (64 bytes)");
}

TEST(GltfAccessorView, AByteStrideSmallerThanAnElementIsRefused) {
  tinygltf::Model model = modelWithOneAccessor();
  model.bufferViews[0].byteStride = 8;  // a multiple of 4, as tinygltf requires, but < 12
  EXPECT_EQ(errorOf(model, 0),
            "the values (accessor 0): its buffer view 0's byteStride 8 is smaller than an "
            "element (12 bytes)");
  model.bufferViews[0].byteStride = 12;  // exactly an element: allowed
  EXPECT_TRUE(gltfAccessorView(model, 0, "the values").ok());
}

TEST(GltfAccessorView, ACountWhoseByteSizeWrapsAroundIsRefused) {
  tinygltf::Model model = modelWithOneAccessor();
  // (count − 1) · 16 = 2^64: in size_t arithmetic the last element would end at 0 + 12 ≤ 44.
  const std::size_t count = (std::size_t{1} << 60) + 1;
  static_assert(sizeof(std::size_t) == 8, "the wrap-around below is for a 64-bit size_t");
  ASSERT_EQ((count - 1) * 16 + 12, 12u) << "the count must wrap around to reach the overflow";
  model.accessors[0].count = count;
  EXPECT_EQ(errorOf(model, 0), "the values (accessor 0): its " + std::to_string(count) +
                                   " elements (12 bytes each, 16 apart, from byteOffset 4) "
                                   "reach beyond its buffer view 0 (48 bytes)");
  model.accessors[0].count = std::numeric_limits<std::size_t>::max();
  EXPECT_NE(errorOf(model, 0).find("elements (12 bytes each"), std::string::npos)
      << errorOf(model, 0);
}

TEST(GltfAccessorView, AccessorsNamingNothingAndSparseOnesAreRefused) {
  tinygltf::Model model = modelWithOneAccessor();
  EXPECT_EQ(errorOf(model, 1), "the values: accessor 1 does not exist");
  EXPECT_EQ(errorOf(model, -1), "the values: accessor -1 does not exist");
  model.accessors[0].sparse.isSparse = true;
  EXPECT_EQ(errorOf(model, 0), "the values (accessor 0): sparse accessors are not supported");
  model.accessors[0].sparse.isSparse = false;
  model.accessors[0].bufferView = 1;
  EXPECT_EQ(errorOf(model, 0), "the values (accessor 0): has no buffer view");
  model.accessors[0].bufferView = -1;
  EXPECT_EQ(errorOf(model, 0), "the values (accessor 0): has no buffer view");
  model.accessors[0].bufferView = 0;
  model.bufferViews[0].buffer = 1;
  EXPECT_EQ(errorOf(model, 0), "the values (accessor 0): its buffer view names no buffer");
  model.bufferViews[0].buffer = 0;
  model.accessors[0].componentType = 5128;  // between UNSIGNED_INT and FLOAT: none of glTF's
  EXPECT_EQ(errorOf(model, 0), "the values (accessor 0): unknown component type 5128");
}

}  // namespace
}  // namespace dqanim::scene::detail
