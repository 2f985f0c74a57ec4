// Whether a folder holds a whole render (see render_check.hpp).
#include "dqanim/preview/render_check.hpp"

#include <algorithm>
#include <cstdint>
#include <thread>

#include "dqanim/common/read_file.hpp"
#include "dqanim/preview/frame_records.hpp"
#include "dqanim/preview/frame_set.hpp"
#include "dqanim/preview/scene_renderer.hpp"

namespace dqanim::preview {

namespace fs = std::filesystem;

namespace {

/// checkFrame() of every frame, on as many threads as there are cores (at most 4): reading and
/// hashing hundreds of megabytes is the whole cost of a check, and the frames are independent.
std::vector<FrameCheck> checkFrames(const FrameRecords& records, const fs::path& directory,
                                    const RenderIdentity& identity) {
  std::vector<FrameCheck> checks(static_cast<std::size_t>(identity.frames));
  const int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
  const auto work = [&](int first) {
    for (int i = first; i < identity.frames; i += threads) {
      checks[static_cast<std::size_t>(i)] =
          checkFrame(records, directory, i, identity.frames, identity.width, identity.height);
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(work, t);
  work(0);
  for (std::thread& helper : helpers) helper.join();
  return checks;
}

}  // namespace

std::vector<int> RenderCheck::toRedo() const {
  std::vector<int> all = missing;
  all.insert(all.end(), damaged.begin(), damaged.end());
  all.insert(all.end(), foreign.begin(), foreign.end());
  std::sort(all.begin(), all.end());
  return all;
}

Result<RenderCheck> checkRender(const fs::path& directory,
                                const std::optional<RenderIdentity>& expected) {
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) {
    return Error{directory.string() + ": not a directory", ErrorKind::kBadInput};
  }
  auto manifest = readManifest(directory);
  if (!manifest) return manifest.error();
  if (!*manifest) {
    return Error{directory.string() + ": no render manifest (" + kManifestName +
                     "): not a folder dqanim rendered into",
                 ErrorKind::kBadInput};
  }
  RenderCheck check;
  check.identity = **manifest;
  check.frames = check.identity.frames;
  if (expected) check.difference = describeDifference(check.identity, *expected);
  if (!check.difference.empty()) {
    // Another render's folder: whatever is there is not the expected render's.
    for (int i = 0; i < check.frames; ++i) {
      const bool exists = fs::exists(fs::symlink_status(framePath(directory, i, check.frames), ec));
      (exists ? check.foreign : check.missing).push_back(i);
    }
    return check;
  }
  const FrameRecords records = readFrameRecords(directory, check.identity, check.frames);
  const std::vector<FrameCheck> frames = checkFrames(records, directory, check.identity);
  for (int i = 0; i < check.frames; ++i) {
    const FrameCheck& frame = frames[static_cast<std::size_t>(i)];
    switch (frame.state) {
      case FrameState::kGood:
        ++(frame.recorded ? check.recorded : check.unrecorded);
        break;
      case FrameState::kMissing:
        check.missing.push_back(i);
        break;
      case FrameState::kDamaged:
        check.damaged.push_back(i);
        break;
      case FrameState::kForeign:
        check.foreign.push_back(i);
        break;
    }
  }
  return check;
}

Result<RenderCheck> checkRenderOf(SceneRenderer& renderer, const fs::path& directory,
                                  image::PngCompressor png, int sample) {
  auto expected = renderer.identity(png);
  if (!expected) return expected.error();
  auto check = checkRender(directory, *expected);
  if (!check || sample <= 0 || !check->difference.empty()) return check;
  const std::vector<int> frames = spreadFrames(sample, scene::FrameRange{0, check->frames - 1});
  auto differ = verifyByRendering(renderer, directory, frames, png);
  if (!differ) return differ.error();
  check->sampled = static_cast<int>(frames.size());
  for (const int i : *differ) {
    // A missing (or foreign) frame stays so; a frame whose bytes differ from a new render is
    // damaged.
    if (std::binary_search(check->missing.begin(), check->missing.end(), i) ||
        std::binary_search(check->damaged.begin(), check->damaged.end(), i) ||
        std::binary_search(check->foreign.begin(), check->foreign.end(), i)) {
      continue;
    }
    check->damaged.insert(std::upper_bound(check->damaged.begin(), check->damaged.end(), i), i);
  }
  return check;
}

std::vector<int> spreadFrames(int count, scene::FrameRange range) {
  std::vector<int> frames;
  if (count <= 0) return frames;
  if (count >= range.count()) {
    for (int i = range.first; i <= range.last; ++i) frames.push_back(i);
    return frames;
  }
  if (count == 1) return {range.first + (range.count() - 1) / 2};
  // i_j = first + round(j · (C − 1) / (count − 1)), j = 0 … count − 1: distinct since count < C.
  const std::int64_t span = range.count() - 1;
  for (std::int64_t j = 0; j < count; ++j) {
    frames.push_back(range.first +
                     static_cast<int>((2 * j * span + (count - 1)) / (2 * (count - 1))));
  }
  return frames;
}

Result<std::vector<int>> verifyByRendering(SceneRenderer& renderer, const fs::path& directory,
                                           const std::vector<int>& frames,
                                           image::PngCompressor png) {
  std::vector<int> differ;
  image::PngEncodeOptions options;
  options.compressor = png;
  for (const int i : frames) {
    auto image = renderer.frame(i);
    if (!image) return image.error();
    auto bytes = image::encodePng(*image, options);
    if (!bytes) return bytes.error();
    const fs::path path = framePath(directory, i, renderer.frameCount());
    auto file = readFileBounded(path, bytes->size() + 1, "a frame");
    if (!file || file->size() != bytes->size() ||
        !std::equal(bytes->begin(), bytes->end(), file->begin(),
                    [](std::uint8_t a, char b) { return a == static_cast<std::uint8_t>(b); })) {
      differ.push_back(i);
    }
  }
  return differ;
}

std::vector<scene::FrameRange> frameRuns(const std::vector<int>& frames) {
  std::vector<scene::FrameRange> runs;
  for (const int i : frames) {
    if (!runs.empty() && runs.back().last + 1 == i) {
      runs.back().last = i;
    } else {
      runs.push_back({i, i});
    }
  }
  return runs;
}

std::string frameRangesText(const std::vector<int>& frames) {
  std::string text;
  for (const scene::FrameRange run : frameRuns(frames)) {
    text += (text.empty() ? "" : ", ") + std::to_string(run.first);
    if (run.last > run.first) text += ":" + std::to_string(run.last);
  }
  return text;
}

}  // namespace dqanim::preview
