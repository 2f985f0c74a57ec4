// The frame files of a render: names, existing frames, complete frames (no GL).
#include "dqanim/preview/frame_set.hpp"

#include <gtest/gtest.h>

#include "dqanim/image/png.hpp"
#include "image/image_test_support.hpp"

namespace dqanim::preview {
namespace {

namespace fs = std::filesystem;

TEST(FrameSet, FramePathHasFourDigitsOrAsManyAsTheCountNeeds) {
  EXPECT_EQ(framePath("out", 7, 120), fs::path("out") / "frame_0007.png");
  EXPECT_EQ(framePath("out", 7, 12001), fs::path("out") / "frame_00007.png");
}

TEST(FrameSet, MissingDirectoryHoldsNoFrames) {
  test::ScratchDir dir;
  auto existing = findExistingFrames(dir / "none", {0, 9}, 10);
  ASSERT_TRUE(existing.ok()) << existing.error().message;
  EXPECT_EQ(existing->count, 0);
  EXPECT_TRUE(existing->first.empty());
}

TEST(FrameSet, CountsTheFramesOfTheRangeOnly) {
  test::ScratchDir dir;
  for (int i : {1, 3, 4, 8}) test::writeBytes(framePath(dir.path(), i, 10), {1, 2, 3});
  test::writeBytes(dir / "other.png", {1});
  auto existing = findExistingFrames(dir.path(), {2, 8}, 10);
  ASSERT_TRUE(existing.ok()) << existing.error().message;
  EXPECT_EQ(existing->count, 3);  // 3, 4 and 8, complete or not
  EXPECT_EQ(existing->first, dir / "frame_0003.png");
  EXPECT_EQ(describeExistingFrames(dir.path(), *existing),
            dir.path().string() + " already holds 3 frames of this render (" +
                (dir / "frame_0003.png").string() + ", ...)");
  existing = findExistingFrames(dir.path(), {0, 2}, 10);
  ASSERT_TRUE(existing.ok());
  EXPECT_EQ(describeExistingFrames(dir.path(), *existing),
            dir.path().string() + " already holds 1 frame of this render (" +
                (dir / "frame_0001.png").string() + ")");
}

TEST(FrameSet, DirectoryThatIsAFileIsBadInput) {
  test::ScratchDir dir;
  test::writeBytes(dir / "file", {1});
  auto existing = findExistingFrames(dir / "file", {0, 0}, 1);
  ASSERT_FALSE(existing.ok());
  EXPECT_EQ(existing.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(existing.error().message, (dir / "file").string() + ": exists and is not a directory");
}

TEST(FrameSet, FrameTemporariesAreNamedAsTheAtomicWriteNamesThem) {
  long pid = 0;
  EXPECT_TRUE(isFrameTemporary(".frame_0007.png.4242.3.tmp", 7, 120, &pid));
  EXPECT_EQ(pid, 4242);
  EXPECT_TRUE(isFrameTemporary(".frame_00007.png.1.0.tmp", 7, 12001, nullptr));
  EXPECT_FALSE(isFrameTemporary(".frame_0007.png.4242.3.tmp", 7, 12001, nullptr));
  EXPECT_FALSE(isFrameTemporary(".frame_0007.png.4242.3.tmp", 8, 120, nullptr));
  EXPECT_FALSE(isFrameTemporary(".frame_0007.png.4242.tmp", 7, 120, nullptr));
  EXPECT_FALSE(isFrameTemporary(".frame_0007.png.42a.3.tmp", 7, 120, nullptr));
  EXPECT_FALSE(isFrameTemporary("frame_0007.png.4242.3.tmp", 7, 120, nullptr));
  EXPECT_FALSE(isFrameTemporary(".frame_0007.png.4242.3.tmpx", 7, 120, nullptr));
}

TEST(FrameSet, DanglingLinkAndFileParentAreBadInput) {
  test::ScratchDir dir;
  test::writeBytes(dir / "file", {1});
  fs::create_symlink(dir / "nowhere", dir / "dangling");
  auto existing = findExistingFrames(dir / "dangling", {0, 0}, 1);
  ASSERT_FALSE(existing.ok());
  EXPECT_EQ(existing.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(existing.error().message, (dir / "dangling").string() +
                                          ": is a dangling symbolic link (to " +
                                          (dir / "nowhere").string() + ")");
  existing = findExistingFrames(dir / "file" / "sub", {0, 0}, 1);
  ASSERT_FALSE(existing.ok());
  EXPECT_EQ(existing.error().kind, ErrorKind::kBadInput);
}

TEST(FrameSet, CompleteFrameDecodesAndHasTheSize) {
  test::ScratchDir dir;
  const image::Image image = test::randomImage(8, 6, 3, 7);
  ASSERT_TRUE(image::writePng(dir / "a.png", image).ok());
  const auto complete = readCompleteFrame(dir / "a.png", 8, 6);
  ASSERT_TRUE(complete.has_value());
  EXPECT_EQ(complete->pixels, image.pixels);
  EXPECT_FALSE(readCompleteFrame(dir / "a.png", 6, 8).has_value());  // another size
  EXPECT_FALSE(readCompleteFrame(dir / "missing.png", 8, 6).has_value());
  auto bytes = test::readBytes(dir / "a.png");
  bytes.resize(bytes.size() - 10);
  test::writeBytes(dir / "truncated.png", bytes);
  EXPECT_FALSE(readCompleteFrame(dir / "truncated.png", 8, 6).has_value());
}

}  // namespace
}  // namespace dqanim::preview
