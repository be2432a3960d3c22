#pragma once
// Sequences split across machines (docs/farm.md): shard I of N renders frames A+I, A+I+N, … of
// the range A..B. Shards interleave, so every shard has frames from the whole range (equal work
// when the cost drifts over a shot), and any subset of tasks can be resubmitted: frames already
// on disk are skipped.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightshop::runtime {

struct Shard {
  int index = 0;  // 0-based
  int count = 1;
};

inline constexpr int kMaxShards = 1000000;
// Frames one `--frames A-B` range may hold (B - A + 1), shards together: 11.5 hours at 24 frames
// a second. Checked before anything is rendered, so that the names of a range of 10^8 frames are
// never listed (each is checked on disk before the first frame).
inline constexpr long long kMaxSequenceFrames = 1000000;

// Looks up an environment variable (std::getenv by default; tests pass their own).
using Environment = std::function<const char*(const char* name)>;

// `I/N` (0 <= I < N <= kMaxShards) or `slurm`: I = SLURM_ARRAY_TASK_ID − SLURM_ARRAY_TASK_MIN
// (divided by SLURM_ARRAY_TASK_STEP when the array has a step), N = SLURM_ARRAY_TASK_COUNT.
// Nullopt with `error` saying what is wrong.
std::optional<Shard> parse_shard(std::string_view text, std::string& error,
                                 const Environment& environment = {});

// The frames of `shard` in first..last, ascending.
std::vector<int> shard_frames(int first, int last, const Shard& shard);

}  // namespace lightshop::runtime
