// Tests of common/regular_file.hpp: openRegularFile() opens regular files only, never waits on a
// FIFO and says what any other path is; UniqueFd owns its descriptor; FileReader reads lines
// (without "\n" or "\r\n", truncated at a length), bytes and skips across its 64 KiB buffer.
#include "dqanim/common/regular_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <future>
#include <optional>
#include <string>

#include "support/scratch_dir.hpp"

namespace dqanim {
namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& path, const std::string& text) {
  test::writeBytes(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

bool isOpen(int fd) { return ::fcntl(fd, F_GETFD) != -1; }

TEST(OpenRegularFile, OpensARegularFileWithItsSize) {
  test::ScratchDir dir;
  writeText(dir / "mesh.obj", "v 0 0 0\n");
  Result<RegularFile> file = openRegularFile(dir / "mesh.obj");
  ASSERT_TRUE(file.ok()) << file.error().message;
  EXPECT_EQ(file->size, 8u);
  char bytes[8];
  EXPECT_EQ(::read(file->fd.get(), bytes, sizeof bytes), 8);
  EXPECT_EQ(std::string(bytes, 8), "v 0 0 0\n");
}

TEST(OpenRegularFile, FollowsSymbolicLinks) {
  test::ScratchDir dir;
  writeText(dir / "target", "abc");
  fs::create_symlink(dir / "target", dir / "link");
  const Result<RegularFile> file = openRegularFile(dir / "link");
  ASSERT_TRUE(file.ok()) << file.error().message;
  EXPECT_EQ(file->size, 3u);
}

TEST(OpenRegularFile, SaysWhatAPathThatIsNoRegularFileIs) {
  test::ScratchDir dir;
  writeText(dir / "file", "");
  fs::create_directory(dir / "sub");
  fs::create_symlink(dir / "loop_a", dir / "loop_b");
  fs::create_symlink(dir / "loop_b", dir / "loop_a");
  const auto reason = [](const fs::path& path) {
    const Result<RegularFile> file = openRegularFile(path);
    return file.ok() ? std::string("opened") : file.error().message;
  };
  EXPECT_EQ(reason(dir / "missing"), kMissingFileReason);
  EXPECT_EQ(reason(dir / "missing"), "does not exist");
  EXPECT_EQ(reason(dir / "file" / "below"), "does not exist (a parent is not a directory)");
  EXPECT_EQ(reason(dir / "sub"), "is not a regular file (it is a directory)");
  EXPECT_EQ(reason(dir / "loop_a"), "is a symbolic link loop (its path cannot be resolved)");
  EXPECT_EQ(reason("/dev/null"), "is not a regular file (it is a character device)");
}

TEST(OpenRegularFile, AFifoWithoutAWriterIsRefusedAtOnce) {
  test::ScratchDir dir;
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto open = std::async(std::launch::async, [&] { return openRegularFile(fifo); });
  if (open.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    ADD_FAILURE() << "openRegularFile() waits for a writer of the FIFO";
    const int writer = ::open(fifo.c_str(), O_WRONLY);  // lets the waiting open() return
    if (writer >= 0) ::close(writer);
  }
  const Result<RegularFile> file = open.get();
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.error().message, "is not a regular file (it is a FIFO)");
}

TEST(OpenRegularFile, ASocketIsNamed) {
  test::ScratchDir dir;
  const fs::path path = dir / "s";
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.string().size(), sizeof address.sun_path);
  std::strcpy(address.sun_path, path.c_str());
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(s, 0);
  ASSERT_EQ(::bind(s, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  const Result<RegularFile> file = openRegularFile(path);
  ::close(s);
  ASSERT_FALSE(file.ok());
  // open(2) of a socket fails (ENXIO) before fstat() could say what it is.
  EXPECT_EQ(file.error().message, "is not a regular file (it is a socket)");
}

TEST(DescribeFileType, NamesEveryKind) {
  EXPECT_EQ(describeFileType(S_IFIFO | 0644), "a FIFO");
  EXPECT_EQ(describeFileType(S_IFDIR | 0755), "a directory");
  EXPECT_EQ(describeFileType(S_IFCHR), "a character device");
  EXPECT_EQ(describeFileType(S_IFBLK), "a block device");
  EXPECT_EQ(describeFileType(S_IFSOCK), "a socket");
  EXPECT_EQ(describeFileType(S_IFLNK), "a symbolic link");
  EXPECT_EQ(describeFileType(S_IFREG), "not a regular file");  // never asked for one
}

TEST(UniqueFd, ClosesItsDescriptorAndGivesItUpOnRelease) {
  int fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  { UniqueFd owner(fd); }
  EXPECT_FALSE(isOpen(fd)) << "the destructor left it open";

  fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  {
    UniqueFd owner(fd);
    EXPECT_EQ(owner.release(), fd);
    EXPECT_EQ(owner.get(), -1);
  }
  EXPECT_TRUE(isOpen(fd)) << "a released descriptor was closed";
  ::close(fd);
}

TEST(UniqueFd, MovingTransfersOwnershipAndAssignmentClosesTheOldOne) {
  const int a = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const int b = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  UniqueFd first(a);
  UniqueFd second(std::move(first));
  EXPECT_EQ(first.get(), -1);  // a moved-from UniqueFd is empty
  EXPECT_EQ(second.get(), a);
  UniqueFd third(b);
  third = std::move(second);
  EXPECT_FALSE(isOpen(b)) << "assignment left the replaced descriptor open";
  EXPECT_EQ(third.get(), a);
  EXPECT_TRUE(isOpen(a));
}

/// A FileReader over the content `text` of a scratch file.
class FileReaderTest : public ::testing::Test {
 protected:
  FileReader& open(const std::string& text) {
    writeText(dir_ / "f", text);
    fd_ = UniqueFd(::open((dir_ / "f").c_str(), O_RDONLY | O_CLOEXEC));
    EXPECT_GE(fd_.get(), 0);
    reader_.emplace(fd_.get());
    return *reader_;
  }

 private:
  test::ScratchDir dir_;
  UniqueFd fd_;
  std::optional<FileReader> reader_;
};

TEST_F(FileReaderTest, LinesWithoutTheirNewlineOrCarriageReturn) {
  FileReader& reader = open("one\r\ntwo\n\nlast");
  std::string line;
  ASSERT_TRUE(reader.readLine(line, 100));
  EXPECT_EQ(line, "one");
  ASSERT_TRUE(reader.readLine(line, 100));
  EXPECT_EQ(line, "two");
  ASSERT_TRUE(reader.readLine(line, 100));
  EXPECT_EQ(line, "");
  ASSERT_TRUE(reader.readLine(line, 100));
  EXPECT_EQ(line, "last");  // no '\n' at the end
  EXPECT_FALSE(reader.readLine(line, 100));
  EXPECT_FALSE(reader.failed());
}

TEST_F(FileReaderTest, ALongLineIsTruncatedAndTheRestSkipped) {
  FileReader& reader = open("abcdefgh\nnext\n");
  std::string line;
  bool truncated = false;
  ASSERT_TRUE(reader.readLine(line, 3, &truncated));
  EXPECT_EQ(line, "abc");
  EXPECT_TRUE(truncated);
  ASSERT_TRUE(reader.readLine(line, 3, &truncated));
  EXPECT_EQ(line, "nex");
  EXPECT_TRUE(truncated);
  FileReader& again = open("abc\n");
  ASSERT_TRUE(again.readLine(line, 3, &truncated));
  EXPECT_EQ(line, "abc");
  EXPECT_FALSE(truncated) << "a line of exactly the length is whole";
}

TEST_F(FileReaderTest, ALineAcrossTheBufferBoundaryIsWhole) {
  const std::string first(100000, 'x');  // longer than the 64 KiB buffer
  FileReader& reader = open(first + "\nsecond\n");
  std::string line;
  ASSERT_TRUE(reader.readLine(line, 1 << 20));
  EXPECT_EQ(line, first);
  ASSERT_TRUE(reader.readLine(line, 1 << 20));
  EXPECT_EQ(line, "second");
  EXPECT_EQ(reader.offset(), first.size() + 8);
}

TEST_F(FileReaderTest, BytesAndTheEnd) {
  FileReader& reader = open("ABCDE");
  EXPECT_EQ(reader.get(), 'A');
  char out[3];
  ASSERT_TRUE(reader.read(out, 3));
  EXPECT_EQ(std::string(out, 3), "BCD");
  EXPECT_EQ(reader.offset(), 4u);
  EXPECT_FALSE(reader.read(out, 2)) << "only one byte is left";
  EXPECT_EQ(reader.get(), -1);
  EXPECT_FALSE(reader.failed());
}

TEST_F(FileReaderTest, SkipCountsWhatWasThereWithinAndBeyondTheBuffer) {
  std::string text(200000, '.');
  text[1000] = 'a';
  text[150000] = 'b';
  FileReader& reader = open(text);
  EXPECT_EQ(reader.get(), '.');  // fills the buffer
  EXPECT_EQ(reader.skip(999), 999u);
  EXPECT_EQ(reader.get(), 'a');
  EXPECT_EQ(reader.skip(150000 - 1001), 150000u - 1001);  // past the buffer: a seek
  EXPECT_EQ(reader.offset(), 150000u);
  EXPECT_EQ(reader.get(), 'b');
  EXPECT_EQ(reader.skip(1000000), 200000u - 150001) << "never past the end";
  EXPECT_EQ(reader.offset(), 200000u);
  EXPECT_EQ(reader.get(), -1);
}

TEST(FileReader, AReadErrorIsNotTheEnd) {
  test::ScratchDir dir;
  const UniqueFd fd(::open((dir / "w").c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600));
  ASSERT_GE(fd.get(), 0);
  FileReader reader(fd.get());
  EXPECT_EQ(reader.get(), -1);
  EXPECT_TRUE(reader.failed());
}

}  // namespace
}  // namespace dqanim
