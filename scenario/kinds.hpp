#pragma once
// The kinds a scenario names: which signal and metric an expectation judges, how a run ended, how a sweep varies a value, and what an environment's action holds. Their names (scenario/names.hpp) are the files' words.

namespace quadsim {

enum class TrackedSignal { x, y, z, phi, theta, psi };

enum class MetricKind { overshoot_percent, settling_time_s, rise_time_s, steady_state_error, rms_error, max_error };

enum class Outcome { ok, failed_expectations, diverged, interrupted };

// A sweep's distributions, and how a drawn number becomes the value: itself, the base
// value times it, or plus it (scenario/sweep.hpp).
enum class Distribution { normal, uniform, choice, list, grid };
enum class VaryMode { set, scale, offset };

// What a learning environment's action holds (scenario/env.hpp): rotor speed commands
// [rad/s]; collective thrust [N] and body rates [rad/s]; the control vector U; or nothing,
// the scenario's own controller flying (to evaluate a scenario's controller, or its gains).
enum class ActionMode { rotor_speeds, thrust_rates, control, pilot };

}  // namespace quadsim
