#pragma once
// The kinds a scenario names: who flies a vehicle, which signal and metric an expectation
// judges, how a run ended, and how a sweep varies a value. Their names (scenario/names.hpp) are the files' words.

namespace quadsim {

enum class ControllerKind { pd, fuzzy, open_loop };

enum class TrackedSignal { x, y, z, phi, theta, psi };

enum class MetricKind { overshoot_percent, settling_time_s, rise_time_s, steady_state_error, rms_error, max_error };

enum class Outcome { ok, failed_expectations, diverged, interrupted };

// A sweep's distributions, and how a drawn number becomes the value: itself, the base
// value times it, or plus it (scenario/sweep.hpp).
enum class Distribution { normal, uniform, choice, list, grid };
enum class VaryMode { set, scale, offset };

}  // namespace quadsim
