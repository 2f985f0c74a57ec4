// The frame-output pipeline: names, bounded queue, worker encoding, atomic writes, determinism.
#include "dqanim/image/frame_writer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "dqanim/common/bounded_queue.hpp"

namespace dqanim::image {
namespace {

std::filesystem::path freshDirectory(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("dqanim_frame_writer_" + name);
  std::filesystem::remove_all(p);
  return p;
}

/// A deterministic test image that differs per index.
Image testImage(int index, int w = 40, int h = 30) {
  Image image(w, h, 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] =
        static_cast<std::uint8_t>((i * 7 + static_cast<std::size_t>(index) * 31) % 256);
  }
  return image;
}

FrameWriterOptions options(const std::filesystem::path& dir, int frames, int threads = 0,
                           int capacity = 0, bool write = true) {
  FrameWriterOptions o;
  o.directory = dir;
  o.frame_count = frames;
  o.threads = threads;
  o.queue_capacity = capacity;
  o.write = write;
  return o;
}

std::vector<std::uint8_t> readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FrameName, FourDigitsOrAsManyAsTheLastIndexNeeds) {
  EXPECT_EQ(FrameWriter::frameName(0, 120), "frame_0000.png");
  EXPECT_EQ(FrameWriter::frameName(119, 120), "frame_0119.png");
  EXPECT_EQ(FrameWriter::frameName(9999, 10000), "frame_9999.png");
  EXPECT_EQ(FrameWriter::frameName(7, 10001), "frame_00007.png");
  EXPECT_EQ(FrameWriter::frameName(123456, 200000), "frame_123456.png");
}

TEST(BoundedQueue, PushBlocksWhenFullAndCloseDrains) {
  BoundedQueue<int> queue(2);
  ASSERT_TRUE(queue.push(1));
  ASSERT_TRUE(queue.push(2));
  std::atomic<bool> pushed{false};
  std::thread producer([&] {
    queue.push(3);  // blocks until a pop makes room
    pushed = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(pushed.load());
  EXPECT_EQ(queue.pop(), 1);
  producer.join();
  EXPECT_TRUE(pushed.load());
  queue.close();
  EXPECT_FALSE(queue.push(4));
  EXPECT_EQ(queue.pop(), 2);
  EXPECT_EQ(queue.pop(), 3);
  EXPECT_EQ(queue.pop(), std::nullopt);
}

TEST(FrameWriter, WritesEveryFrameUnderItsName) {
  const auto dir = freshDirectory("all");
  constexpr int kFrames = 12;
  auto writer = FrameWriter::create(options(dir, kFrames, 2, 1));
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  for (int i = 0; i < kFrames; ++i) {
    Image image = writer->takeRecycledImage();
    image = testImage(i);  // a real caller renders into the recycled buffer
    ASSERT_TRUE(writer->submit(i, std::move(image)).ok());
  }
  ASSERT_TRUE(writer->finish().ok());
  EXPECT_EQ(writer->timings().frames, kFrames);
  EXPECT_GT(writer->timings().bytes, 0u);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().extension(), ".png") << "a stray temporary: " << entry.path();
  }
  EXPECT_EQ(files, kFrames);
  for (int i = 0; i < kFrames; ++i) {
    const auto path = dir / FrameWriter::frameName(i, kFrames);
    // The file holds exactly the encoder's bytes for frame i with the writer's default settings
    // (the run compressor; the codec itself is tested in tests/image/png_test.cpp).
    auto expected = encodePng(testImage(i), FrameWriterOptions{}.png);
    ASSERT_TRUE(expected.ok());
    EXPECT_EQ(readBytes(path), *expected) << path;
  }
  std::filesystem::remove_all(dir);
}

TEST(FrameWriter, SameFramesGiveTheSameBytesWhateverTheThreadCount) {
  const auto one = freshDirectory("one"), three = freshDirectory("three");
  for (auto [dir, threads] : {std::pair{one, 1}, std::pair{three, 3}}) {
    auto writer = FrameWriter::create(options(dir, 5, threads));
    ASSERT_TRUE(writer.ok());
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(writer->submit(i, testImage(i)).ok());
    ASSERT_TRUE(writer->finish().ok());
  }
  for (int i = 0; i < 5; ++i) {
    const std::string name = FrameWriter::frameName(i, 5);
    EXPECT_EQ(readBytes(one / name), readBytes(three / name)) << name;
  }
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(three);
}

TEST(FrameWriter, NoWriteDropsFramesAndTouchesNothing) {
  const auto dir = freshDirectory("none");
  auto writer = FrameWriter::create(options(dir, 3, 0, 0, false));
  ASSERT_TRUE(writer.ok());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(writer->submit(i, testImage(i)).ok());
  const Image recycled = writer->takeRecycledImage();  // a buffer comes back for reuse
  EXPECT_EQ(recycled.pixels.size(), testImage(0).pixels.size());
  ASSERT_TRUE(writer->finish().ok());
  EXPECT_EQ(writer->timings().frames, 0);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(FrameWriter, DirectoryThatIsAFileIsAnError) {
  const auto path = freshDirectory("file");
  std::ofstream(path) << "not a directory";
  auto writer = FrameWriter::create(options(path, 1));
  ASSERT_FALSE(writer.ok());
  EXPECT_NE(writer.error().message.find(path.string()), std::string::npos)
      << writer.error().message;
  std::filesystem::remove(path);
}

TEST(FrameWriter, AnUnencodableFrameIsAnErrorNamingTheFile) {
  const auto dir = freshDirectory("bad");
  auto writer = FrameWriter::create(options(dir, 2, 1));
  ASSERT_TRUE(writer.ok());
  Image broken(4, 4, 3);
  broken.pixels.resize(5);  // inconsistent with its size
  ASSERT_TRUE(writer->submit(0, std::move(broken)).ok());
  auto finished = writer->finish();
  ASSERT_FALSE(finished.ok());
  EXPECT_NE(finished.error().message.find("frame_0000.png"), std::string::npos)
      << finished.error().message;
  EXPECT_FALSE(writer->submit(1, testImage(1)).ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "frame_0000.png"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dqanim::image
