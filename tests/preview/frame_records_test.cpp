// Tests of preview/frame_records.hpp and render_check.hpp without GL: the record files' names and
// merge (the newest entry wins, another render's entries make frames foreign, a torn file counts
// for nothing), a frame judged by its record or by decoding, a folder checked as `dqanim verify`
// does, frames spread over a range, frame lists as ranges.
#include "dqanim/preview/frame_records.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>

#include "dqanim/common/content_hash.hpp"
#include "dqanim/image/png.hpp"
#include "dqanim/preview/frame_set.hpp"
#include "dqanim/preview/render_check.hpp"
#include "image/image_test_support.hpp"

namespace dqanim::preview {
namespace {

namespace fs = std::filesystem;

RenderIdentity identity(int frames, std::string png = "fast") {
  RenderIdentity id;
  id.dqanim_version = "0.1.0";
  id.scene = "fnv1a64:0123456789abcdef";
  id.width = 8;
  id.height = 6;
  id.samples = 1;
  id.frames = frames;
  id.png = std::move(png);
  id.antialiasing = "supersample";
  return id;
}

/// Writes frame i as a complete PNG of 8 × 6 (different for each i); returns its SHA-256.
std::string writeFrame(const fs::path& dir, int i, int frames) {
  auto bytes = image::encodePng(test::randomImage(8, 6, 3, static_cast<std::uint32_t>(i)));
  EXPECT_TRUE(bytes.ok());
  test::writeBytes(framePath(dir, i, frames), *bytes);
  return sha256Hex(std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()));
}

/// Makes `path` look written `seconds` ago (the merge orders record files by their time).
void age(const fs::path& path, int seconds) {
  fs::last_write_time(path, fs::file_time_type::clock::now() - std::chrono::seconds(seconds));
}

TEST(FrameRecords, NamesUseTheFrameNamesDigits) {
  EXPECT_EQ(frameRecordName({0, 119}, 120), ".dqanim-render.frames.0000-0119");
  EXPECT_EQ(frameRecordName({5, 12000}, 12001), ".dqanim-render.frames.00005-12000");
}

TEST(FrameRecords, WrittenAndReadBack) {
  test::ScratchDir dir;
  ASSERT_TRUE(writeFrameRecords(dir.path(), identity(4), {0, 1}, 4, {{0, "a"}, {1, "b"}}).ok());
  std::ifstream in(dir / ".dqanim-render.frames.0000-0001");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text,
            "dqanim-render-frames 1\nrender " + renderFingerprint(identity(4)) + "\n0 a\n1 b\n");
  // "a" is no SHA-256: the whole file is not trusted.
  EXPECT_TRUE(readFrameRecords(dir.path(), identity(4), 4).sha256.empty());
  const std::string sha(64, 'c');
  ASSERT_TRUE(writeFrameRecords(dir.path(), identity(4), {0, 1}, 4, {{0, sha}, {1, sha}}).ok());
  const FrameRecords records = readFrameRecords(dir.path(), identity(4), 4);
  EXPECT_EQ(records.sha256, (std::map<int, std::string>{{0, sha}, {1, sha}}));
  EXPECT_TRUE(records.foreign.empty());
}

TEST(FrameRecords, MergeKeepsEveryShardsEntriesAndTheNewestOfAFrame) {
  test::ScratchDir dir;
  const std::string old_sha(64, '1'), new_sha(64, '2'), other(64, '3');
  ASSERT_TRUE(writeFrameRecords(dir.path(), identity(6), {0, 2}, 6,
                                {{0, old_sha}, {1, old_sha}, {2, old_sha}})
                  .ok());
  ASSERT_TRUE(
      writeFrameRecords(dir.path(), identity(6), {3, 5}, 6, {{3, old_sha}, {4, old_sha}}).ok());
  age(dir / ".dqanim-render.frames.0000-0002", 20);
  age(dir / ".dqanim-render.frames.0003-0005", 20);
  // A resume of frame 1 later.
  ASSERT_TRUE(writeFrameRecords(dir.path(), identity(6), {1, 1}, 6, {{1, new_sha}}).ok());
  // Another render (other options) recorded frame 5 only.
  ASSERT_TRUE(writeFrameRecords(dir.path(), identity(6, "small"), {5, 5}, 6, {{5, other}}).ok());
  const FrameRecords records = readFrameRecords(dir.path(), identity(6), 6);
  EXPECT_EQ(records.sha256,
            (std::map<int, std::string>{
                {0, old_sha}, {1, new_sha}, {2, old_sha}, {3, old_sha}, {4, old_sha}}));
  EXPECT_EQ(records.foreign, (std::set<int>{5}));
}

TEST(FrameRecords, AFrameIsJudgedByItsRecordOrElseByDecoding) {
  test::ScratchDir dir;
  const std::string sha0 = writeFrame(dir.path(), 0, 4);
  writeFrame(dir.path(), 1, 4);
  writeFrame(dir.path(), 2, 4);
  test::writeBytes(framePath(dir.path(), 3, 4), {1, 2, 3});  // not a PNG
  FrameRecords records;
  records.sha256[0] = sha0;
  records.sha256[1] = sha0;  // frame 1's bytes are other than recorded
  EXPECT_EQ(checkFrame(records, dir.path(), 0, 4, 8, 6).state, FrameState::kGood);
  EXPECT_TRUE(checkFrame(records, dir.path(), 0, 4, 8, 6).recorded);
  EXPECT_EQ(checkFrame(records, dir.path(), 1, 4, 8, 6).state, FrameState::kDamaged);
  const FrameCheck unrecorded = checkFrame(records, dir.path(), 2, 4, 8, 6);
  EXPECT_EQ(unrecorded.state, FrameState::kGood);
  EXPECT_FALSE(unrecorded.recorded);
  EXPECT_EQ(unrecorded.sha256.size(), 64u);
  EXPECT_EQ(checkFrame(records, dir.path(), 2, 4, 16, 6).state, FrameState::kDamaged);  // size
  EXPECT_EQ(checkFrame(records, dir.path(), 3, 4, 8, 6).state, FrameState::kDamaged);
  records.foreign.insert(2);
  EXPECT_EQ(checkFrame(records, dir.path(), 2, 4, 8, 6).state, FrameState::kForeign);
  fs::remove(framePath(dir.path(), 0, 4));
  EXPECT_EQ(checkFrame(records, dir.path(), 0, 4, 8, 6).state, FrameState::kMissing);
}

TEST(RenderCheck, AFolderAsVerifySeesIt) {
  test::ScratchDir dir;
  EXPECT_EQ(checkRender(dir / "none").error().message,
            (dir / "none").string() + ": not a directory");
  EXPECT_EQ(checkRender(dir.path()).error().kind, ErrorKind::kBadInput);  // no manifest
  ASSERT_TRUE(writeManifest(dir.path(), identity(5)).ok());
  std::map<int, std::string> sha;
  for (int i = 0; i < 5; ++i) sha[i] = writeFrame(dir.path(), i, 5);
  ASSERT_TRUE(writeFrameRecords(dir.path(), identity(5), {0, 3}, 5, sha).ok());
  auto check = checkRender(dir.path());
  ASSERT_TRUE(check.ok()) << check.error().message;
  EXPECT_TRUE(check->complete());
  EXPECT_EQ(check->recorded, 5);  // the file of 0:3 may record frames beyond its range
  fs::remove(framePath(dir.path(), 1, 5));
  test::writeBytes(framePath(dir.path(), 3, 5), {0});
  check = checkRender(dir.path());
  ASSERT_TRUE(check.ok());
  EXPECT_EQ(check->missing, std::vector<int>{1});
  EXPECT_EQ(check->damaged, std::vector<int>{3});
  EXPECT_EQ(check->toRedo(), (std::vector<int>{1, 3}));
  check = checkRender(dir.path(), identity(5, "small"));
  ASSERT_TRUE(check.ok());
  EXPECT_EQ(check->difference, "--png was fast, now small");
  EXPECT_EQ(check->foreign, (std::vector<int>{0, 2, 3, 4}));
  EXPECT_EQ(check->missing, std::vector<int>{1});
}

TEST(RenderCheck, SpreadFrames) {
  EXPECT_EQ(spreadFrames(3, {0, 119}), (std::vector<int>{0, 60, 119}));
  EXPECT_EQ(spreadFrames(1, {0, 10}), std::vector<int>{5});
  EXPECT_EQ(spreadFrames(4, {10, 12}), (std::vector<int>{10, 11, 12}));
  EXPECT_EQ(spreadFrames(2, {7, 8}), (std::vector<int>{7, 8}));
  EXPECT_TRUE(spreadFrames(0, {0, 9}).empty());
  const std::vector<int> many = spreadFrames(9, {0, 9});
  EXPECT_EQ(many.size(), 9u);
  EXPECT_TRUE(std::adjacent_find(many.begin(), many.end(), std::greater_equal<int>()) ==
              many.end());
}

TEST(RenderCheck, FrameRangesText) {
  EXPECT_EQ(frameRangesText({}), "");
  EXPECT_EQ(frameRangesText({4}), "4");
  EXPECT_EQ(frameRangesText({5, 6, 7, 8, 9, 20, 30, 31}), "5:9, 20, 30:31");
  const std::vector<scene::FrameRange> runs = frameRuns({5, 6, 7, 20});
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].first, 5);
  EXPECT_EQ(runs[0].last, 7);
  EXPECT_EQ(runs[1].first, 20);
  EXPECT_EQ(runs[1].last, 20);
}

}  // namespace
}  // namespace dqanim::preview
