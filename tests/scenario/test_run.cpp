// Running a scenario: the telemetry streams the rows the recorder logs, a long run holds a
// bounded amount of memory, and what cannot run is refused before it starts.

#include <gtest/gtest.h>

#include <csignal>
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>

#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/run/telemetry.hpp"
#include "scratch.hpp"

// The heap in use, counted by every operator new and delete of this test program (the
// usable size malloc reports, so that delete needs no size). A count, not the RSS: the
// sanitizers' allocators keep freed memory in quarantine, so the RSS grows with what was
// freed, not with what is held.
namespace {
std::atomic<std::size_t> g_heap_bytes{0};
std::atomic<std::size_t> g_heap_peak_bytes{0};
}  // namespace

void* operator new(std::size_t size) {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  const std::size_t now = g_heap_bytes += malloc_usable_size(p);
  std::size_t peak = g_heap_peak_bytes.load();
  while (now > peak && !g_heap_peak_bytes.compare_exchange_weak(peak, now)) {
  }
  return p;
}
void operator delete(void* p) noexcept {
  if (p == nullptr) return;
  g_heap_bytes -= malloc_usable_size(p);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
// The nothrow forms too (std::stable_sort's buffer), or the sanitizers' own would pair
// their allocation with the free() above.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return operator new(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void operator delete(void* p, const std::nothrow_t&) noexcept { operator delete(p); }

namespace quadsim {
namespace {

namespace fs = std::filesystem;

TEST(ExitCodes, AreTheDocumentedNumbersAndTheirHelpLine) {
  EXPECT_EQ(exit_code(Outcome::ok), 0);
  EXPECT_EQ(exit_code(Outcome::failed_expectations), 1);
  EXPECT_EQ(code(ExitCode::bad_input), 2);
  EXPECT_EQ(exit_code(Outcome::diverged), 3);
  EXPECT_EQ(exit_code(Outcome::controller_lost), 4);
  EXPECT_EQ(exit_code(Outcome::interrupted), 130);
  EXPECT_EQ(exit_codes_help({ExitCode::ok, ExitCode::failed, ExitCode::diverged}, "a tolerance is exceeded"),
            "Exit codes: 0 ok, 1 a tolerance is exceeded, 3 diverged.");
}

TEST(Run, TelemetryIsTheRecordedRowsStreamed) {
  const Scenario s = load_scenario(asset_path("scenarios/hover_noisy.yaml"));
  RowBuffer rows;
  const fs::path out = test::scratch_dir("telemetry");
  RunRequest request;
  request.out_dir = out;
  request.row_sinks = {&rows};
  const RunReport r = run_scenario(s, request);
  EXPECT_EQ(r.outcome, Outcome::ok);
  std::string expected = std::string(telemetry_columns()) + "\n";
  for (const LogRow& row : rows.rows(0)) append_telemetry_row(expected, row);
  EXPECT_EQ(test::read_file(out / "telemetry.csv"), expected);
  EXPECT_EQ(rows.rows(0).front().reference.p_W, initial_reference(s, 0).p_W) << "t = 0 carries the first set point";
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  // The estimate made before the run: its rows exactly, and no fewer bytes than written.
  const std::vector<PlannedOutput> planned = planned_outputs(s, out);
  ASSERT_EQ(planned.size(), 1u);
  EXPECT_EQ(planned[0].file, out / "telemetry.csv");
  EXPECT_EQ(planned[0].basis, std::to_string(rows.rows(0).size()) + " rows of ~600 B");
  EXPECT_GE(planned[0].bytes, fs::file_size(out / "telemetry.csv"));
  EXPECT_EQ(planned[0].bytes, rows.rows(0).size() * kTelemetryRowBytes);
  fs::remove_all(out);
}

// Runs `yaml` until `sim_s` of sim time, streaming telemetry to a file.
RunReport run_for(const std::string& yaml, double sim_s, const fs::path& out) {
  const Scenario s = parse_scenario(yaml, "long.yaml");
  StopFlag stop{0};
  RunRequest request;
  request.out_dir = out;
  request.stop_flag = &stop;
  request.trace = true;
  request.on_progress = [&](double t_s) { stop = t_s >= sim_s; };
  return run_scenario(s, request);
}

TEST(Run, ARunOfAnyLengthHoldsBoundedMemory) {
  // Nominally 1e9 s; stopped after 300 s of sim time by the stop flag, as Ctrl-C would.
  const std::string yaml =
      "duration_s: 1.0e9\ninitial: {p_W_m: [0, 0, 1]}\nsensors: {noise: true}\n"
      "expectations:\n  - metric: {signal: z, name: steady_state_error, max: 0.01}\n";
  const fs::path out = test::scratch_dir("long");
  const std::size_t before_bytes = g_heap_bytes;
  g_heap_peak_bytes = before_bytes;
  const RunReport r = run_for(yaml, 300.0, out);
  const long grown_kib = static_cast<long>((g_heap_peak_bytes - before_bytes) / 1024);
  EXPECT_EQ(r.outcome, Outcome::interrupted);
  EXPECT_GE(r.sim_time_s, 300.0);
  // 300 s at 1 kHz is 300,000 rows (187 MB as 624-byte LogRows, 60 MB as text); none are kept but
  // the plots' trace, at most 8192 rows: its vector while it grows (1.5 times that) and
  // the report's copy, plus 2 MiB for the rest.
  const long bound_kib = static_cast<long>(3 * 8192 * sizeof(LogRow) / 1024) + 2048;
  EXPECT_LT(grown_kib, bound_kib) << "the heap peaked " << grown_kib << " KiB above its start; LogRow is "
                                  << sizeof(LogRow) << " B";
  std::ifstream csv(out / "telemetry.csv");
  const auto rows = std::count(std::istreambuf_iterator<char>(csv), {}, '\n') - 1;
  EXPECT_EQ(rows, std::llround(r.sim_time_s * 1000.0) + 1) << "every row, whole (t = 0, then one per tick)";
  // The plots' trace: every tenth row, thinned by halves to at most 8192 rows, from t = 0 to the end.
  const std::vector<LogRow>& trace = r.vehicles[0].trace;
  EXPECT_GT(trace.size(), 4096u);
  EXPECT_LE(trace.size(), 8192u);
  EXPECT_EQ(trace.front().t_s, 0.0);
  EXPECT_GT(trace.back().t_s, r.sim_time_s - 0.1);
  std::printf("300 s of sim at 1 kHz streamed: heap peak +%ld KiB; %zu rows traced for plots\n", grown_kib,
              r.vehicles[0].trace.size());
  fs::remove_all(out);
}

std::string error_of(const std::string& yaml) { return test::scenario_error(yaml, "x.yaml"); }

TEST(Run, WhatCannotRunIsRefusedUpFront) {
  EXPECT_EQ(error_of("duration_s: 1.0e13\n"),
            "x.yaml:1:13: 'duration_s' is 1e+16 physics ticks; at most 2^53 = 9.0072e+15 can be told apart");
  EXPECT_EQ(error_of("duration_s: 1.0e12\nexpectations:\n  - metric: {signal: z, name: steady_state_error, max: 1, "
                     "window_s: 1.0e9}\n"),
            "x.yaml:3:69: 'expectations[0].metric.window_s' holds 1e+12 logged rows; at most 4.1943e+06 (shorten "
            "window_s or raise outputs.telemetry_decimation)");
  EXPECT_EQ(error_of("duration_s: 1.0e9\n"), "no error") << "long, but it streams";
}

}  // namespace
}  // namespace quadsim
