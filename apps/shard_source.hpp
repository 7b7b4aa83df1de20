#pragma once
// Which shard of a suite or a sweep this process runs (docs/sweeps.md): --shard I/N, else
// the scheduler's variables: Slurm array jobs (SLURM_ARRAY_TASK_ID minus
// SLURM_ARRAY_TASK_MIN, of SLURM_ARRAY_TASK_COUNT) and Kubernetes Indexed Jobs
// (JOB_COMPLETION_INDEX, of QUADSIM_SHARD_COUNT, which the Job sets to its completions).
// The environment is read here, in the command line, not in the library.

#include <optional>
#include <string>

#include "quadsim/scenario/batch/shard.hpp"

namespace quadsim {

// The scheduler's shard, if its variables are set (a variable set alone, or not a
// number, throws std::invalid_argument naming it).
std::optional<Shard> shard_from_environment();

// --shard if given, else the environment's, else the whole (0/1).
Shard choose_shard(const std::optional<std::string>& option);

}  // namespace quadsim
