// Shards of a render's frames (see shard.hpp).
#include "cli/shard.hpp"

#include <cstdint>
#include <cstdlib>

#include "dqanim/scene/decimal_digits.hpp"

namespace dqanim::cli {
namespace {

/// Shard counts above this are refused: a million tasks is beyond what any array scheduler runs.
constexpr std::int64_t kMaxShards = 1000000;

/// A variable's value as a number: nothing when unset; an error when set to anything else.
Result<std::optional<std::int64_t>> number(const Environment& environment, const char* name) {
  const std::optional<std::string> text = environment(name);
  if (!text) return std::optional<std::int64_t>();
  std::int64_t value = 0;
  if (!scene::parseDecimalDigits(*text, value)) {
    return Error{std::string("--shard auto: ") + name + "='" + *text + "' is not a number"};
  }
  return std::optional<std::int64_t>(value);
}

/// K and N of a Slurm array task; nothing outside one.
Result<std::optional<Shard>> slurmShard(const Environment& environment) {
  auto id = number(environment, "SLURM_ARRAY_TASK_ID");
  auto min = number(environment, "SLURM_ARRAY_TASK_MIN");
  auto max = number(environment, "SLURM_ARRAY_TASK_MAX");
  auto step = number(environment, "SLURM_ARRAY_TASK_STEP");
  auto count = number(environment, "SLURM_ARRAY_TASK_COUNT");
  for (const auto* r : {&id, &min, &max, &step, &count}) {
    if (!*r) return r->error();
  }
  if (!*id) return std::optional<Shard>();
  const std::int64_t lo = min->value_or(0);
  const std::int64_t by = step->value_or(1);
  std::string source = "SLURM_ARRAY_TASK_ID=" + std::to_string(**id);
  if (*min) source += " SLURM_ARRAY_TASK_MIN=" + std::to_string(lo);
  if (*step) source += " SLURM_ARRAY_TASK_STEP=" + std::to_string(by);
  std::int64_t n = 0;
  if (*count) {
    n = **count;
    source += " SLURM_ARRAY_TASK_COUNT=" + std::to_string(n);
  } else if (*max && **max >= lo && by > 0) {
    n = (**max - lo) / by + 1;
    source += " SLURM_ARRAY_TASK_MAX=" + std::to_string(**max);
  } else {
    return Error{"--shard auto: " + source +
                 " without SLURM_ARRAY_TASK_MAX or SLURM_ARRAY_TASK_COUNT: the number of shards "
                 "is unknown"};
  }
  if (by < 1 || **id < lo || (**id - lo) % by != 0 || (**id - lo) / by >= n || n > kMaxShards) {
    return Error{"--shard auto: " + source + ": the task is not one of the array's " +
                 std::to_string(n)};
  }
  return std::optional<Shard>(
      Shard{static_cast<int>((**id - lo) / by), static_cast<int>(n), std::move(source)});
}

/// "auto" or "auto/N" from the environment; `given` is N when written.
Result<Shard> autoShard(std::optional<std::int64_t> given, const Environment& environment) {
  auto slurm = slurmShard(environment);
  if (!slurm) return slurm.error();
  if (*slurm) {
    if (given && (*slurm)->count != *given) {
      return Error{"--shard auto/" + std::to_string(*given) + ": the Slurm array has " +
                   std::to_string((*slurm)->count) + " tasks (" + (*slurm)->source + ")"};
    }
    return **slurm;
  }
  auto index = number(environment, "JOB_COMPLETION_INDEX");
  if (!index) return index.error();
  if (!*index) {
    return Error{"--shard auto: no SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX in the environment"};
  }
  const std::string source = "JOB_COMPLETION_INDEX=" + std::to_string(**index);
  if (!given) {
    return Error{"--shard auto: " + source +
                 " gives K but not N: write --shard auto/N with N the Job's completions"};
  }
  if (**index >= *given) {
    return Error{"--shard auto/" + std::to_string(*given) + ": " + source +
                 " is not below N (indices are numbered from 0)"};
  }
  return Shard{static_cast<int>(**index), static_cast<int>(*given), source};
}

}  // namespace

Environment processEnvironment() {
  return [](const char* name) -> std::optional<std::string> {
    const char* value = std::getenv(name);
    if (value == nullptr) return std::nullopt;
    return std::string(value);
  };
}

Result<Shard> parseShard(std::string_view text, const Environment& environment) {
  const std::string quoted = "--shard '" + std::string(text) + "': ";
  const std::size_t slash = text.find('/');
  const std::string_view left = text.substr(0, slash);
  std::optional<std::int64_t> n;
  if (slash != std::string_view::npos) {
    std::int64_t value = 0;
    if (!scene::parseDecimalDigits(text.substr(slash + 1), value) || value < 1 ||
        value > kMaxShards) {
      return Error{quoted + "N must be a number of shards from 1 to " + std::to_string(kMaxShards)};
    }
    n = value;
  }
  if (left == "auto") return autoShard(n, environment);
  std::int64_t k = 0;
  if (!n || !scene::parseDecimalDigits(left, k)) {
    return Error{quoted + "expected K/N (shard K of N, K from 0), auto or auto/N"};
  }
  if (k >= *n) return Error{quoted + "K must be below N (shards are numbered from 0)"};
  return Shard{static_cast<int>(k), static_cast<int>(*n), "--shard " + std::string(text)};
}

std::optional<scene::FrameRange> shardFrames(scene::FrameRange range, const Shard& shard) {
  // first_K = A + ⌊K·C/N⌋ (64-bit: K·C reaches 10^6 · 2^31).
  const std::int64_t c = static_cast<std::int64_t>(range.last) - range.first + 1;
  const std::int64_t begin = range.first + shard.index * c / shard.count;
  const std::int64_t end = range.first + (shard.index + std::int64_t{1}) * c / shard.count;
  if (end == begin) return std::nullopt;
  return scene::FrameRange{static_cast<int>(begin), static_cast<int>(end - 1)};
}

}  // namespace dqanim::cli
