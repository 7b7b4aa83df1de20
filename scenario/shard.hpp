#pragma once
// Shards, for running one suite or sweep as many jobs under any scheduler
// (docs/sweeps.md): shard I of N takes the items k with k mod N = I, so shards are
// balanced whatever the order of the items. The shard comes from --shard I/N, else from
// the scheduler's variables: Slurm array jobs (SLURM_ARRAY_TASK_ID minus
// SLURM_ARRAY_TASK_MIN, of SLURM_ARRAY_TASK_COUNT) and Kubernetes Indexed Jobs
// (JOB_COMPLETION_INDEX, of QUADSIM_SHARD_COUNT, which the Job sets to its completions).

#include <cstdint>
#include <optional>
#include <string>

namespace quadsim {

struct Shard {
  std::uint64_t index = 0;  // 0 .. count - 1
  std::uint64_t count = 1;
  bool owns(std::uint64_t item) const { return item % count == index; }
  // How many of items 0 .. total - 1 this shard owns.
  std::uint64_t owned_of(std::uint64_t total) const { return total / count + (index < total % count ? 1 : 0); }
  std::string describe() const;  // "I/N"
};

// "I/N" with 0 <= I < N; `origin` names it in the message ("--shard 3/2: ...").
// Throws std::invalid_argument.
Shard parse_shard(const std::string& text, const std::string& origin);

// The scheduler's shard, if its variables are set (a variable set alone, or not a
// number, throws std::invalid_argument naming it).
std::optional<Shard> shard_from_environment();

// --shard if given, else the environment's, else the whole (0/1).
Shard choose_shard(const std::optional<std::string>& option);

}  // namespace quadsim
