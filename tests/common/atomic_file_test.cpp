// Tests of common/atomic_file.hpp: the content arrives complete, and no failure leaves a partial
// file or a stray temporary behind.
#include "dqanim/common/atomic_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include "support/scratch_dir.hpp"

namespace dqanim {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::vector<std::uint8_t> someBytes(std::size_t n) {
  std::vector<std::uint8_t> bytes(n);
  for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<std::uint8_t>(i * 7 + 3);
  return bytes;
}

TEST(AtomicTemporaryName, ReadsTheDestinationAndThePid) {
  const auto name = parseAtomicTemporaryName(".robot.urdf.4242.17.tmp");
  ASSERT_TRUE(name.has_value());
  EXPECT_EQ(name->destination, "robot.urdf");
  EXPECT_EQ(name->pid, 4242);
  for (const char* other : {"robot.urdf.4242.17.tmp", ".robot.urdf.42a.17.tmp", ".4242.17.tmp",
                            ".robot.urdf.4242.tmp", ".robot.urdf.4242.17.tmpx", ".x..1.tmp"}) {
    EXPECT_FALSE(parseAtomicTemporaryName(other).has_value()) << other;
  }
}

TEST(RemoveStaleAtomicTemporaries, RemovesOnlyThoseOfGoneProcessesForTheNamesGiven) {
  test::ScratchDir dir;
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a process that is gone
  const std::string gone = std::to_string(child), live = std::to_string(getppid());
  for (const std::string& name : {".a.png." + gone + ".0.tmp", ".a.png." + live + ".0.tmp",
                                  ".b.png." + gone + ".1.tmp", std::string("a.png")}) {
    test::writeBytes(dir / name, {1});
  }
  const auto removed = removeStaleAtomicTemporaries(
      dir.path(), [](const std::string& destination) { return destination == "a.png"; });
  ASSERT_TRUE(removed.ok());
  EXPECT_EQ(*removed, 1);
  EXPECT_EQ(test::directoryEntries(dir.path()),
            (std::vector<std::string>{".a.png." + live + ".0.tmp", ".b.png." + gone + ".1.tmp",
                                      "a.png"}));
  EXPECT_EQ(*removeStaleTemporariesOf(dir / "b.png"), 1);
}

TEST(WriteFileAtomically, WritesTheBytesAndLeavesNoTemporary) {
  test::ScratchDir dir;
  const auto bytes = someBytes(100000);
  ASSERT_TRUE(writeFileAtomically(dir / "out.bin", bytes).ok());
  EXPECT_EQ(test::readBytes(dir / "out.bin"), bytes);
  EXPECT_EQ(test::directoryEntries(dir.path()), std::vector<std::string>{"out.bin"});
}

TEST(WriteFileAtomically, ReplacesAnExistingFile) {
  test::ScratchDir dir;
  test::writeBytes(dir / "out.bin", someBytes(10));
  const auto bytes = someBytes(3);
  ASSERT_TRUE(writeFileAtomically(dir / "out.bin", bytes).ok());
  EXPECT_EQ(test::readBytes(dir / "out.bin"), bytes);
}

TEST(WriteFileAtomically, WritesAnEmptyFile) {
  test::ScratchDir dir;
  ASSERT_TRUE(writeFileAtomically(dir / "empty", {}).ok());
  EXPECT_TRUE(std::filesystem::exists(dir / "empty"));
  EXPECT_EQ(std::filesystem::file_size(dir / "empty"), 0u);
}

TEST(WriteFileAtomically, MissingDirectoryIsAnErrorNamingThePath) {
  test::ScratchDir dir;
  const auto path = dir / "no" / "out.bin";
  const auto result = writeFileAtomically(path, someBytes(5));
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.error().message, StartsWith("cannot write " + path.string() + ": "));
  EXPECT_THAT(result.error().message, HasSubstr("No such file or directory"));
  EXPECT_TRUE(test::directoryEntries(dir.path()).empty());
}

TEST(WriteFileAtomically, ParentThatIsAFileIsAnError) {
  test::ScratchDir dir;
  test::writeBytes(dir / "file", someBytes(1));
  const auto result = writeFileAtomically(dir / "file" / "out.bin", someBytes(5));
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.error().message, HasSubstr("Not a directory"));
}

TEST(WriteFileAtomically, ReadOnlyDirectoryLeavesNothing) {
  // Permission bits do not stop root, so under root the write runs in a child process that has
  // dropped to user and group 65534 (nobody). The child reports through its exit status:
  // 0 = refused with "Permission denied", 1 = wrongly succeeded, 2 = other message, 3 = setup.
  test::ScratchDir dir;
  std::filesystem::permissions(
      dir.path(), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec |
                      std::filesystem::perms::others_read | std::filesystem::perms::others_exec);
  auto attempt = [&]() -> int {
    const auto result = writeFileAtomically(dir / "out.bin", someBytes(5));
    if (result.ok()) return 1;
    return result.error().message.find("Permission denied") != std::string::npos ? 0 : 2;
  };
  int outcome = -1;
  if (::geteuid() == 0) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
      ::_exit(attempt());
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    outcome = WEXITSTATUS(status);
  } else {
    outcome = attempt();
  }
  EXPECT_EQ(outcome, 0) << "0 = refused with Permission denied, 1 = succeeded, 2 = other error, "
                           "3 = could not drop privileges";
  EXPECT_TRUE(test::directoryEntries(dir.path()).empty());
}

TEST(WriteFileAtomically, FailedRenameRemovesTheTemporaryAndKeepsTheTarget) {
  // The destination is a non-empty directory: rename(2) fails (EISDIR) after the data was
  // written to the temporary file.
  test::ScratchDir dir;
  std::filesystem::create_directory(dir / "target");
  test::writeBytes(dir / "target" / "inside", someBytes(4));
  const auto result = writeFileAtomically(dir / "target", someBytes(5));
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.error().message, HasSubstr("renaming"));
  EXPECT_THAT(result.error().message, HasSubstr("Is a directory"));
  EXPECT_EQ(test::directoryEntries(dir.path()), std::vector<std::string>{"target"});
  EXPECT_EQ(test::directoryEntries(dir / "target"), std::vector<std::string>{"inside"});
}

TEST(WriteFileAtomically, FailedWriteLeavesNoPartialFileAndKeepsTheOldContent) {
  // A file-size limit of 1000 bytes makes write(2) fail with EFBIG part-way (this works for root
  // too); SIGXFSZ is ignored so that the process survives.
  test::ScratchDir dir;
  const auto old_content = someBytes(10);
  test::writeBytes(dir / "out.bin", old_content);
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ASSERT_EQ(::sigaction(SIGXFSZ, &ignore, &previous), 0);
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit limited = saved;
  limited.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  const auto result = writeFileAtomically(dir / "out.bin", someBytes(5000));
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::sigaction(SIGXFSZ, &previous, nullptr);
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.error().message, HasSubstr("File too large"));
  EXPECT_EQ(test::directoryEntries(dir.path()), std::vector<std::string>{"out.bin"});
  EXPECT_EQ(test::readBytes(dir / "out.bin"), old_content);
}

TEST(WriteFileAtomically, InjectedFullDiskLeavesNoTemporaryAndKeepsTheOldContent) {
  // The test seam: the first write(2) writes part of the bytes, the next fails with ENOSPC.
  test::ScratchDir dir;
  const auto old_content = someBytes(10);
  test::writeBytes(dir / "out.bin", old_content);
  int calls = 0;
  std::filesystem::path seen;
  const WriteCall full = [&](const std::filesystem::path& destination, int fd, const void* data,
                             std::size_t size) -> ssize_t {
    seen = destination;
    if (calls++ == 0) return ::write(fd, data, size / 3);
    errno = ENOSPC;
    return -1;
  };
  const auto result = writeFileAtomically(dir / "out.bin", someBytes(5000), full);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(seen, dir / "out.bin");
  EXPECT_THAT(result.error().message, StartsWith("cannot write " + (dir / "out.bin").string()));
  EXPECT_THAT(result.error().message, HasSubstr("No space left on device"));
  EXPECT_EQ(test::directoryEntries(dir.path()), std::vector<std::string>{"out.bin"});
  EXPECT_EQ(test::readBytes(dir / "out.bin"), old_content);
}

TEST(WriteFileAtomically, EmptyPathIsAnError) {
  const auto result = writeFileAtomically("", someBytes(1));
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(result.error().message, HasSubstr("the path is empty"));
}

TEST(WriteFileAtomically, RelativePathInTheCurrentDirectory) {
  test::ScratchDir dir;
  const auto previous = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  const auto result = writeFileAtomically("here.bin", someBytes(3));
  std::filesystem::current_path(previous);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(test::readBytes(dir / "here.bin"), someBytes(3));
}

}  // namespace
}  // namespace dqanim
