#pragma once
// telemetry.csv: one row per logged tick of one vehicle, streamed as the run goes so that
// a run of any length is written in bounded memory and an interrupted run leaves whole
// rows. Numbers are printed shortest-round-trip (std::to_chars), so the same run gives the
// same bytes on every machine with the same libstdc++. Columns: docs/scenarios.md.

#include <array>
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

// The number of telemetry columns, and a row's values in telemetry_columns() order
// (contact as 0 or 1).
inline constexpr std::size_t kTelemetryColumns = 35;
using TelemetryValues = std::array<double, kTelemetryColumns>;
TelemetryValues telemetry_values(const LogRow& row);

// The row's values in telemetry_columns() order, appended to `line` with a newline.
void append_telemetry_row(std::string& line, const LogRow& row);

// A telemetry row's size as written, for the estimate of a run's output before it starts
// [B]: over the shipped scenarios' 155 telemetry files the rows average 462 B, the file
// with the longest rows 567 B, the longest row 616 B (35 numbers, most with 17
// significant digits); so 600.
inline constexpr std::uintmax_t kTelemetryRowBytes = 600;

// A CSV file of `rows` lines of about `row_bytes` each, as require_output_space takes it.
PlannedOutput planned_csv(std::filesystem::path file, std::int64_t rows, std::uintmax_t row_bytes);

// A CSV file streamed as it is written: under a temporary name next to `file`
// (world/output_file.hpp), buffered, and renamed into place by finish(), so readers never
// see a half-written file under its final name. Destroyed unfinished (an exception
// unwound the run), it keeps the complete lines written so far.
class CsvFile {
 public:
  // Writes the header line; throws OutputError naming the file if it cannot be created.
  CsvFile(std::filesystem::path file, const std::string& header);
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  ~CsvFile();

  // Appends whole lines (each ending in a newline).
  void append(const std::string& lines);
  // The numbers as one line, shortest round-trip.
  void append_row(std::initializer_list<double> values);
  void flush();   // everything so far reaches the file
  void finish();  // flush, close, rename into place; throws OutputError
  const std::filesystem::path& path() const { return file_.final_path(); }

 private:
  PendingFile file_;
  std::ofstream out_;
  std::string buffer_;
};

// One vehicle's CSV output, streamed as the run goes: its file, and the line being built.
class VehicleCsv {
 public:
  // Throws OutputError naming the file if it cannot be created.
  VehicleCsv(std::filesystem::path file, const std::string& header, int vehicle)
      : csv_(std::move(file), header), vehicle_(vehicle) {}
  void flush() { csv_.flush(); }
  void finish() { csv_.finish(); }

 protected:
  CsvFile csv_;
  std::string line_;
  int vehicle_;
};

// The vehicle's telemetry header: telemetry_columns(), then fault_I for each fault I of
// SimConfig::faults that breaks this vehicle (1 while it is active, else 0).
std::string telemetry_header(const SimModel& model, int vehicle);

// A row sink writing one vehicle's rows to its telemetry file, with a column per fault.
class TelemetryWriter final : public RowSink, public VehicleCsv {
 public:
  TelemetryWriter(const SimModel& model, std::filesystem::path file, int vehicle);
  void on_row(int vehicle, const LogRow& row) override;  // other vehicles' rows are ignored

 private:
  std::vector<int> faults_;  // the vehicle's, indices into SimConfig::faults
};

// power.csv (power_NAME.csv with several vehicles) of a vehicle with a battery, at
// telemetry.csv's rows: the battery's loaded voltage [V], its current [A], its state of
// charge [-] and the four ESCs' throttles [-] (docs/propulsion.md).
std::string power_file_name(const SimModel& model, int vehicle);
const char* power_columns();
// A row's size as written, for the output estimate before a run [B]: 8 numbers of at
// most 24 characters and their commas.
inline constexpr std::uintmax_t kPowerRowBytes = 200;

class PowerWriter final : public RowSink, public VehicleCsv {
 public:
  PowerWriter(std::filesystem::path file, int vehicle) : VehicleCsv(std::move(file), power_columns(), vehicle) {}
  void on_row(int vehicle, const LogRow& row) override;  // other vehicles' rows are ignored
};

// Appends v, shortest round-trip.
void append_number(std::string& out, double v);

}  // namespace quadsim
