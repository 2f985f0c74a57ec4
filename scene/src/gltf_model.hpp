#pragma once
// What the glTF readers share (gltf_reader.cpp: animations, gltf_mesh_reader.cpp: a node's
// mesh): loading a file with tinygltf, reading an accessor's numbers (through its bounded view,
// gltf_accessor_view.hpp), finding a node by name. Private to the scene library.
#include <tiny_gltf.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/policy/policy.hpp"
#include "dqanim/scene/gltf_animation.hpp"

namespace dqanim::scene::detail {

/// The file read whole and parsed by tinygltf as .gltf or, when it starts with "glTF", as GLB;
/// buffers are loaded, images are not decoded. Bounded by `policy`: the file and its buffer files
/// together at most `gltf_bytes` (each judged by its size before it is read), the JSON (a .gltf
/// with its data: URIs, or a GLB's JSON chunk) at most `gltf_json_bytes`. Checked before tinygltf
/// sees the bytes: a GLB's chunk lengths (glbJsonChunk()), the JSON's depth
/// (checkGltfJsonDepth()). Errors: the file's read error, "the file is N bytes, above the limit
/// …", a GLB's layout, a buffer file's refusal ("it references …"), "not a readable glTF 2.0
/// file: TINYGLTF'S REASON".
Result<tinygltf::Model> loadGltfModel(const std::filesystem::path& path,
                                      const policy::Policy& policy);

/// The animation of node `node` (see readGltfNodeAnimation()) of a model loadGltfModel() read:
/// the parser reads a file once for every body that names it.
Result<GltfNodeAnimation> gltfNodeAnimation(const tinygltf::Model& model,
                                            const GltfAnimationSelector& animation,
                                            const std::string& node,
                                            std::vector<std::string>& warnings);

/// The numbers of accessor `index`, `components` per element (1, 3 or 4), checked: no sparse
/// storage and elements within the view and the buffer (gltfAccessorView(),
/// gltf_accessor_view.hpp), then type, component type (float; with `normalized_ok` also
/// normalized bytes and shorts, turned into floats as glTF 2.0 §3.11 says), finite values.
/// `what` starts each error ("channel 2's values (accessor 7): …").
Result<std::vector<double>> readGltfAccessor(const tinygltf::Model& model, int index,
                                             int components, bool normalized_ok,
                                             const std::string& what);

/// The index of the node named `name`: an error when none or several are, the first with a
/// did-you-mean and the file's node names.
Result<int> findGltfNode(const tinygltf::Model& model, const std::string& name);

}  // namespace dqanim::scene::detail
