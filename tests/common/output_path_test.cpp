// Tests of common/output_path.hpp: identity through symbolic links and hard links, containment,
// and the output-directory check's message for each way a path can be in the way.
#include "dqanim/common/output_path.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "support/scratch_dir.hpp"

namespace dqanim {
namespace {

namespace fs = std::filesystem;

class OutputPathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_ / "sub");
    test::writeBytes(dir_ / "file.png", {1, 2, 3});
  }
  std::string error(const Result<void>& r) { return r ? std::string("(ok)") : r.error().message; }
  test::ScratchDir dir_;
};

TEST_F(OutputPathTest, SameFileFollowsLinksAndNormalizes) {
  fs::create_symlink(dir_ / "file.png", dir_ / "link.png");
  fs::create_hard_link(dir_ / "file.png", dir_ / "hard.png");
  EXPECT_TRUE(sameFile(dir_ / "file.png", dir_ / "link.png"));
  EXPECT_TRUE(sameFile(dir_ / "file.png", dir_ / "hard.png"));
  EXPECT_TRUE(sameFile(dir_ / "file.png", dir_ / "sub" / ".." / "file.png"));
  EXPECT_FALSE(sameFile(dir_ / "file.png", dir_ / "sub"));
  // Paths that do not exist are compared as normal absolute paths.
  EXPECT_TRUE(sameFile(dir_ / "new.png", dir_ / "sub" / ".." / "new.png"));
  EXPECT_FALSE(sameFile(dir_ / "new.png", dir_ / "file.png"));
  // Through a linked directory.
  fs::create_directory_symlink(dir_ / "sub", dir_ / "sublink");
  test::writeBytes(dir_ / "sub" / "a.png", {1});
  EXPECT_TRUE(sameFile(dir_ / "sublink" / "a.png", dir_ / "sub" / "a.png"));
  EXPECT_TRUE(sameFile(dir_ / "sublink" / "b.png", dir_ / "sub" / "b.png"));
}

TEST_F(OutputPathTest, AnOutputIsCheckedAgainstTheInputsThroughLinksAndALinkedFolder) {
  fs::create_symlink(dir_ / "file.png", dir_ / "link.png");
  fs::create_hard_link(dir_ / "file.png", dir_ / "hard.png");
  fs::create_directory_symlink(dir_.path(), dir_ / "sub" / "up");
  const std::vector<InputFile> inputs = {{dir_ / "other.json", "the scene file"},
                                         {dir_ / "file.png", "the trajectory file of /bodies/0"}};
  for (const fs::path& output : {dir_ / "file.png", dir_ / "link.png", dir_ / "hard.png",
                                 dir_ / "sub" / "up" / "file.png"}) {
    EXPECT_EQ(error(checkOutputIsNoInput("-o", output, inputs)),
              "-o " + output.string() + ": is the trajectory file of /bodies/0 (" +
                  (dir_ / "file.png").string() + "); an output never replaces an input");
  }
  EXPECT_TRUE(checkOutputIsNoInput("-o", dir_ / "new.png", inputs).ok());
}

TEST_F(OutputPathTest, AnOutputFolderMustLieApartFromAnInputFolder) {
  fs::create_directories(dir_ / "goldens" / "cube");
  fs::create_directories(dir_ / "out");
  fs::create_directory_symlink(dir_ / "goldens" / "cube", dir_ / "out" / "cube");
  const InputFile goldens{dir_ / "goldens", "the golden folder"};
  EXPECT_EQ(error(checkOutputFolderApart("--out", dir_ / "out" / "cube", goldens)),
            "--out " + (dir_ / "out" / "cube").string() + ": lies in the golden folder (" +
                (dir_ / "goldens").string() + "); an output never replaces an input");
  EXPECT_EQ(error(checkOutputFolderApart("--out", dir_.path(), goldens)),
            "--out " + dir_.path().string() + ": is or contains the golden folder (" +
                (dir_ / "goldens").string() + "); an output never replaces an input");
  EXPECT_TRUE(checkOutputFolderApart("--out", dir_ / "out" / "sphere", goldens).ok());
  EXPECT_TRUE(checkOutputFolderApart("--out", "", goldens).ok());
}

TEST_F(OutputPathTest, AncestorsAreFoundThroughLinks) {
  fs::create_directories(dir_ / "sub" / "deep");
  fs::create_directory_symlink(dir_ / "sub", dir_ / "sublink");
  EXPECT_TRUE(isSameOrAncestor(dir_ / "sub", dir_ / "sub"));
  EXPECT_TRUE(isSameOrAncestor(dir_.path(), dir_ / "sub" / "deep"));
  EXPECT_TRUE(isSameOrAncestor(dir_ / "sublink", dir_ / "sub" / "deep"));
  EXPECT_TRUE(isSameOrAncestor(dir_ / "sub", dir_ / "sublink" / "deep"));
  EXPECT_FALSE(isSameOrAncestor(dir_ / "sub" / "deep", dir_ / "sub"));
  EXPECT_FALSE(isSameOrAncestor(dir_ / "missing", dir_ / "sub"));
}

TEST_F(OutputPathTest, OutputDirectoryMessagesNameWhatIsInTheWay) {
  EXPECT_TRUE(checkOutputDirectory(dir_ / "sub").ok());
  EXPECT_TRUE(checkOutputDirectory(dir_ / "new" / "deeper").ok());
  EXPECT_TRUE(checkOutputDirectory("relative_missing_dir").ok());
  const std::string file = (dir_ / "file.png").string();
  EXPECT_EQ(error(checkOutputDirectory(dir_ / "file.png")),
            file + ": exists and is not a directory");
  EXPECT_EQ(
      error(checkOutputDirectory(dir_ / "file.png" / "sub")),
      file + "/sub: cannot be created: " + file + " is not a directory (it is a regular file)");
  EXPECT_EQ(
      error(checkOutputDirectory(dir_ / "file.png" / "a" / "b")),
      file + "/a/b: cannot be created: " + file + " is not a directory (it is a regular file)");
  fs::create_symlink(dir_ / "nowhere", dir_ / "dangling");
  const std::string dangling = (dir_ / "dangling").string();
  EXPECT_EQ(error(checkOutputDirectory(dir_ / "dangling")),
            dangling + ": is a dangling symbolic link (to " + (dir_ / "nowhere").string() + ")");
  EXPECT_EQ(error(checkOutputDirectory(dir_ / "dangling" / "x")),
            dangling + "/x: cannot be created: " + dangling + " is a dangling symbolic link (to " +
                (dir_ / "nowhere").string() + ")");
  fs::create_symlink("loop", dir_ / "loop");
  EXPECT_EQ(error(checkOutputDirectory(dir_ / "loop")),
            (dir_ / "loop").string() + ": is a symbolic link loop");
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(error(checkOutputDirectory(dir_ / "fifo")),
            (dir_ / "fifo").string() + ": is not a directory (it is a FIFO)");
  fs::create_directory_symlink(dir_ / "sub", dir_ / "sublink");
  EXPECT_TRUE(checkOutputDirectory(dir_ / "sublink").ok());
  for (const fs::path& bad : {dir_ / "file.png", dir_ / "dangling", dir_ / "file.png" / "x"}) {
    const Result<void> r = checkOutputDirectory(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind, ErrorKind::kBadInput) << bad;
  }
}

TEST_F(OutputPathTest, OutputFileMayReplaceAFileOrALinkButNotADirectory) {
  EXPECT_TRUE(checkOutputFile(dir_ / "file.png").ok());
  EXPECT_TRUE(checkOutputFile(dir_ / "new" / "out.png").ok());
  EXPECT_TRUE(checkOutputFile("out.png").ok());
  fs::create_symlink(dir_ / "nowhere", dir_ / "dangling.png");
  EXPECT_TRUE(checkOutputFile(dir_ / "dangling.png").ok());
  EXPECT_EQ(error(checkOutputFile(dir_ / "sub")), (dir_ / "sub").string() + ": is a directory");
  const std::string file = (dir_ / "file.png").string();
  EXPECT_EQ(error(checkOutputFile(dir_ / "file.png" / "out.png")),
            file + "/out.png: cannot be written: " + file + ": exists and is not a directory");
}

}  // namespace
}  // namespace dqanim
