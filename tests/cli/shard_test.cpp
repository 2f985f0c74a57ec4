// Tests of cli/shard.hpp: --shard K/N, auto and auto/N from Slurm's and Kubernetes' variables,
// and the balanced contiguous split.
#include "cli/shard.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace dqanim::cli {
namespace {

Environment environmentOf(std::map<std::string, std::string> variables) {
  return [variables](const char* name) -> std::optional<std::string> {
    const auto found = variables.find(name);
    if (found == variables.end()) return std::nullopt;
    return found->second;
  };
}

const Environment kEmpty = environmentOf({});

TEST(ShardFrames, CoverTheRangeOnceInOrderWithSizesWithinOne) {
  for (const scene::FrameRange range : {scene::FrameRange{0, 0}, scene::FrameRange{0, 119},
                                        scene::FrameRange{5, 17}, scene::FrameRange{0, 9999}}) {
    for (int n = 1; n <= 9; ++n) {
      int next = range.first;
      int smallest = range.count(), largest = 0;
      for (int k = 0; k < n; ++k) {
        const std::optional<scene::FrameRange> part = shardFrames(range, Shard{k, n, ""});
        const int size = part ? part->count() : 0;
        smallest = std::min(smallest, size);
        largest = std::max(largest, size);
        if (!part) continue;
        EXPECT_EQ(part->first, next)
            << "shard " << k << "/" << n << " of " << range.first << ":" << range.last;
        next = part->last + 1;
      }
      EXPECT_EQ(next, range.last + 1) << n << " shards of " << range.first << ":" << range.last;
      EXPECT_LE(largest - smallest, 1) << n << " shards of " << range.first << ":" << range.last;
    }
  }
}

TEST(ShardFrames, KnownSplits) {
  // 10 frames in 4: ⌊K·10/4⌋ = 0, 2, 5, 7.
  const scene::FrameRange all{0, 9};
  EXPECT_EQ(shardFrames(all, Shard{0, 4, ""})->first, 0);
  EXPECT_EQ(shardFrames(all, Shard{0, 4, ""})->last, 1);
  EXPECT_EQ(shardFrames(all, Shard{1, 4, ""})->last, 4);
  EXPECT_EQ(shardFrames(all, Shard{3, 4, ""})->first, 7);
  EXPECT_EQ(shardFrames(all, Shard{3, 4, ""})->last, 9);
  // More shards than frames: some are empty.
  EXPECT_FALSE(shardFrames(scene::FrameRange{0, 1}, Shard{0, 3, ""}).has_value());
  EXPECT_EQ(shardFrames(scene::FrameRange{0, 1}, Shard{1, 3, ""})->first, 0);
}

TEST(ShardFrames, NoOverflowForManyShardsOfALongRange) {
  const scene::FrameRange range{0, 2000000000};
  const auto last = shardFrames(range, Shard{999999, 1000000, ""});
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->last, 2000000000);
}

TEST(ParseShard, KOfN) {
  const auto shard = parseShard("2/8", kEmpty);
  ASSERT_TRUE(shard) << shard.error().message;
  EXPECT_EQ(shard->index, 2);
  EXPECT_EQ(shard->count, 8);
  EXPECT_EQ(shard->source, "--shard 2/8");
  EXPECT_TRUE(parseShard("0/1", kEmpty));
}

TEST(ParseShard, BadForms) {
  EXPECT_EQ(parseShard("8/8", kEmpty).error().message,
            "--shard '8/8': K must be below N (shards are numbered from 0)");
  EXPECT_EQ(parseShard("1/0", kEmpty).error().message,
            "--shard '1/0': N must be a number of shards from 1 to 1000000");
  for (const char* text : {"", "3", "/4", "-1/4", "a/4", "1/4/5", " 1/4", "auto/"}) {
    EXPECT_FALSE(parseShard(text, kEmpty)) << "'" << text << "'";
  }
  EXPECT_EQ(parseShard("x", kEmpty).error().message,
            "--shard 'x': expected K/N (shard K of N, K from 0), auto or auto/N");
}

TEST(ParseShard, AutoFromSlurmMinAndMax) {
  // --array=1-8: task 4 is shard 3 of 8.
  const auto shard = parseShard("auto", environmentOf({{"SLURM_ARRAY_TASK_ID", "4"},
                                                       {"SLURM_ARRAY_TASK_MIN", "1"},
                                                       {"SLURM_ARRAY_TASK_MAX", "8"}}));
  ASSERT_TRUE(shard) << shard.error().message;
  EXPECT_EQ(shard->index, 3);
  EXPECT_EQ(shard->count, 8);
  EXPECT_EQ(shard->source, "SLURM_ARRAY_TASK_ID=4 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=8");
}

TEST(ParseShard, AutoFromSlurmCountAndStep) {
  // --array=0-14:2 → tasks 0, 2, …, 14: task 6 is shard 3 of 8.
  const auto shard = parseShard("auto", environmentOf({{"SLURM_ARRAY_TASK_ID", "6"},
                                                       {"SLURM_ARRAY_TASK_MIN", "0"},
                                                       {"SLURM_ARRAY_TASK_MAX", "14"},
                                                       {"SLURM_ARRAY_TASK_STEP", "2"},
                                                       {"SLURM_ARRAY_TASK_COUNT", "8"}}));
  ASSERT_TRUE(shard) << shard.error().message;
  EXPECT_EQ(shard->index, 3);
  EXPECT_EQ(shard->count, 8);
  // auto/N must agree with the array.
  const Environment slurm =
      environmentOf({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "4"}});
  EXPECT_TRUE(parseShard("auto/4", slurm));
  EXPECT_EQ(parseShard("auto/5", slurm).error().message,
            "--shard auto/5: the Slurm array has 4 tasks (SLURM_ARRAY_TASK_ID=0 "
            "SLURM_ARRAY_TASK_COUNT=4)");
}

TEST(ParseShard, AutoFromSlurmRefusesWhatIsNotAnArrayTask) {
  EXPECT_EQ(parseShard("auto", environmentOf({{"SLURM_ARRAY_TASK_ID", "9"},
                                              {"SLURM_ARRAY_TASK_MIN", "1"},
                                              {"SLURM_ARRAY_TASK_MAX", "8"}}))
                .error()
                .message,
            "--shard auto: SLURM_ARRAY_TASK_ID=9 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=8: "
            "the task is not one of the array's 8");
  EXPECT_EQ(parseShard("auto", environmentOf({{"SLURM_ARRAY_TASK_ID", "x"}})).error().message,
            "--shard auto: SLURM_ARRAY_TASK_ID='x' is not a number");
  EXPECT_FALSE(parseShard("auto", environmentOf({{"SLURM_ARRAY_TASK_ID", "2"}})));
}

TEST(ParseShard, AutoFromAKubernetesIndexedJob) {
  const Environment job = environmentOf({{"JOB_COMPLETION_INDEX", "5"}});
  const auto shard = parseShard("auto/8", job);
  ASSERT_TRUE(shard) << shard.error().message;
  EXPECT_EQ(shard->index, 5);
  EXPECT_EQ(shard->count, 8);
  EXPECT_EQ(shard->source, "JOB_COMPLETION_INDEX=5");
  EXPECT_EQ(parseShard("auto", job).error().message,
            "--shard auto: JOB_COMPLETION_INDEX=5 gives K but not N: write --shard auto/N with "
            "N the Job's completions");
  EXPECT_EQ(parseShard("auto/5", job).error().message,
            "--shard auto/5: JOB_COMPLETION_INDEX=5 is not below N (indices are numbered from 0)");
}

TEST(ParseShard, SlurmComesBeforeKubernetes) {
  const auto shard = parseShard("auto", environmentOf({{"SLURM_ARRAY_TASK_ID", "1"},
                                                       {"SLURM_ARRAY_TASK_COUNT", "2"},
                                                       {"JOB_COMPLETION_INDEX", "0"}}));
  ASSERT_TRUE(shard);
  EXPECT_EQ(shard->index, 1);
}

TEST(ParseShard, AutoWithoutAScheduler) {
  EXPECT_EQ(parseShard("auto", kEmpty).error().message,
            "--shard auto: no SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX in the environment");
}

}  // namespace
}  // namespace dqanim::cli
