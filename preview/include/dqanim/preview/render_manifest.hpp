#pragma once
/// \file
/// The manifest of a render: a small file beside the frames (kManifestName) that says what made
/// them — the dqanim version, a fingerprint of the scene file and the mesh files it uses, and the
/// options that change the pixels or the bytes (size, samples, frame count, PNG compressor,
/// antialiasing). With it a second `dqanim render` of the same scene and options knows the frames
/// are its own: it renders only the missing or damaged ones (none: it is done at once), and it
/// refuses frames of another scene or options, naming the difference, unless told `--force`.
///
/// Format: text, one "key value" line each, in this order:
///     dqanim-render-manifest 1
///     dqanim_version 0.1.0
///     scene fnv1a64:0123456789abcdef
///     size 640x480
///     samples 4
///     frames 120
///     png fast
///     antialiasing supersample
/// The frame range is not part of it: renders of parts of the same sequence share one manifest.
///
/// Example:
///
///     auto was = preview::readManifest("out/helix_cube");
///     if (was && *was && **was != identity) explain(preview::describeDifference(**was, identity));

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/renderer/renderer.hpp"
#include "dqanim/scene/scene_file.hpp"
#include "dqanim/scene/scene_inputs.hpp"

namespace dqanim::preview {

/// The manifest's file name in the frame directory (a dot file: listings of frames skip it).
inline constexpr const char* kManifestName = ".dqanim-render";

/// What made a render's frames.
struct RenderIdentity {
  std::string dqanim_version;
  std::string scene;  ///< ContentHash text of the scene file and its mesh files
  int width = 0;
  int height = 0;
  int samples = 0;
  int frames = 0;            ///< the scene's frame count (frame names depend on it)
  std::string png;           ///< "fast" or "small"
  std::string antialiasing;  ///< "supersample" or "multisample"

  bool operator==(const RenderIdentity&) const = default;
};

/// The identity of a render of a scene whose source is `scene_name` with text `scene_text` (for a
/// scene file, its file name and bytes), reading `inputs` (scene::sceneInputFiles(): each one's
/// file name and bytes go into the fingerprint — one that is not a regular file is left out, for
/// the mesh import to judge —, read with readFileBounded() at most renderer::kMaxMeshFileBytes),
/// drawn at `output`'s size, samples and frame count with `png` and `antialiasing`, by this
/// version of dqanim. Errors: an input that cannot be read (its message).
Result<RenderIdentity> renderIdentity(std::string_view scene_name, std::string_view scene_text,
                                      const std::vector<scene::InputFile>& inputs,
                                      const scene::OutputSettings& output, image::PngCompressor png,
                                      renderer::Antialiasing antialiasing);

/// The manifest text of `identity` (see the file comment).
std::string encodeManifest(const RenderIdentity& identity);

/// The identity a manifest text gives. Errors: not a manifest of this format ("line 3: expected
/// 'scene …'").
Result<RenderIdentity> decodeManifest(std::string_view text);

/// How `now` differs from `was`, for a message: "the scene or its meshes changed", "the size was
/// 640x480, now 320x240", … joined with "; "; empty when they are equal.
std::string describeDifference(const RenderIdentity& was, const RenderIdentity& now);

/// The manifest in `directory`, or nothing when there is none. A manifest that cannot be read or
/// decoded counts as none of this render (an error naming the file, ErrorKind::kBadInput).
Result<std::optional<RenderIdentity>> readManifest(const std::filesystem::path& directory);

/// Writes the manifest of `identity` into `directory` (which exists), atomically.
Result<void> writeManifest(const std::filesystem::path& directory, const RenderIdentity& identity);

}  // namespace dqanim::preview
