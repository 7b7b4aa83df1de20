#pragma once
// Every exit code of quadsim's programs and of the library's results (summary.json's
// exit_code, a suite's and a sweep's codes), in one table: a code means the same for
// every command; a command says only what its "failed" is (docs/scenarios.md, "Exit codes").

#include <algorithm>
#include <array>
#include <csignal>
#include <initializer_list>
#include <string>
#include <string_view>

namespace quadsim {

enum class ExitCode : int {
  ok = 0,
  failed = 1,         // an expectation, a suite's scenario, a sweep's pass rate, a specification, a tolerance
  bad_input = 2,      // a file, key, value, option or output path: one message, and nothing ran
  diverged = 3,       // a run left the divergence limits
  controller_lost = 4,  // a controller in another process (SITL) stopped answering
  // Stopped early by a signal, 128 + its number; what ran is written and complete.
  hung_up = 129,      // SIGHUP: the terminal or ssh session closed
  interrupted = 130,  // SIGINT: Ctrl-C
  terminated = 143,   // SIGTERM: how Slurm, Kubernetes and docker stop a job
};

constexpr int code(ExitCode e) { return static_cast<int>(e); }

struct ExitCodeRow {
  ExitCode code;
  std::string_view meaning;  // for --help and the docs
};

inline constexpr std::array<ExitCodeRow, 8> kExitCodes{{
    {ExitCode::ok, "ok"},
    {ExitCode::failed, "failed"},
    {ExitCode::bad_input, "bad input (one message naming the file, key or option; nothing runs)"},
    {ExitCode::diverged, "diverged"},
    {ExitCode::controller_lost, "controller lost (a SITL firmware stopped answering; the outputs hold what ran)"},
    {ExitCode::hung_up, "hung up (SIGHUP)"},
    {ExitCode::interrupted, "interrupted (SIGINT, Ctrl-C)"},
    {ExitCode::terminated, "terminated (SIGTERM; after any of the three the outputs hold what ran, complete)"},
}};

// The code of a run stopped by `signal` (a StopFlag's value): 129, 130 or 143; a stop
// that no signal asked for is an interruption.
constexpr ExitCode stopped_by(int signal) {
  if (signal == SIGHUP) return ExitCode::hung_up;
  if (signal == SIGTERM) return ExitCode::terminated;
  return ExitCode::interrupted;
}

// What stopped a run, for its status: "SIGTERM", or "a stop request" (no signal).
constexpr std::string_view stop_cause(int signal) {
  if (signal == SIGHUP) return "SIGHUP";
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "a stop request";
}

// "Exit codes: 0 ok, 1 <failed>, 2 bad input (...), ..." for the codes a command returns,
// in the table's order, with the command's own meaning of "failed"; `interrupted` stands
// for the three codes of a stop by a signal.
inline std::string exit_codes_help(std::initializer_list<ExitCode> codes, std::string_view failed) {
  const auto listed = [&](ExitCode c) {
    const bool by_signal = c == ExitCode::hung_up || c == ExitCode::terminated;
    return std::find(codes.begin(), codes.end(), by_signal ? ExitCode::interrupted : c) != codes.end();
  };
  std::string out = "Exit codes:";
  for (const ExitCodeRow& row : kExitCodes) {
    if (!listed(row.code)) continue;
    out.append(out.back() == ':' ? " " : ", ").append(std::to_string(code(row.code))).append(" ");
    out.append(row.code == ExitCode::failed ? failed : row.meaning);
  }
  return out.append(".");
}

}  // namespace quadsim
