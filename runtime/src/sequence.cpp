#include "lightshop/runtime/sequence.h"

#include <charconv>
#include <cstdlib>

namespace lightshop::runtime {
namespace {

// A decimal number without sign or spaces, at most kMaxShards.
bool parse_count(std::string_view s, long long& out) {
  if (s.empty() || s.size() > 9) return false;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && out >= 0;
}

}  // namespace

std::optional<Shard> parse_shard(std::string_view text, std::string& error, const Environment& environment) {
  if (text == "slurm") {
    const Environment get =
        environment ? environment : Environment([](const char* n) { return std::getenv(n); });
    long long id = 0, min = 0, count = 0, step = 1;
    auto read = [&](const char* name, long long& out, bool required) {
      const char* v = get(name);
      if (!v) {
        if (required)
          error = "--shard slurm: " + std::string(name) + " is not set (is this a Slurm array task?)";
        return !required;
      }
      if (!parse_count(v, out)) {
        error = "--shard slurm: " + std::string(name) + " is `" + v + "`, not a number";
        return false;
      }
      return true;
    };
    if (!read("SLURM_ARRAY_TASK_ID", id, true) || !read("SLURM_ARRAY_TASK_MIN", min, true) ||
        !read("SLURM_ARRAY_TASK_COUNT", count, true) || !read("SLURM_ARRAY_TASK_STEP", step, false))
      return std::nullopt;
    if (step < 1) step = 1;
    if (count < 1 || count > kMaxShards || id < min || (id - min) % step != 0 || (id - min) / step >= count) {
      error = "--shard slurm: task " + std::to_string(id) + " is not one of the " + std::to_string(count) +
              " tasks from " + std::to_string(min) + " in steps of " + std::to_string(step);
      return std::nullopt;
    }
    return Shard{static_cast<int>((id - min) / step), static_cast<int>(count)};
  }
  const size_t slash = text.find('/');
  long long index = 0, count = 0;
  if (slash == std::string_view::npos || !parse_count(text.substr(0, slash), index) ||
      !parse_count(text.substr(slash + 1), count)) {
    error = "--shard must be I/N (0-based shard I of N, e.g. 3/8) or slurm (got `" + std::string(text) + "`)";
    return std::nullopt;
  }
  if (count < 1 || count > kMaxShards || index >= count) {
    error = "--shard " + std::string(text) + ": I must be at least 0 and below N, and N from 1 to " +
            std::to_string(kMaxShards);
    return std::nullopt;
  }
  return Shard{static_cast<int>(index), static_cast<int>(count)};
}

std::vector<int> shard_frames(int first, int last, const Shard& shard) {
  std::vector<int> frames;
  for (long long f = static_cast<long long>(first) + shard.index; f <= last; f += shard.count)
    frames.push_back(static_cast<int>(f));
  return frames;
}

}  // namespace lightshop::runtime
