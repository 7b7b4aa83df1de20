#pragma once
// estimate.csv (estimate_NAME.csv with several vehicles): the EKF's estimate of a vehicle
// flying on `measurement: estimate`, at telemetry.csv's rows (its decimation), with
// three-sigma bounds from the filter's covariance (docs/estimation.md). A row holds what
// the controller flew on at its tick: the filter fed the sensors of the tick before, so
// it estimates the previous row's truth (with decimation 1). Streamed like the telemetry.

#include <filesystem>
#include <string>

#include "quadsim/engine/observer.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/scenario/run/telemetry.hpp"

namespace quadsim {

std::string estimate_file_name(const SimModel& model, int vehicle);
const char* estimate_columns();

// A row's size as written, for the output estimate before a run [B]: 25 numbers, the
// figure-eight's rows average 504 B and reach 528 B; so 560.
inline constexpr std::uintmax_t kEstimateRowBytes = 560;

// Sees the data every period_ticks-th tick, as the telemetry's recorder does.
class EstimateWriter final : public Observer, public VehicleCsv {
 public:
  EstimateWriter(std::filesystem::path file, int vehicle, int period_ticks)
      : VehicleCsv(std::move(file), estimate_columns(), vehicle), period_ticks_(period_ticks) {}
  std::int64_t observe(const SimModel& model, const SimData& data) override;

 private:
  int period_ticks_;
};

}  // namespace quadsim
