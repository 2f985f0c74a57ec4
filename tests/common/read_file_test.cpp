// Tests of common/read_file.hpp: the whole file up to the limit, and every refusal the header
// lists, word for word: a missing file, a directory, a FIFO (at once, without a writer), a device,
// a socket, a file over the limit; standard-input-like descriptors through readDescriptorBounded().
#include "dqanim/common/read_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <future>
#include <string>
#include <thread>

#include "support/scratch_dir.hpp"

namespace dqanim {
namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& path, const std::string& text) {
  test::writeBytes(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

TEST(ReadFileBounded, ReadsTheWholeFileBytesAsTheyAre) {
  test::ScratchDir dir;
  const char kText[] = "line 1\r\nline 2\0 after a NUL\xff";
  const std::string text(kText, sizeof kText - 1);
  writeText(dir / "a.json", text);
  const Result<std::string> r = readFileBounded(dir / "a.json", 1000, "a scene file");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(*r, text);
}

TEST(ReadFileBounded, AnEmptyFileIsEmptyText) {
  test::ScratchDir dir;
  writeText(dir / "empty", "");
  const Result<std::string> r = readFileBounded(dir / "empty", 0, "a scene file");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(*r, "");
}

TEST(ReadFileBounded, AFileOfExactlyTheLimitIsReadAndOneByteMoreIsRefused) {
  test::ScratchDir dir;
  writeText(dir / "ten", "0123456789");
  writeText(dir / "eleven", "0123456789A");
  const Result<std::string> at = readFileBounded(dir / "ten", 10, "a scene file");
  ASSERT_TRUE(at.ok()) << at.error().message;
  EXPECT_EQ(*at, "0123456789");
  const Result<std::string> over = readFileBounded(dir / "eleven", 10, "a scene file");
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.error().message, (dir / "eleven").string() +
                                      ": is larger than 10 bytes (11 bytes), the limit for a "
                                      "scene file");
}

TEST(ReadFileBounded, TheLimitIsNamedInWholeBinaryUnits) {
  test::ScratchDir dir;
  writeText(dir / "big.png", std::string((64 << 10) + 1, 'x'));
  const Result<std::string> r = readFileBounded(dir / "big.png", 64 << 10, "a PNG file");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, (dir / "big.png").string() +
                                   ": is larger than 64 KiB (65537 bytes), the limit for a "
                                   "PNG file");
}

TEST(ReadFileBounded, AMissingFileCannotBeOpened) {
  test::ScratchDir dir;
  const Result<std::string> r = readFileBounded(dir / "nothing.json", 1000, "a scene file");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            (dir / "nothing.json").string() + ": cannot open: No such file or directory");
}

TEST(ReadFileBounded, ADirectoryIsNotWhatTheCallerExpects) {
  test::ScratchDir dir;
  const Result<std::string> r = readFileBounded(dir.path(), 1000, "a scene file");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, dir.path().string() + ": is a directory, not a scene file");
}

TEST(ReadFileBounded, AFifoWithoutAWriterIsRefusedAtOnce) {
  test::ScratchDir dir;
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto read =
      std::async(std::launch::async, [&] { return readFileBounded(fifo, 1000, "a scene file"); });
  if (read.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    ADD_FAILURE() << "readFileBounded() waits for a writer of the FIFO";
    // Open the other end so that the waiting open() returns and the test can end.
    const int writer = ::open(fifo.c_str(), O_WRONLY);
    if (writer >= 0) ::close(writer);
  }
  const Result<std::string> r = read.get();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, fifo.string() + ": is not a regular file");
}

TEST(ReadFileBounded, ASocketIsNotARegularFile) {
  test::ScratchDir dir;
  const fs::path path = dir / "s";
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.string().size(), sizeof address.sun_path);
  std::strcpy(address.sun_path, path.c_str());
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(s, 0);
  ASSERT_EQ(::bind(s, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  const Result<std::string> r = readFileBounded(path, 1000, "a scene file");
  ::close(s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, path.string() + ": is not a regular file");
}

TEST(ReadFileBounded, ADeviceIsNotARegularFile) {
  // /dev/zero never ends: it must be refused by its type, not read up to the limit.
  const Result<std::string> r = readFileBounded("/dev/zero", 1 << 20, "a scene file");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "/dev/zero: is not a regular file");
}

/// A pipe whose write end receives `text` from a thread and is then closed.
class Pipe {
 public:
  explicit Pipe(std::string text) {
    if (::pipe(fds_) != 0) std::abort();
    writer_ = std::thread([this, text = std::move(text)] {
      std::size_t done = 0;
      while (done < text.size()) {
        const ssize_t n = ::write(fds_[1], text.data() + done, text.size() - done);
        if (n <= 0) break;  // the reader closed its end
        done += static_cast<std::size_t>(n);
      }
      ::close(fds_[1]);
    });
  }
  ~Pipe() {
    ::close(fds_[0]);  // unblocks a writer still writing
    writer_.join();
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  int readEnd() const { return fds_[0]; }

 private:
  int fds_[2] = {-1, -1};
  std::thread writer_;
};

TEST(ReadDescriptorBounded, ReadsAPipeToItsEndAndLeavesItOpen) {
  // More than the 64 KiB a pipe holds, so that the reads wait for the writer.
  const std::string text(200000, 'p');
  Pipe pipe(text);
  const Result<std::string> r = readDescriptorBounded(pipe.readEnd(), 1 << 20, "-", "input");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(*r, text);
  EXPECT_NE(::fcntl(pipe.readEnd(), F_GETFD), -1) << "the descriptor was closed";
}

TEST(ReadDescriptorBounded, MoreThanTheLimitIsRefusedWithTheName) {
  Pipe pipe(std::string(5000, 'p'));
  const Result<std::string> r =
      readDescriptorBounded(pipe.readEnd(), 4096, "standard input", "a factor input");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "standard input: is larger than 4 KiB, the limit for a factor input");
}

TEST(ReadDescriptorBounded, ExactlyTheLimitIsRead) {
  Pipe pipe(std::string(4096, 'p'));
  const Result<std::string> r =
      readDescriptorBounded(pipe.readEnd(), 4096, "standard input", "a factor input");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->size(), 4096u);
}

TEST(ReadDescriptorBounded, AReadErrorIsNamed) {
  // A descriptor opened for writing only cannot be read: read(2) fails with EBADF.
  test::ScratchDir dir;
  const int fd = ::open((dir / "w").c_str(), O_WRONLY | O_CREAT, 0600);
  ASSERT_GE(fd, 0);
  const Result<std::string> r = readDescriptorBounded(fd, 100, "out", "a scene file");
  ::close(fd);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "out: cannot read: Bad file descriptor");
}

}  // namespace
}  // namespace dqanim
