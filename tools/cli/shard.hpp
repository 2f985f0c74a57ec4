#pragma once
/// \file
/// `dqanim render --shard K/N | auto | auto/N`: one of N balanced, contiguous parts of a render's
/// frames, chosen on the command line or by the scheduler's environment.
///
/// K is 0-based (0 ≤ K < N), as Kubernetes' JOB_COMPLETION_INDEX, `--frames` and the frame
/// names are, and as a Slurm array written `--array=0-(N-1)` numbers its tasks. `auto` does not
/// depend on the base: from Slurm it takes K = (SLURM_ARRAY_TASK_ID − MIN) / STEP, so
/// `--array=1-8` and `--array=0-7` both give shards 0 to 7.
///
/// Shard K of N over frames A..B (C = B − A + 1 of them) is
///     A + ⌊K·C/N⌋ … A + ⌊(K+1)·C/N⌋ − 1,
/// so the shards are contiguous, in order, cover A..B exactly once, and their sizes differ by at
/// most one. With N > C some shards are empty.

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "dqanim/common/result.hpp"
#include "dqanim/scene/frame_range.hpp"

namespace dqanim::cli {

/// One part of N.
struct Shard {
  int index = 0;  ///< K, from 0
  int count = 1;  ///< N ≥ 1
  /// Where K and N came from, for the message that says so: "--shard 2/8",
  /// "SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=8", …
  std::string source;
};

/// The value of an environment variable, or nothing when it is not set (std::getenv in the
/// command; a map in the tests).
using Environment = std::function<std::optional<std::string>(const char* name)>;

/// The process's own environment.
Environment processEnvironment();

/// Parses `--shard TEXT`: "K/N" (0 ≤ K < N), "auto" (Slurm's array variables) or "auto/N"
/// (JOB_COMPLETION_INDEX with N shards; or Slurm's, which must then give N too).
///
/// auto, Slurm: SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_MIN (0 when unset) and
/// SLURM_ARRAY_TASK_STEP (1 when unset); N is SLURM_ARRAY_TASK_COUNT, or else
/// (SLURM_ARRAY_TASK_MAX − MIN) / STEP + 1. Slurm is looked at first: inside a Slurm array
/// JOB_COMPLETION_INDEX is ignored. auto, Kubernetes: K = JOB_COMPLETION_INDEX; N must be given.
///
/// Errors read "--shard '3/2': K must be below N (shards are numbered from 0)", "--shard auto:
/// no SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX in the environment", "--shard auto:
/// SLURM_ARRAY_TASK_ID=9 is not a task of SLURM_ARRAY_TASK_MIN=1 .. SLURM_ARRAY_TASK_MAX=8", ….
Result<Shard> parseShard(std::string_view text, const Environment& environment);

/// The frames of `shard` of `range` (the formula in the file comment); nothing when it is empty.
std::optional<scene::FrameRange> shardFrames(scene::FrameRange range, const Shard& shard);

}  // namespace dqanim::cli
