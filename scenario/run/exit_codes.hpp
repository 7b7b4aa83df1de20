#pragma once
// Every exit code of quadsim's programs and of the library's results (summary.json's
// exit_code, a suite's and a sweep's codes), in one table: a code means the same for
// every command; a command says only what its "failed" is (docs/scenarios.md, "Exit codes").

#include <algorithm>
#include <array>
#include <initializer_list>
#include <string>
#include <string_view>

namespace quadsim {

enum class ExitCode : int {
  ok = 0,
  failed = 1,         // an expectation, a suite's scenario, a sweep's pass rate, a specification, a tolerance
  bad_input = 2,      // a file, key, value, option or output path: one message, and nothing ran
  diverged = 3,       // a run left the divergence limits
  interrupted = 130,  // 128 + SIGINT: stopped early; what ran is written and complete
};

constexpr int code(ExitCode e) { return static_cast<int>(e); }

struct ExitCodeRow {
  ExitCode code;
  std::string_view meaning;  // for --help and the docs
};

inline constexpr std::array<ExitCodeRow, 5> kExitCodes{{
    {ExitCode::ok, "ok"},
    {ExitCode::failed, "failed"},
    {ExitCode::bad_input, "bad input (one message naming the file, key or option; nothing runs)"},
    {ExitCode::diverged, "diverged"},
    {ExitCode::interrupted, "interrupted (Ctrl-C; the outputs hold what ran, complete)"},
}};

// "Exit codes: 0 ok, 1 <failed>, 2 bad input (...), ..." for the codes a command returns,
// in the table's order, with the command's own meaning of "failed".
inline std::string exit_codes_help(std::initializer_list<ExitCode> codes, std::string_view failed) {
  std::string out = "Exit codes:";
  for (const ExitCodeRow& row : kExitCodes) {
    if (std::find(codes.begin(), codes.end(), row.code) == codes.end()) continue;
    out.append(out.back() == ':' ? " " : ", ").append(std::to_string(code(row.code))).append(" ");
    out.append(row.code == ExitCode::failed ? failed : row.meaning);
  }
  return out.append(".");
}

}  // namespace quadsim
