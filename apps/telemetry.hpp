#pragma once
// telemetry.csv: one row per logged tick, written as the run goes so that an interrupted
// run leaves a complete file. Numbers are printed shortest-round-trip (std::to_chars), so
// the same run gives the same bytes on every machine with the same libstdc++.

#include <filesystem>
#include <fstream>
#include <span>
#include <string>

#include "engine/sim.hpp"

namespace quadsim {

// Writes into a hidden temporary next to `file` and renames it into place on finish(),
// so readers never see a half-written telemetry.csv under its final name.
class TelemetryWriter {
 public:
  // Throws std::runtime_error naming the file if it cannot be created.
  explicit TelemetryWriter(std::filesystem::path file);
  TelemetryWriter(const TelemetryWriter&) = delete;
  TelemetryWriter& operator=(const TelemetryWriter&) = delete;
  ~TelemetryWriter();

  void append(std::span<const LogRow> rows);  // and flushes
  void finish();                              // flush, close, rename into place

 private:
  bool close_and_rename() noexcept;  // false if writing or renaming failed

  std::filesystem::path file_, partial_;
  std::ofstream out_;
};

// The hidden temporary that `file` is written as before it is renamed into place:
// ".<name>.partial" in the same directory, so that the rename is atomic.
std::filesystem::path partial_path(const std::filesystem::path& file);

// The yaw set point: eta_d.z() in attitude-direct mode, else psi_rad (controllers/interface.hpp).
double psi_reference_rad(const Reference& r);

// Appends v, shortest round-trip.
void append_number(std::string& out, double v);

}  // namespace quadsim
