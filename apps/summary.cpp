// summary.json (the format is in docs/scenarios.md).

#include <fstream>

#include "apps/json_writer.hpp"
#include "apps/run_scenario.hpp"
#include "apps/telemetry.hpp"

namespace quadsim {

namespace {

const char* to_string(ContactPhase phase) {
  switch (phase) {
    case ContactPhase::begin:
      return "begin";
    case ContactPhase::persist:
      return "persist";
    case ContactPhase::end:
      return "end";
  }
  return "?";
}

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::none:
      return "none";
    case StopReason::duration:
      return "duration";
    case StopReason::stop_requested:
      return "stop_requested";
    case StopReason::contact:
      return "contact";
    case StopReason::diverged:
      return "diverged";
  }
  return "?";
}

void write_vector(JsonWriter& j, const Eigen::Vector3d& v) {
  j.begin_array();
  for (int i = 0; i < 3; ++i) j.value(v[i]);
  j.end_array();
}

void write_contacts(JsonWriter& j, const std::vector<ContactEvent>& contacts) {
  j.key("collisions").begin_array();
  for (const ContactEvent& c : contacts) {
    j.begin_object().member("t_s", c.t_s).member("phase", to_string(c.phase)).member("other", c.other);
    j.member("part", c.part).key("p_W_m");
    write_vector(j, c.p_W_m);
    j.member("normal_impulse_N_s", c.normal_impulse_N_s).member("relative_speed_m_s", c.relative_speed_m_s);
    j.end_object();
  }
  j.end_array();
}

void write_metrics(JsonWriter& j, const std::vector<SignalMetrics>& metrics) {
  j.key("metrics").begin_object();
  for (const SignalMetrics& m : metrics) {
    j.key(to_string(m.signal)).begin_object();
    j.member("rms_error", m.tracking.rms_error).member("max_error", m.tracking.max_error);
    if (m.step) {
      j.member("t_step_s", m.step->t_step_s).member("rise_time_s", m.step->rise_time_s);
      j.member("settling_time_s", m.step->settling_time_s).member("overshoot_percent", m.step->overshoot_percent);
      j.member("steady_state_error", m.step->steady_state_error);
    }
    j.end_object();
  }
  j.end_object();
}

void write_expectations(JsonWriter& j, const std::vector<ExpectationResult>& results) {
  j.key("expectations").begin_array();
  for (const ExpectationResult& r : results) {
    j.begin_object().member("label", r.label).member("passed", r.passed).member("measured", r.measured);
    j.member("detail", r.detail).end_object();
  }
  j.end_array();
}

}  // namespace

void write_summary_json(const RunReport& r, const std::filesystem::path& file) {
  const std::filesystem::path partial = partial_path(file);
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError("cannot write " + partial.string());
    JsonWriter j(out);
    j.begin_object().member("name", r.name).member("scenario", r.file.string());
    j.member("status", to_string(r.outcome)).member("exit_code", static_cast<std::int64_t>(exit_code(r.outcome)));
    j.member("stop_reason", to_string(r.status.reason)).member("stop_detail", r.status.detail);
    j.member("backend", r.backend == Backend::bullet ? "bullet" : "analytical");
    j.member("controller", to_string(r.controller)).member("seed", static_cast<std::int64_t>(r.seed));
    j.member("duration_s", r.duration_s).member("sim_time_s", r.sim_time_s);
    j.member("wall_time_s", r.wall_time_s).member("real_time_factor", r.real_time_factor);
    j.member("vehicle_radius_m", r.vehicle_radius_m);
    write_expectations(j, r.expectations);
    write_contacts(j, r.contacts);
    write_metrics(j, r.metrics);
    j.end_object();
    if (!out.flush()) throw OutputError("cannot write " + partial.string());
  }
  std::error_code ec;
  std::filesystem::rename(partial, file, ec);
  if (ec) throw OutputError("cannot write " + file.string() + ": " + ec.message());
}

}  // namespace quadsim
