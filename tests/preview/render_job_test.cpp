// The render job (GL): a small scene renders the files it should; a resumed job renders only the
// missing frame and gives the same bytes; progress counts up to the total; the stop query stops
// early leaving only complete files; write = false writes nothing; existing frames are refused
// unless overwritten or resumed; the frame sink sees every frame in order.
#include "dqanim/preview/render_job.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <memory>
#include <utility>
#include <vector>

#include "dqanim/image/png.hpp"
#include "dqanim/scene/scene_parser.hpp"
#include "image/image_test_support.hpp"
#include "support/gl_probe.hpp"

namespace dqanim::preview {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

/// The helix cube of Example 2.7, small: 160×120, one sample, 4 frames over one turn, with the
/// trail, the moving frame, ground and world axes (every frame differs from the others).
constexpr const char* kSmallScene = R"({
  "output": {"width": 160, "height": 120, "frames": 4, "samples": 1},
  "time": {"start": 0, "end": 6.283185307179586},
  "ground": true, "world_axes": true,
  "bodies": [{"name": "cube", "mesh": {"primitive": "cube", "size": 2}, "axes": true,
              "trail": true, "motion": {"type": "helix", "alpha": 2, "beta": 0.5}}]
})";

const std::vector<std::string> kAllFrames = {"frame_0000.png", "frame_0001.png", "frame_0002.png",
                                             "frame_0003.png"};

class RenderJobTest : public ::testing::Test {
 protected:
  /// A job of the small scene writing into dir_/frames (with `options` otherwise), or nothing
  /// (the test has failed with the job's message) when it cannot be made. The caller has skipped
  /// already where no GL context can be made at all.
  std::optional<RenderJob> makeJob(RenderJobOptions options = {}) {
    auto loaded = scene::parseScene(kSmallScene, "small.json", dir_.path());
    EXPECT_TRUE(loaded.ok()) << loaded.error().message;
    auto motion = scene::SceneMotion::build(loaded->scene);
    EXPECT_TRUE(motion.ok()) << motion.error().message;
    if (options.directory.empty()) options.directory = frames();
    if (options.jobs == 0) options.jobs = 1;
    auto job = RenderJob::create(std::move(loaded->scene), std::move(*motion), options);
    if (!job) {
      ADD_FAILURE() << "RenderJob::create: " << job.error().message;
      return std::nullopt;
    }
    return std::move(*job);
  }
  fs::path frames() const { return dir_ / "frames"; }
  /// Every file of the frame directory, by name.
  std::vector<std::vector<std::uint8_t>> frameBytes() const {
    std::vector<std::vector<std::uint8_t>> bytes;
    for (const std::string& name : test::directoryEntries(frames())) {
      bytes.push_back(test::readBytes(frames() / name));
    }
    return bytes;
  }
  void expectCompleteFrames() const {
    for (const std::string& name : test::directoryEntries(frames())) {
      auto image = image::readPng(frames() / name);
      ASSERT_TRUE(image.ok()) << name << ": " << image.error().message;
      EXPECT_EQ(image->width, 160) << name;
      EXPECT_EQ(image->height, 120) << name;
    }
  }

  test::ScratchDir dir_;
};

/// `std::optional<RenderJob> var` of makeJob(options), skipped only where no GL context can be
/// made at all (support/gl_probe.hpp).
#define DQANIM_JOB_OR_SKIP(var, options)           \
  DQANIM_SKIP_WITHOUT_GL();                        \
  std::optional<RenderJob> var = makeJob(options); \
  ASSERT_TRUE(var)

TEST_F(RenderJobTest, RendersTheFramesOfItsRange) {
  DQANIM_JOB_OR_SKIP(job, {});
  auto stats = job->run();
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_EQ(test::directoryEntries(frames()), kAllFrames);
  expectCompleteFrames();
  EXPECT_EQ(stats->rendered, 4);
  EXPECT_EQ(stats->written, 4);
  EXPECT_EQ(stats->kept, 0);
  EXPECT_FALSE(stats->stopped);
  EXPECT_EQ(stats->renderers, 1);
  EXPECT_EQ(stats->samples, 1);
  EXPECT_GT(stats->bytes, 0u);
  // Every frame shows the cube somewhere else.
  const auto bytes = frameBytes();
  for (std::size_t i = 1; i < bytes.size(); ++i) EXPECT_NE(bytes[i], bytes[i - 1]) << i;
}

TEST_F(RenderJobTest, RendersOnlyTheGivenFramesUnderTheirOwnNumbers) {
  RenderJobOptions options;
  options.frames = scene::FrameRange{1, 2};
  DQANIM_JOB_OR_SKIP(job, options);
  auto stats = job->run();
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_THAT(test::directoryEntries(frames()), ElementsAre("frame_0001.png", "frame_0002.png"));
  EXPECT_EQ(stats->rendered, 2);
}

TEST_F(RenderJobTest, ResumeAfterADeletedFrameRendersOnlyItWithTheSameBytes) {
  DQANIM_JOB_OR_SKIP(first, {});
  ASSERT_TRUE(first->run().ok());
  const auto before = frameBytes();
  fs::remove(frames() / "frame_0002.png");
  RenderJobOptions options;
  options.existing = ExistingFramePolicy::kResume;
  options.jobs = 2;  // a pool gives the bytes of one renderer
  DQANIM_JOB_OR_SKIP(resumed, options);
  auto stats = resumed->run();
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_EQ(stats->rendered, 1);
  EXPECT_EQ(stats->kept, 3);
  EXPECT_EQ(stats->written, 1);
  EXPECT_EQ(test::directoryEntries(frames()), kAllFrames);
  EXPECT_TRUE(frameBytes() == before);
}

TEST_F(RenderJobTest, ResumeRendersIncompleteFramesAgain) {
  DQANIM_JOB_OR_SKIP(first, {});
  ASSERT_TRUE(first->run().ok());
  const auto before = frameBytes();
  auto truncated = before[1];
  truncated.resize(truncated.size() / 2);
  test::writeBytes(frames() / "frame_0001.png", truncated);
  RenderJobOptions options;
  options.existing = ExistingFramePolicy::kResume;
  DQANIM_JOB_OR_SKIP(resumed, options);
  auto stats = resumed->run();
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_EQ(stats->rendered, 1);
  EXPECT_EQ(stats->kept, 3);
  EXPECT_TRUE(frameBytes() == before);
}

TEST_F(RenderJobTest, ProgressCountsUpToTheTotal) {
  RenderJobOptions options;
  options.existing = ExistingFramePolicy::kResume;
  DQANIM_JOB_OR_SKIP(job, options);
  // Once rendering all frames, once keeping them all: both count every frame.
  for (int run = 0; run < 2; ++run) {
    std::vector<std::pair<int, int>> calls;
    RenderJobCallbacks callbacks;
    callbacks.progress = [&](int done, int total) { calls.emplace_back(done, total); };
    auto stats = job->run(callbacks);
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    EXPECT_THAT(calls,
                ElementsAre(std::pair(1, 4), std::pair(2, 4), std::pair(3, 4), std::pair(4, 4)))
        << "run " << run;
    EXPECT_EQ(stats->rendered, run == 0 ? 4 : 0);
  }
}

TEST_F(RenderJobTest, StopQueryStopsEarlyLeavingOnlyCompleteFiles) {
  RenderJobOptions options;
  options.jobs = 2;  // frames are in flight when the stop comes
  DQANIM_JOB_OR_SKIP(job, options);
  int asked = 0;
  RenderJobCallbacks callbacks;
  // Asked before frames 0, 1 and 2: stops before frame 2 is submitted.
  callbacks.stop = [&asked] { return ++asked > 2; };
  auto stats = job->run(callbacks);
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_TRUE(stats->stopped);
  EXPECT_EQ(asked, 3);
  EXPECT_EQ(stats->rendered, 2);
  EXPECT_EQ(stats->written, 2);
  EXPECT_THAT(test::directoryEntries(frames()), ElementsAre("frame_0000.png", "frame_0001.png"));
  expectCompleteFrames();
}

TEST_F(RenderJobTest, WithoutWritingNothingIsWritten) {
  RenderJobOptions options;
  options.write = false;
  DQANIM_JOB_OR_SKIP(job, options);
  int sunk = 0;
  RenderJobCallbacks callbacks;
  callbacks.frame_sink = [&sunk](const image::Image&) -> Result<void> {
    ++sunk;
    return {};
  };
  auto stats = job->run(callbacks);
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_FALSE(fs::exists(frames()));
  EXPECT_EQ(test::directoryEntries(dir_.path()), std::vector<std::string>{});
  EXPECT_EQ(stats->rendered, 4);
  EXPECT_EQ(stats->written, 0);
  EXPECT_EQ(stats->bytes, 0u);
  EXPECT_EQ(sunk, 4);  // rendered all the same
}

TEST_F(RenderJobTest, RefusesExistingFramesUnlessOverwriting) {
  DQANIM_JOB_OR_SKIP(job, {});
  ASSERT_TRUE(job->run().ok());
  auto again = job->run();
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(again.error().message, frames().string() + " already holds 4 frames of this render (" +
                                       (frames() / "frame_0000.png").string() + ", ...)");
  RenderJobOptions options;
  options.existing = ExistingFramePolicy::kOverwrite;
  DQANIM_JOB_OR_SKIP(overwriting, options);
  const auto before = frameBytes();
  auto stats = overwriting->run();
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_EQ(stats->rendered, 4);
  EXPECT_TRUE(frameBytes() == before);  // deterministic
}

TEST_F(RenderJobTest, FrameSinkGetsEveryFrameInOrderRenderedOrKept) {
  DQANIM_JOB_OR_SKIP(first, {});
  ASSERT_TRUE(first->run().ok());
  fs::remove(frames() / "frame_0001.png");
  fs::remove(frames() / "frame_0003.png");
  RenderJobOptions options;
  options.existing = ExistingFramePolicy::kResume;
  options.jobs = 2;
  DQANIM_JOB_OR_SKIP(resumed, options);
  std::vector<image::Image> sunk;
  RenderJobCallbacks callbacks;
  callbacks.frame_sink = [&sunk](const image::Image& frame) -> Result<void> {
    sunk.push_back(frame);
    return {};
  };
  auto stats = resumed->run(callbacks);
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_EQ(stats->kept, 2);
  ASSERT_EQ(sunk.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    auto file = image::readPng(frames() / kAllFrames[static_cast<std::size_t>(i)]);
    ASSERT_TRUE(file.ok());
    EXPECT_TRUE(sunk[static_cast<std::size_t>(i)].pixels == file->pixels) << "frame " << i;
  }
}

TEST_F(RenderJobTest, FrameSinkErrorEndsTheRunWithIt) {
  DQANIM_JOB_OR_SKIP(job, {});
  RenderJobCallbacks callbacks;
  callbacks.frame_sink = [](const image::Image&) -> Result<void> { return Error{"pipe closed"}; };
  auto stats = job->run(callbacks);
  ASSERT_FALSE(stats.ok());
  EXPECT_EQ(stats.error().message, "pipe closed");
  EXPECT_EQ(job->stats().rendered, 0);
  expectCompleteFrames();
  // The pool was left empty: the job runs again (overwriting nothing, as nothing was written).
  auto again = job->run();
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->rendered, 4);  // no frame of the failed run came back
  EXPECT_EQ(test::directoryEntries(frames()), kAllFrames);
}

/// A write(2) that fails the file `failing` with ENOSPC after writing half of its first chunk, as
/// a disk that fills up in the middle of that frame does; every other file is written.
WriteCall diskFullAt(const std::string& failing, std::shared_ptr<int> failures) {
  return [failing, failures](const fs::path& destination, int fd, const void* data,
                             std::size_t size) -> ssize_t {
    if (destination.filename() != failing) return ::write(fd, data, size);
    if ((*failures)++ == 0 && size > 1) return ::write(fd, data, size / 2);
    errno = ENOSPC;
    return -1;
  };
}

TEST_F(RenderJobTest, FullDiskFailsNamingTheFrameLeavesCompleteFramesAndResumeFinishes) {
  RenderJobOptions clean_options;
  clean_options.directory = dir_ / "clean";
  DQANIM_JOB_OR_SKIP(clean, clean_options);
  ASSERT_TRUE(clean->run().ok());
  const auto clean_bytes = [&] {
    std::vector<std::vector<std::uint8_t>> bytes;
    for (const std::string& name : kAllFrames)
      bytes.push_back(test::readBytes(dir_ / "clean" / name));
    return bytes;
  }();

  RenderJobOptions options;
  auto failures = std::make_shared<int>(0);
  options.write_call = diskFullAt("frame_0002.png", failures);
  DQANIM_JOB_OR_SKIP(full, options);
  auto failed = full->run();
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().kind, ErrorKind::kFailure);
  EXPECT_THAT(failed.error().message,
              HasSubstr("cannot write " + (frames() / "frame_0002.png").string()));
  EXPECT_THAT(failed.error().message, HasSubstr("No space left on device"));
  EXPECT_GE(*failures, 2);  // the partial write, then the failing one
  // The frames before the failing one are complete, the failing one and its temporary are gone
  // (a frame after it may have been written by another writer thread, complete).
  const std::vector<std::string> left = test::directoryEntries(frames());
  EXPECT_THAT(left, ::testing::IsSupersetOf({"frame_0000.png", "frame_0001.png"}));
  EXPECT_THAT(left, ::testing::Not(::testing::Contains("frame_0002.png")));
  expectCompleteFrames();
  for (const std::string& name : left) EXPECT_EQ(name.rfind("frame_", 0), 0u) << name;

  // Space freed: resuming finishes with the bytes of the clean render.
  options.write_call = {};
  options.existing = ExistingFramePolicy::kResume;
  DQANIM_JOB_OR_SKIP(resumed, options);
  auto stats = resumed->run();
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_GE(stats->kept, 2);
  EXPECT_EQ(test::directoryEntries(frames()), kAllFrames);
  EXPECT_TRUE(frameBytes() == clean_bytes);
}

TEST_F(RenderJobTest, ResumeRemovesTheStaleTemporariesOfItsRangeOnly) {
  // A process that has ended: its PID is free (until reused; a test run does not wrap PIDs).
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ASSERT_GT(dead, 0);
  ::waitpid(dead, nullptr, 0);
  const std::string dead_pid = std::to_string(dead), own_pid = std::to_string(::getpid());
  fs::create_directories(frames());
  const std::vector<std::string> stale = {".frame_0002.png." + dead_pid + ".0.tmp",
                                          ".frame_0001.png." + own_pid + ".7.tmp"};
  const std::vector<std::string> kept = {
      ".frame_0001.png.1.3.tmp",                 // PID 1 runs: a live render's file
      ".frame_0003.png." + dead_pid + ".0.tmp",  // outside the range
      ".frame_01.png." + dead_pid + ".0.tmp",    // not a name of this sequence
      ".frame_0002.png." + dead_pid + ".x.tmp",  // not a temporary's name
      "notes.tmp"};
  for (const auto& name : stale) test::writeBytes(frames() / name, {1, 2});
  for (const auto& name : kept) test::writeBytes(frames() / name, {1, 2});
  RenderJobOptions options;
  options.frames = scene::FrameRange{0, 2};
  options.existing = ExistingFramePolicy::kResume;
  DQANIM_JOB_OR_SKIP(job, options);
  auto stats = job->run();
  ASSERT_TRUE(stats.ok()) << stats.error().message;
  EXPECT_EQ(stats->stale_temporaries_removed, 2);
  std::vector<std::string> expected = kept;
  expected.insert(expected.end(), {"frame_0000.png", "frame_0001.png", "frame_0002.png"});
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(test::directoryEntries(frames()), expected);
}

TEST(RenderJob, RangeOutsideTheSceneIsBadInput) {
  test::ScratchDir dir;
  auto loaded = scene::parseScene(kSmallScene, "small.json", dir.path());
  ASSERT_TRUE(loaded.ok());
  auto motion = scene::SceneMotion::build(loaded->scene);
  ASSERT_TRUE(motion.ok());
  RenderJobOptions options;
  options.directory = dir / "frames";
  options.frames = scene::FrameRange{2, 4};
  auto job = RenderJob::create(loaded->scene, *motion, options);
  ASSERT_FALSE(job.ok());
  EXPECT_EQ(job.error().kind, ErrorKind::kBadInput);
  EXPECT_THAT(job.error().message,
              HasSubstr("frames 2:4 are not a range of the scene's frames 0:3"));
}

}  // namespace
}  // namespace dqanim::preview
