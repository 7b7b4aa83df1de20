#pragma once
// The kinds a scenario names: who flies a vehicle, which signal and metric an expectation
// judges, and how a run ended. Their names (scenario/names.hpp) are the files' words.

namespace quadsim {

enum class ControllerKind { pd, fuzzy, open_loop };

enum class TrackedSignal { x, y, z, phi, theta, psi };

enum class MetricKind { overshoot_percent, settling_time_s, rise_time_s, steady_state_error, rms_error, max_error };

enum class Outcome { ok, failed_expectations, diverged, interrupted };

}  // namespace quadsim
