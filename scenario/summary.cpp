// summary.json (the format is in docs/scenarios.md).

#include "quadsim/scenario/json_output.hpp"
#include "quadsim/scenario/names.hpp"
#include "quadsim/scenario/run.hpp"

namespace quadsim {

namespace {

Json vector3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json contacts(const std::vector<ContactEvent>& events) {
  Json out = Json::array();
  for (const ContactEvent& c : events) {
    out.push_back({{"t_s", c.t_s},
                   {"phase", name_of(c.phase)},
                   {"other", c.other},
                   {"part", c.part},
                   {"p_W_m", vector3(c.p_W_m)},
                   {"normal_impulse_N_s", c.normal_impulse_N_s},
                   {"relative_speed_m_s", c.relative_speed_m_s}});
  }
  return out;
}

Json metrics(const std::vector<SignalMetrics>& signals) {
  Json out = Json::object();
  for (const SignalMetrics& m : signals) {
    Json& j = out[std::string(name_of(m.signal))];
    j = {{"rms_error", m.tracking.rms_error}, {"max_error", m.tracking.max_error}};
    if (!m.step) continue;
    j["t_step_s"] = m.step->t_step_s;
    j["rise_time_s"] = m.step->rise_time_s;
    j["settling_time_s"] = m.step->settling_time_s;
    j["overshoot_percent"] = m.step->overshoot_percent;
    j["steady_state_error"] = m.step->steady_state_error;
  }
  return out;
}

Json expectations(const std::vector<ExpectationResult>& results) {
  Json out = Json::array();
  for (const ExpectationResult& r : results) {
    out.push_back({{"label", r.label}, {"passed", r.passed}, {"measured", r.measured}, {"detail", r.detail}});
  }
  return out;
}

}  // namespace

void write_summary_json(const RunReport& r, const std::filesystem::path& file) {
  const VehicleReport& vehicle = r.vehicles.front();
  const Json j = {{"name", r.name},
                  {"scenario", r.file.string()},
                  {"status", name_of(r.outcome)},
                  {"exit_code", exit_code(r.outcome)},
                  {"stop_reason", name_of(r.status.reason)},
                  {"stop_detail", r.status.detail},
                  {"backend", name_of(r.backend)},
                  {"controller", name_of(vehicle.controller)},
                  {"seed", r.seed},
                  {"duration_s", r.duration_s},
                  {"sim_time_s", r.sim_time_s},
                  {"wall_time_s", r.wall_time_s},
                  {"real_time_factor", r.real_time_factor},
                  {"vehicle_radius_m", vehicle.radius_m},
                  {"expectations", expectations(r.expectations)},
                  {"collisions", contacts(r.contacts)},
                  {"collisions_not_listed", r.contacts_dropped},
                  {"metrics", metrics(vehicle.metrics)}};
  write_json_file(j, file);
}

}  // namespace quadsim
