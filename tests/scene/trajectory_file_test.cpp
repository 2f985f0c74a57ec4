#include "dqanim/scene/trajectory_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "dqanim/kinematics/homogeneous_matrix.hpp"
#include "support/kinematics_matchers.hpp"

namespace dqanim::scene {
namespace {

namespace fs = std::filesystem;
using Vec3 = Eigen::Vector3d;

Trajectory parsed(std::string_view text, TrajectoryFormat format = TrajectoryFormat::kTum,
                  const policy::Policy& policy = {}) {
  Result<Trajectory> result = parseTrajectory(text, format, "run.txt", policy);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
  if (!result.ok()) return Trajectory{};
  return std::move(result).value();
}

std::string errorOf(std::string_view text, TrajectoryFormat format = TrajectoryFormat::kTum,
                    const policy::Policy& policy = {}) {
  const Result<Trajectory> result = parseTrajectory(text, format, "run.txt", policy);
  EXPECT_FALSE(result.ok()) << text << " was accepted";
  if (result.ok()) return "";
  EXPECT_EQ(result.error().kind, ErrorKind::kBadInput);
  return result.error().message;
}

// `a` or −a (the same pose), whichever has the sign of `b`.
DualQuaterniond signedLike(const DualQuaterniond& a, const DualQuaterniond& b) {
  return a.primal().dot(b.primal()) < 0 ? -a : a;
}

std::string csvErrorOf(std::string_view text) { return errorOf(text, TrajectoryFormat::kCsv); }

// The rotation about z by `degrees`.
Quaterniond aboutZ(double degrees) {
  return Quaterniond::fromAxisAngle(Vec3::UnitZ(), degrees * std::numbers::pi / 180);
}

TEST(TrajectoryFile, TumRowsAreTimeTranslationAndAScalarLastQuaternion) {
  // qx qy qz qw = 0 0 sin 45° cos 45°: a quarter turn about z.
  const double s = std::sqrt(0.5);
  const Trajectory t = parsed(
      "# timestamp tx ty tz qx qy qz qw\n"
      "\n"
      "1305031102.1758 1 2 3 0 0 0 1\r\n"
      "  1305031102.2 \t-1 0.5 +2 0 0 " +
      std::to_string(s) + " " + std::to_string(s) + "\n   # a comment after blanks\n");
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.samples[0].time, 1305031102.1758);
  EXPECT_EQ(t.samples[1].time, 1305031102.2);
  EXPECT_DQ_NEAR(t.samples[0].pose,
                 DualQuaterniond::fromRotationTranslation(Quaterniond(), Vec3(1, 2, 3)), 0);
  EXPECT_DQ_NEAR(t.samples[1].pose,
                 DualQuaterniond::fromRotationTranslation(aboutZ(90), Vec3(-1, 0.5, 2)), 1e-15);
  EXPECT_TRUE(t.warnings.empty());
}

TEST(TrajectoryFile, TheLastLineNeedsNoNewline) {
  EXPECT_EQ(parsed("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1").samples.size(), 2u);
}

TEST(TrajectoryFile, QuaternionsWithinTheToleranceAreNormalizedSilently) {
  // 4 decimals, as the TUM RGB-D ground truth is written: ‖q‖ = 1.00005.
  const Trajectory t = parsed("0 0 0 0 0.6574 0.6126 -0.2949 -0.3248\n");
  const Quaterniond q = t.samples.at(0).pose.rotation();
  EXPECT_NEAR(q.coefficients().norm(), 1, 1e-15);
  EXPECT_QUAT_NEAR(q, Quaterniond(-0.3248, 0.6574, 0.6126, -0.2949).normalized(), 1e-15);
  EXPECT_TRUE(t.warnings.empty());
}

TEST(TrajectoryFile, QuaternionsBeyondTheToleranceAreRefused) {
  EXPECT_EQ(errorOf("0 0 0 0 0 0 0 1\n\n1 0 0 0 0 0 0 0.93\n"),
            "run.txt:3: quaternion norm 0.93 is off unit by more than 0.001");
  EXPECT_EQ(errorOf("0 0 0 0 0 0 0 1.0011\n"),
            "run.txt:1: quaternion norm 1.0011 is off unit by more than 0.001");
  EXPECT_EQ(errorOf("0 0 0 0 0 0 0 0\n"), "run.txt:1: the quaternion is zero, not a rotation");
  // Just within: 1 + 0.999e-3.
  EXPECT_EQ(parsed("0 0 0 0 0 0 0 1.000999\n").samples.size(), 1u);
}

TEST(TrajectoryFile, RowsWithTheWrongNumberOfNumbersAreRefused) {
  EXPECT_EQ(errorOf("0 0 0 0 0 0 0 1\n# c\n\n\n1 0 0 0 0 0 1\n"),
            "run.txt:5: expected 8 numbers (timestamp tx ty tz qx qy qz qw), found 7");
  EXPECT_EQ(errorOf("0 0 0 0 0 0 0 1 9 9\n"),
            "run.txt:1: expected 8 numbers (timestamp tx ty tz qx qy qz qw), found 10");
}

TEST(TrajectoryFile, FieldsThatAreNotFiniteNumbersAreRefused) {
  EXPECT_EQ(errorOf("0 0 nan 0 0 0 0 1\n"), "run.txt:1: ty 'nan' is not a finite number");
  EXPECT_EQ(errorOf("0 0 0 0 0 0 0 inf\n"), "run.txt:1: qw 'inf' is not a finite number");
  EXPECT_EQ(errorOf("0 0 0 0 0 0 0 1x\n"), "run.txt:1: qw '1x' is not a number");
  EXPECT_EQ(errorOf("0,0 0 0 0 0 0 0 1\n"),
            "run.txt:1: timestamp '0,0' is not a number (TUM separates numbers by spaces; is this "
            "a CSV file?)");
  EXPECT_EQ(errorOf("a 0 0 0 0 0 0 1\n"), "run.txt:1: timestamp 'a' is not a number");
  EXPECT_EQ(errorOf("1e999 0 0 0 0 0 0 1\n"),
            "run.txt:1: timestamp '1e999' is beyond the range of a double");
  EXPECT_EQ(errorOf("0 1e19 0 0 0 0 0 1\n"),
            "run.txt:1: the translation (1e+19, 0, 0) is out of range: coordinates must lie "
            "within ±1e+18");
}

TEST(TrajectoryFile, UnsortedAndRepeatedTimesAreRefused) {
  EXPECT_EQ(errorOf("3.4 0 0 0 0 0 0 1\n3.2 0 0 0 0 0 0 1\n"),
            "run.txt:2: time 3.2 is not after the previous row's 3.4 (rows must be sorted by "
            "time)");
  EXPECT_EQ(errorOf("3.4 0 0 0 0 0 0 1\n3.4 1 0 0 0 0 0 1\n"),
            "run.txt:2: time 3.4 repeats the previous row's (rows must have distinct times)");
}

TEST(TrajectoryFile, AFileWithoutRowsIsRefused) {
  EXPECT_EQ(errorOf(""), "run.txt: no poses: the file has no data rows (0 lines)");
  EXPECT_EQ(errorOf("# only\n# comments\n\n"),
            "run.txt: no poses: the file has no data rows (3 lines)");
  EXPECT_EQ(csvErrorOf("t,x,y,z,qw,qx,qy,qz\n"),
            "run.txt: no poses: the file has no data rows (1 line)");
  EXPECT_EQ(csvErrorOf("\n# nothing\n"),
            "run.txt: no header: a CSV trajectory file starts with a header row naming its "
            "columns (t,x,y,z,qw,qx,qy,qz)");
}

TEST(TrajectoryFile, CsvColumnsAreNamedInAnyOrderAndCase) {
  const Trajectory t = parsed(
      "# exported\n"
      " QW , qx,qy,qz,X,Y,Z,Time,frame\n"
      "1,0,0,0,1,2,3,0.5,12\n"
      "0,0,0,1,4,5,6,1.5,13\n",
      TrajectoryFormat::kCsv);
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.samples[0].time, 0.5);
  EXPECT_DQ_NEAR(t.samples[0].pose,
                 DualQuaterniond::fromRotationTranslation(Quaterniond(), Vec3(1, 2, 3)), 0);
  EXPECT_DQ_NEAR(t.samples[1].pose,
                 DualQuaterniond::fromRotationTranslation(Quaterniond(0, 0, 0, 1), Vec3(4, 5, 6)),
                 0);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_EQ(t.warnings[0], "run.txt: column 'frame' is not used");
}

// Each column's name was searched among the names before it: 4·10^5 columns took minutes before
// the header was judged. Names are now hashed; a repeated name at the end is found at once, and
// the warning about unused columns lists 20 of them.
TEST(TrajectoryFile, RegressionAHeaderOf400000ColumnsIsJudgedInLinearTime) {
  std::string header = "t,x,y,z,qw,qx,qy,qz";
  for (int i = 0; i < 400000; ++i) header += ",c" + std::to_string(i);
  EXPECT_EQ(csvErrorOf(header + ",c7\n"), "run.txt:1: the header names the column 'c7' twice");
  std::string row = "\n0,0,0,0,1,0,0,0";
  for (int i = 0; i < 400000; ++i) row += ",0";
  Result<Trajectory> read =
      parseTrajectory(header + row + "\n", TrajectoryFormat::kCsv, "run.txt", {});
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read->warnings.size(), 1u);
  EXPECT_NE(read->warnings[0].find("'c19' and 399980 more are not used"), std::string::npos)
      << read->warnings[0].substr(0, 300);
}

TEST(TrajectoryFile, SpreadsheetCsvWithAByteOrderMarkAndQuotedNamesReads) {
  const Trajectory t = parsed(
      "\xEF\xBB\xBF\"t\",\"x\",\"y\",\"z\",\"qw\",\"qx\",\"qy\",\"qz\"\r\n0,1,2,3,1,0,0,0\r\n",
      TrajectoryFormat::kCsv);
  ASSERT_EQ(t.samples.size(), 1u);
  EXPECT_EQ(t.samples[0].pose.translation(), Vec3(1, 2, 3));
}

TEST(TrajectoryFile, CsvMatrixRowsAreRowMajorGraphicsMatrices) {
  const DualQuaterniond pose = DualQuaterniond::fromRotationTranslation(
      Quaterniond::fromAxisAngle(Vec3(1, 2, 3).normalized(), 2.5), Vec3(-4, 5, 0.25));
  const Eigen::Matrix4d m = toGraphicsMatrix(pose);
  std::string header = "t";
  std::string row = "2";
  std::string row12 = "3";
  for (int k = 0; k < 16; ++k) {
    char number[32];
    std::snprintf(number, sizeof number, "%.17g", m(k / 4, k % 4));
    header += ",";
    header += trajectoryMatrixColumns()[static_cast<std::size_t>(k)];
    row += ",";
    row += number;
    if (k < 12) {
      row12 += ",";
      row12 += number;
    }
  }
  const Trajectory t = parsed(header + "\n" + row + "\n", TrajectoryFormat::kCsv);
  ASSERT_EQ(t.samples.size(), 1u);
  EXPECT_DQ_NEAR(signedLike(t.samples[0].pose, pose), pose, 1e-15);
  // The last row may be left out.
  std::string header12 = "t";
  for (int k = 0; k < 12; ++k) {
    header12 += ",";
    header12 += trajectoryMatrixColumns()[static_cast<std::size_t>(k)];
  }
  EXPECT_EQ(parsed(header12 + "\n" + row12 + "\n", TrajectoryFormat::kCsv).samples.size(), 1u);
}

TEST(TrajectoryFile, CsvMatricesThatAreNotRigidAreRefused) {
  const std::string header = "t,m00,m01,m02,m03,m10,m11,m12,m13,m20,m21,m22,m23,m30,m31,m32,m33\n";
  EXPECT_EQ(csvErrorOf(header + "0,1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,2\n"),
            "run.txt:2: the matrix's last row (0, 0, 0, 2) is not 0 0 0 1: not a rigid transform");
  EXPECT_EQ(csvErrorOf(header + "0,1,0,0,0,0,1,0,0,0,0,-1,0,0,0,0,1\n"),
            "run.txt:2: the 3×3 block is not a rotation: its determinant is -1 (a reflection)");
  EXPECT_EQ(csvErrorOf(header + "0,1.01,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1\n"),
            "run.txt:2: the 3×3 block is not a rotation: max |RᵀR − I| = 0.0201 is above 1e-06");
}

TEST(TrajectoryFile, CsvHeadersMustNameATimeAndACompletePose) {
  // Issue 26: the message named 't' alone, not its aliases nor the columns there are.
  EXPECT_EQ(csvErrorOf("x,y,z,qw,qx,qy,qz\n"),
            "run.txt:1: the header has no time column ('t', 'time' or 'timestamp') among 'x', "
            "'y', 'z', 'qw', 'qx', 'qy', 'qz': a CSV trajectory header names the columns "
            "t,x,y,z,qw,qx,qy,qz or t,m00,m01,…,m23 (a 4×4 row-major matrix, m30…m33 optional)");
  EXPECT_EQ(csvErrorOf("t,x,y,qw,qx,qz\n"),
            "run.txt:1: the header lacks the columns 'z', 'qy': a CSV trajectory header names the "
            "columns t,x,y,z,qw,qx,qy,qz or t,m00,m01,…,m23 (a 4×4 row-major matrix, m30…m33 "
            "optional)");
  EXPECT_EQ(csvErrorOf("t,x,y,z,qw,qx,qy,qz,X\n"),
            "run.txt:1: the header names the column 'x' twice");
  EXPECT_EQ(csvErrorOf("t,time,x,y,z,qw,qx,qy,qz\n"),
            "run.txt:1: the header has more than one time column (t, time, timestamp)");
  EXPECT_EQ(csvErrorOf("t,x,y,z,qw,qx,qy,qz,m00\n"),
            "run.txt:1: the header names both quaternion (qw…) and matrix (m00…) columns: give "
            "one");
  EXPECT_EQ(csvErrorOf("t,x,,z\n"), "run.txt:1: the header has an empty column name");
}

TEST(TrajectoryFile, ASemicolonSeparatedCsvIsRefusedNamingItsSeparator) {
  // Issue 26: "no time column 't'" for t;x;y;z;qw;qx;qy;qz.
  EXPECT_EQ(csvErrorOf("t;x;y;z;qw;qx;qy;qz\n0;0;0;0;1;0;0;0\n"),
            "run.txt:1: the header is one column holding semicolons (';'): the columns seem to be "
            "separated by semicolons (';'), but a CSV trajectory separates them by commas (write "
            "the file with ',' as the separator and '.' as the decimal point)");
  EXPECT_EQ(csvErrorOf("t\tx\ty\tz\tqw\tqx\tqy\tqz\n"),
            "run.txt:1: the header is one column holding tabs: the columns seem to be separated "
            "by tabs, but a CSV trajectory separates them by commas (write the file with ',' as "
            "the separator and '.' as the decimal point)");
}

TEST(TrajectoryFile, AHeaderlessCsvIsRefusedAsHavingNoHeaderRow) {
  // Issue 26: "the header names the column '0' twice".
  EXPECT_EQ(csvErrorOf("0,0,0,0,1,0,0,0\n1,1,0,0,1,0,0,0\n"),
            "run.txt:1: the first line holds numbers, not column names: the file seems to have "
            "no header row; add one naming the columns, such as t,x,y,z,qw,qx,qy,qz");
  EXPECT_EQ(csvErrorOf("0.5,+1,-2e3\n"),
            "run.txt:1: the first line holds numbers, not column names: the file seems to have "
            "no header row; add one naming the columns, such as t,x,y,z,qw,qx,qy,qz");
}

TEST(TrajectoryFile, CsvRowsHaveTheHeadersFieldCount) {
  EXPECT_EQ(csvErrorOf("t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0\n"),
            "run.txt:2: expected 8 fields (as the header), found 7");
  EXPECT_EQ(csvErrorOf("t,x,y,z,qw,qx,qy,qz\n0,0,,0,1,0,0,0\n"), "run.txt:2: the y field is empty");
  EXPECT_EQ(csvErrorOf("t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n0,0,0,0,1,0,0,0\n"),
            "run.txt:3: time 0 repeats the previous row's (rows must have distinct times)");
}

TEST(TrajectoryFile, TheRowCountIsBoundedByThePolicy) {
  policy::Policy policy;
  policy.set(policy::Limit::kTrajectoryRows, 2);
  EXPECT_EQ(
      parsed("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n", TrajectoryFormat::kTum, policy).samples.size(),
      2u);
  EXPECT_EQ(errorOf("0 0 0 0 0 0 0 1\n# c\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n3 0 0 0 0 0 0 1\n",
                    TrajectoryFormat::kTum, policy),
            "run.txt: the file is 4 rows, above the limit of 2 "
            "(trajectory_rows); raise it with DQANIM_POLICY or DQANIM_LIMIT_TRAJECTORY_ROWS "
            "(docs/robustness.md, \"Resource policy\")");
}

class TrajectoryFileOnDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("dqanim_trajectory_file_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(TrajectoryFileOnDisk, MessagesNameTheFileByItsDisplayName) {
  const fs::path path = write("a.tum", "0 0 0 0 0 0 0 1\n1 0 0\n");
  const Result<Trajectory> bad = readTrajectoryFile(path, TrajectoryFormat::kTum, "data/a.tum");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message,
            "data/a.tum:2: expected 8 numbers (timestamp tx ty tz qx qy qz qw), found 3");
  const Result<Trajectory> missing =
      readTrajectoryFile(dir_ / "none.tum", TrajectoryFormat::kTum, "none.tum");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "none.tum: cannot open: No such file or directory");
  EXPECT_EQ(missing.error().kind, ErrorKind::kBadInput);
}

TEST_F(TrajectoryFileOnDisk, TheFileSizeIsBoundedByThePolicy) {
  const fs::path path = write("a.tum", "0 0 0 0 0 0 0 1\n");
  policy::Policy policy;
  policy.set(policy::Limit::kTrajectoryFileBytes, 10);
  const Result<Trajectory> big = readTrajectoryFile(path, TrajectoryFormat::kTum, "a.tum", policy);
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error().message,
            "a.tum: the file is 16 bytes, above the limit of 10 (trajectory_file_bytes); raise "
            "it with DQANIM_POLICY or DQANIM_LIMIT_TRAJECTORY_FILE_BYTES (docs/robustness.md, "
            "\"Resource policy\")");
  policy.set(policy::Limit::kTrajectoryFileBytes, 16);
  EXPECT_TRUE(readTrajectoryFile(path, TrajectoryFormat::kTum, "a.tum", policy).ok());
}

}  // namespace
}  // namespace dqanim::scene
