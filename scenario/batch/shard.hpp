#pragma once
// Shards, for running one suite or sweep as many jobs under any scheduler
// (docs/sweeps.md): shard I of N takes the items k with k mod N = I, so shards are
// balanced whatever the order of the items. The command line chooses the shard
// (apps/shard_source.hpp: --shard, or the scheduler's variables).

#include <cstdint>
#include <optional>
#include <string>

namespace quadsim {

struct Shard {
  std::uint64_t index = 0;  // 0 .. count - 1
  std::uint64_t count = 1;
  std::string source = {};  // what chose it, for title(): "--shard", "SLURM_ARRAY_TASK_ID", ...
  bool owns(std::uint64_t item) const { return item % count == index; }
  // How many of items 0 .. total - 1 this shard owns.
  std::uint64_t owned_of(std::uint64_t total) const { return total / count + (index < total % count ? 1 : 0); }
  std::string describe() const;  // "I/N"
  // "shard 2 of 3 (SLURM_ARRAY_TASK_ID)": how a sharded run names itself on its first
  // line, in its summary and as its JUnit suite's name; "" when not sharded.
  std::string title() const;
};

// "I/N" with 0 <= I < N; `origin` names it in the message ("--shard 3/2: ...").
// Throws std::invalid_argument.
Shard parse_shard(const std::string& text, const std::string& origin);

// `s` if 0 <= index < count, else std::invalid_argument naming `origin`.
Shard checked_shard(Shard s, const std::string& origin);

}  // namespace quadsim
