#pragma once
// `quadsim run --export-inputs FILE`: the rotor speeds every motor reached, at every
// physics tick, as open-loop tables that replay the flight (docs/compare.md):
//   FILE.csv          one table per vehicle, t,w1,w2,w3,w4 (FILE, or FILE_NAME.csv for
//                     vehicle NAME with several);
//   FILE.yaml|.yml    the scenario as it was flown (its overrides applied, file paths
//                     absolute) with each vehicle's controller replaced by an open_loop one
//                     reading FILE_inputs.csv (FILE_inputs_NAME.csv) beside it, and ideal
//                     motors (no lag, no cut-off), and no expectations (an open-loop pilot
//                     tracks no reference): `quadsim run FILE.yaml` flies the same rotor
//                     speeds at every instant.
// The tables stream as the run goes; the scenario file is written by finish().

#include <filesystem>
#include <memory>
#include <vector>

#include "quadsim/engine/observer.hpp"
#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/scenario/run/telemetry.hpp"

namespace quadsim {

// The tables an InputExporter for FILE streams, a row per physics tick and one at t = 0
// (t,w1,w2,w3,w4: about kInputRowBytes each; hover's and S2's rows average 80 B, the
// longest is 96 B), for require_output_space.
inline constexpr std::uintmax_t kInputRowBytes = 90;
std::vector<PlannedOutput> planned_input_tables(const Scenario& scenario, const std::filesystem::path& file);

class InputExporter final : public Observer {
 public:
  // Throws OutputError for a FILE that does not end in .csv, .yaml or .yml, or that cannot
  // be written.
  InputExporter(const Scenario& scenario, std::filesystem::path file);
  std::int64_t observe(const SimModel& model, const SimData& data) override;
  // Renames the tables into place and writes the scenario file; throws OutputError.
  void finish();
  // The files written, the scenario last.
  std::vector<std::filesystem::path> files() const;

 private:
  const Scenario& scenario_;
  std::filesystem::path file_;
  bool scenario_format_ = false;
  std::vector<std::unique_ptr<CsvFile>> tables_;  // per vehicle
};

}  // namespace quadsim
