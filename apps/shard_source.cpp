#include "apps/shard_source.hpp"

#include <charconv>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

namespace quadsim {

namespace {

std::optional<std::uint64_t> number(const char* text) {
  if (!text) return std::nullopt;
  const std::string_view t(text);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || t.empty()) return std::nullopt;
  return v;
}

const char* variable(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

std::uint64_t variable_number(const char* name) {
  const std::optional<std::uint64_t> v = number(variable(name));
  if (!v) throw std::invalid_argument(std::string(name) + "=" + variable(name) + " is not a non-negative integer");
  return *v;
}

}  // namespace

std::optional<Shard> shard_from_environment() {
  if (variable("SLURM_ARRAY_TASK_ID") || variable("SLURM_ARRAY_TASK_COUNT")) {
    if (!variable("SLURM_ARRAY_TASK_ID") || !variable("SLURM_ARRAY_TASK_COUNT")) {
      throw std::invalid_argument("a Slurm array job sets both SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT");
    }
    const std::uint64_t first = variable("SLURM_ARRAY_TASK_MIN") ? variable_number("SLURM_ARRAY_TASK_MIN") : 0;
    const std::uint64_t id = variable_number("SLURM_ARRAY_TASK_ID");
    if (id < first) throw std::invalid_argument("SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN");
    return checked_shard({id - first, variable_number("SLURM_ARRAY_TASK_COUNT"), "SLURM_ARRAY_TASK_ID"},
                         "SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN");
  }
  if (variable("JOB_COMPLETION_INDEX") || variable("QUADSIM_SHARD_COUNT")) {
    if (!variable("JOB_COMPLETION_INDEX") || !variable("QUADSIM_SHARD_COUNT")) {
      throw std::invalid_argument(
          "a Kubernetes Indexed Job shard needs JOB_COMPLETION_INDEX and QUADSIM_SHARD_COUNT (set it to the Job's "
          "completions)");
    }
    return checked_shard(
        {variable_number("JOB_COMPLETION_INDEX"), variable_number("QUADSIM_SHARD_COUNT"), "JOB_COMPLETION_INDEX"},
        "JOB_COMPLETION_INDEX of QUADSIM_SHARD_COUNT");
  }
  return std::nullopt;
}

Shard choose_shard(const std::optional<std::string>& option) {
  if (option) {
    Shard s = parse_shard(*option, "--shard " + *option);
    s.source = "--shard";
    return s;
  }
  return shard_from_environment().value_or(Shard{});
}

}  // namespace quadsim
