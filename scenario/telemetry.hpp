#pragma once
// telemetry.csv: one row per logged tick of one vehicle, streamed as the run goes so that
// a run of any length is written in bounded memory and an interrupted run leaves whole
// rows. Numbers are printed shortest-round-trip (std::to_chars), so the same run gives the
// same bytes on every machine with the same libstdc++. Columns: docs/scenarios.md.

#include <filesystem>
#include <fstream>
#include <string>

#include "quadsim/engine/recorder.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

// The one rule naming each vehicle's output files (telemetry, plots, deviations): "" with
// one vehicle, else "_NAME", before the extension.
std::string vehicle_file_suffix(const SimModel& model, int vehicle);

// Vehicle v's telemetry file: "telemetry.csv" with one vehicle, else "telemetry_NAME.csv".
std::string telemetry_file_name(const SimModel& model, int vehicle);

// The header line's column names, comma-separated.
const char* telemetry_columns();

// The row's values in telemetry_columns() order, appended to `line` with a newline.
void append_telemetry_row(std::string& line, const LogRow& row);

// A row sink writing one vehicle's rows. The file is written under a temporary name next
// to `file` (world/output_file.hpp) and renamed into place by finish(), so readers never
// see a half-written telemetry.csv under its final name.
class TelemetryWriter final : public RowSink {
 public:
  // Throws OutputError naming the file if it cannot be created.
  TelemetryWriter(std::filesystem::path file, int vehicle);
  TelemetryWriter(const TelemetryWriter&) = delete;
  TelemetryWriter& operator=(const TelemetryWriter&) = delete;
  ~TelemetryWriter() override;

  void on_row(int vehicle, const LogRow& row) override;  // other vehicles' rows are ignored
  void flush();                                          // everything so far reaches the file
  void finish();                                         // flush, close, rename into place; throws OutputError

 private:
  PendingFile file_;
  std::ofstream out_;
  std::string buffer_;
  int vehicle_;
};

// Appends v, shortest round-trip.
void append_number(std::string& out, double v);

}  // namespace quadsim
