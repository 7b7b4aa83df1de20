#include "quadsim/scenario/shard.hpp"

#include <charconv>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

namespace quadsim {

namespace {

std::optional<std::uint64_t> number(std::string_view text) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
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

Shard checked(Shard s, const std::string& origin) {
  if (s.count == 0 || s.index >= s.count) {
    throw std::invalid_argument(origin + ": shard " + s.describe() + " is not one of 0/N to (N-1)/N with N >= 1");
  }
  return s;
}

}  // namespace

std::string Shard::describe() const { return std::to_string(index) + "/" + std::to_string(count); }

Shard parse_shard(const std::string& text, const std::string& origin) {
  const std::size_t slash = text.find('/');
  const std::optional<std::uint64_t> i = number(std::string_view(text).substr(0, slash));
  const std::optional<std::uint64_t> n =
      slash == std::string::npos ? std::nullopt : number(std::string_view(text).substr(slash + 1));
  if (!i || !n) throw std::invalid_argument(origin + ": expected I/N, e.g. 0/4 (the first of four shards)");
  return checked({*i, *n}, origin);
}

std::optional<Shard> shard_from_environment() {
  if (variable("SLURM_ARRAY_TASK_ID") || variable("SLURM_ARRAY_TASK_COUNT")) {
    if (!variable("SLURM_ARRAY_TASK_ID") || !variable("SLURM_ARRAY_TASK_COUNT")) {
      throw std::invalid_argument("a Slurm array job sets both SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT");
    }
    const std::uint64_t first = variable("SLURM_ARRAY_TASK_MIN") ? variable_number("SLURM_ARRAY_TASK_MIN") : 0;
    const std::uint64_t id = variable_number("SLURM_ARRAY_TASK_ID");
    if (id < first) throw std::invalid_argument("SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN");
    return checked({id - first, variable_number("SLURM_ARRAY_TASK_COUNT")}, "SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN");
  }
  if (variable("JOB_COMPLETION_INDEX") || variable("QUADSIM_SHARD_COUNT")) {
    if (!variable("JOB_COMPLETION_INDEX") || !variable("QUADSIM_SHARD_COUNT")) {
      throw std::invalid_argument(
          "a Kubernetes Indexed Job shard needs JOB_COMPLETION_INDEX and QUADSIM_SHARD_COUNT (set it to the Job's "
          "completions)");
    }
    return checked({variable_number("JOB_COMPLETION_INDEX"), variable_number("QUADSIM_SHARD_COUNT")},
                   "JOB_COMPLETION_INDEX of QUADSIM_SHARD_COUNT");
  }
  return std::nullopt;
}

Shard choose_shard(const std::optional<std::string>& option) {
  if (option) return parse_shard(*option, "--shard " + *option);
  return shard_from_environment().value_or(Shard{});
}

}  // namespace quadsim
