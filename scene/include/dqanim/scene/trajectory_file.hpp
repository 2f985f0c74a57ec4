#pragma once
/// \file
/// Trajectory files: recorded poses at times, one row each, read into keys for a KeyframeTrack
/// (keyframe_track.hpp). A scene's `"motion": {"type": "trajectory", "file": …}` reads its file
/// through here (docs/scene-format.md, "trajectory").
///
/// Two formats:
/// - **TUM** (the TUM RGB-D benchmark's, read by SLAM evaluation tools such as evo): one row per
///   pose, `timestamp tx ty tz qx qy qz qw`, separated by spaces or tabs; lines whose first
///   non-blank character is '#' are comments; blank lines are skipped. The quaternion is written
///   **scalar last** (qx qy qz qw); it becomes our scalar-first (qw, qx, qy, qz).
/// - **CSV** with a header row naming the columns (matched without regard to case or surrounding
///   blanks): a time column `t` (or `time`, `timestamp`) and either the pose columns
///   `x, y, z, qw, qx, qy, qz` (scalar named, so the order is free) or a 4×4 row-major graphics
///   matrix [R t; 0 0 0 1] `m00 m01 m02 m03 m10 … m23` with the last row `m30 … m33` optional
///   (checked when given). Other columns are ignored, with a warning naming them. '#' comment
///   lines and blank lines are skipped as in TUM. No quoting: double quotes around a header name
///   are removed, and a UTF-8 byte order mark before the header is skipped (spreadsheets write
///   both).
///
/// Each row's pose v ↦ R v + t becomes the unit dual quaternion R + (ε/2) T R. Rows keep the
/// quaternion sign of the file: the track's shortest_path flips the sign of a key whose primal
/// part points away from the previous one, so files that flip q ↦ −q between rows (common:
/// converters that keep qw ≥ 0) play smoothly.
///
/// Refused, with the message "FILE:LINE: what was wrong" (FILE the display name given):
/// - a row with the wrong number of numbers (TUM) or fields (CSV: as many as the header);
/// - a field that is not a number, or a number that is not finite ("nan", "inf");
/// - a time not after the previous row's (unsorted) or equal to it (repeated);
/// - a quaternion whose norm is off 1 by more than kTrajectoryUnitTolerance (within it, the
///   quaternion is normalized silently), a zero quaternion;
/// - a matrix whose 3×3 block is not a rotation or whose last row is not 0 0 0 1 within
///   kUnitTolerance (the tolerance of a scene's matrix4);
/// - a translation beyond ±kMaxPoseCoordinate;
/// - a CSV header without a time column or without a complete pose (the message lists what is
///   missing), with a column named twice, or with both a quaternion and a matrix;
/// - a file without rows ("FILE: no poses: …"), more rows than the policy's `trajectory_rows`,
///   a file larger than its `trajectory_file_bytes` (docs/robustness.md, "Resource policy").
///
/// Functions here never throw (except std::bad_alloc) and never print.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dqanim/common/result.hpp"
#include "dqanim/kinematics/keyframe_track.hpp"
#include "dqanim/policy/policy.hpp"

namespace dqanim::scene {

/// The layout of a trajectory file.
enum class TrajectoryFormat {
  kTum,  ///< `timestamp tx ty tz qx qy qz qw`, whitespace separated
  kCsv,  ///< comma separated, with a header naming the columns
};

/// How far a row's quaternion norm may be from 1: |‖q‖ − 1| ≤ 1e-3 is normalized silently,
/// beyond is refused. TUM files are commonly written with 4 decimals (the TUM RGB-D ground truth
/// is), which puts ‖q‖ up to ≈ 2e-4 from 1; a norm off by more than 1e-3 is not rounding but a
/// wrong column order or a corrupted row.
inline constexpr double kTrajectoryUnitTolerance = 1e-3;

/// The rows of a trajectory file.
struct Trajectory {
  /// The rows in file order: times as written in the file (strictly increasing, finite), poses
  /// unit with the file's quaternion sign. Never empty.
  std::vector<Keyframe> samples;
  /// Sentences without location for the caller to prefix ("FILE: columns 'vx', 'vy' are not
  /// used").
  std::vector<std::string> warnings;
};

/// Parses the text of a trajectory file. `display_name` starts every message (the path as the
/// user wrote it); the row count is bounded by `policy`'s `trajectory_rows`. Errors have kind
/// kBadInput.
Result<Trajectory> parseTrajectory(std::string_view text, TrajectoryFormat format,
                                   std::string_view display_name,
                                   const policy::Policy& policy = {});

/// Reads the file at `path` with readFileBounded() (at most `trajectory_file_bytes`) and parses it
/// with parseTrajectory(). Messages about the file itself start with `display_name` too:
/// "run.txt: cannot open: No such file or directory", "run.txt: is a directory, not a trajectory
/// file", "run.txt: the file is N bytes, above the limit …".
Result<Trajectory> readTrajectoryFile(const std::filesystem::path& path, TrajectoryFormat format,
                                      std::string_view display_name,
                                      const policy::Policy& policy = {});

/// A CSV file of numbers by named columns over time: a robot's joint trajectory
/// (docs/robots.md), one column per joint.
struct ColumnTable {
  /// Every column's name as the header writes it (blanks and double quotes around it removed,
  /// case kept), the time column's among them.
  std::vector<std::string> names;
  std::size_t time_column = 0;
  std::vector<double> times;  ///< strictly increasing, finite; never empty
  /// columns[i]: column i's values, one per row (empty for the time column).
  std::vector<std::vector<double>> columns;
  std::vector<std::size_t> lines;  ///< the file's line number of each row, for messages
};

/// Parses a CSV file with the conventions of a CSV trajectory (above): a header row with a time
/// column `t` (or `time`, `timestamp`, in any case) and other columns of any name, '#' comments
/// and blank lines skipped, a byte order mark skipped, no quoting; rows sorted by time without
/// repeats, every field a finite number, at most the policy's `trajectory_rows`. Errors read
/// "FILE:LINE: what was wrong" and have kind kBadInput.
Result<ColumnTable> parseColumnTable(std::string_view text, std::string_view display_name,
                                     const policy::Policy& policy = {});

/// The column names of a CSV trajectory file in the matrix form, m00 … m33 (row-major).
std::vector<std::string> trajectoryMatrixColumns();

}  // namespace dqanim::scene
