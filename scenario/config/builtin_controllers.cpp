// The built-in controller types, registered as a user's are (scenario/config/controller_registry.hpp):
//   pd         the paper's cascaded PD, from a design of poles (assets/rules/pd.yaml);
//   fuzzy      the paper's Takagi-Sugeno controller (assets/rules/fuzzy.yaml and its tables);
//   open_loop  rotor speeds from a table;
//   cascaded_pid  a PID cascade in PX4's structure, with integral action (controllers/cascaded_pid.hpp);
//   se3        geometric tracking on SE(3) with a position integral (controllers/se3.hpp);
//   sitl       flight software in another process, in lockstep (scenario/config/sitl_controller.cpp).
// pd and fuzzy keep their config as the file it came from, so that an override reaches
// inside it (--set controller.config.loops.z.poles_rad_s=[3,20]).

#include <map>
#include <mutex>

#include "quadsim/controllers/cascaded_pid.hpp"
#include "quadsim/controllers/se3.hpp"
#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/config/detail/spec_io.hpp"
#include "quadsim/scenario/config/spec.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

constexpr Range kMassError{-1.0, kInf, true};

struct PdParams {
  FileBacked<PdDesign> config;
  double mass_error = 0.0;
};
struct FuzzyParams {
  FileBacked<FuzzyDesign> config;
  double mass_error = 0.0;
};
struct OpenLoopParams {
  TimedTable rotor_speeds_rad_s;
};

void describe(Binder& b, PdParams& p) {
  b(p.config, {"config", "-", kAny,
               "the PD design (docs/controllers.md): a file, default rules/pd.yaml, or its mapping inline"});
  b(p.mass_error, {"mass_error", "-", kMassError, "the controller believes the mass is m (1 + mass_error)"});
}

void describe(Binder& b, FuzzyParams& p) {
  b(p.config, {"config", "-", kAny,
               "the fuzzy config (docs/controllers.md): a file, default rules/fuzzy.yaml, or its mapping inline"});
  b(p.mass_error, {"mass_error", "-", kMassError, "the controller believes the mass is m (1 + mass_error)"});
}

void describe(Binder& b, OpenLoopParams& p) {
  b(p.rotor_speeds_rad_s,
    {"rotor_speeds_rad_s", "s, rad/s", kAny,
     "rows [t_s, w1, w2, w3, w4], or {file: CSV} with the header t,w1,w2,w3,w4; linear between rows, held before the "
     "first and after the last",
     Presence::required},
    5, "t,w1,w2,w3,w4", kNonNegative);
}

// A shipped config, read once per file: the default of every scenario that names none.
template <class T, class Read>
FileBacked<T> shipped(const char* asset, Read read) {
  static std::mutex mutex;
  static std::map<fs::path, T> read_already;
  const fs::path file = asset_path(asset);
  const std::lock_guard lock(mutex);
  auto it = read_already.find(file);
  if (it == read_already.end()) it = read_already.emplace(file, read(file)).first;
  return {file, it->second, it->second};
}

AirframeParams believed(const ControllerContext& c, double mass_error) {
  AirframeParams a = c.airframe;
  a.mass_kg *= 1.0 + mass_error;
  return a;
}

// A problem of the config named below the controller's `config` key.
template <class Check>
void in_config(Check&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    throw e.prefixed(FieldPath() / "config");
  }
}

// A cascade whose law keeps `State` between control ticks: the run's own, fresh.
template <class Config, class State, class Step>
class CascadeDesign final : public ControllerDesign {
 public:
  CascadeDesign(std::shared_ptr<const Config> config, Step step) : config_(std::move(config)), step_(step) {}
  InputSource input(ReferenceFn reference, std::uint64_t) const override {
    return ClosedLoop{std::move(reference),
                      [config = config_, step = step_, state = State{}](const ControllerInput& in) mutable {
                        ControllerOutput out;
                        out.U = step(in.reference, in.measurement, state, *config, in.dt_s, &out.commanded);
                        return out;
                      }};
  }

 private:
  std::shared_ptr<const Config> config_;
  Step step_;
};

template <class Config, class State, class Step>
std::shared_ptr<const ControllerDesign> cascade_design(Config config, Step step) {
  return std::make_shared<CascadeDesign<Config, State, Step>>(std::make_shared<const Config>(std::move(config)), step);
}

class OpenLoopDesign final : public ControllerDesign {
 public:
  explicit OpenLoopDesign(RotorSpeedTable table) : table_(std::move(table)) {}
  InputSource input(ReferenceFn, std::uint64_t) const override { return table_; }
  std::optional<RotorVector> initial_rotor_speeds_rad_s() const override { return table_.at(0.0); }
  bool follows_reference() const override { return false; }

 private:
  RotorSpeedTable table_;
};

ControllerType pd_type() {
  ControllerType t;
  t.name = "pd";
  t.display = "PD";
  t.doc = "the paper's cascaded PD (Eq. 41), its gains placed from the design's poles";
  t.default_params = [] { return ControllerParams(PdParams{shipped<PdDesign>("rules/pd.yaml", load_pd_design)}); };
  t.compile = [](const ControllerParams& params, const ControllerContext& c) {
    const PdParams& p = params.get<PdParams>();
    in_config([&] { validate(p.config.value); });
    return cascade_design<PdConfig, PdState>(
        pd_config_from_design(p.config.value, believed(c, p.mass_error), c.gravity_m_s2),
        [](const Reference& r, const FlightMeasurement& m, PdState& s, const PdConfig& k, double dt,
           AttitudeCommand* cmd) { return pd_step(r, m, s, k, dt, cmd); });
  };
  return t;
}

ControllerType fuzzy_type() {
  ControllerType t;
  t.name = "fuzzy";
  t.display = "T-S fuzzy";
  t.doc = "the paper's Takagi-Sugeno fuzzy controller, twelve feedback signals";
  t.default_params = [] {
    return ControllerParams(FuzzyParams{shipped<FuzzyDesign>("rules/fuzzy.yaml", load_fuzzy_design)});
  };
  t.compile = [](const ControllerParams& params, const ControllerContext& c) {
    const FuzzyParams& p = params.get<FuzzyParams>();
    FuzzyConfig config;
    in_config([&] { config = fuzzy_config(p.config.value, believed(c, p.mass_error), c.gravity_m_s2); });
    return cascade_design<FuzzyConfig, FuzzyState>(
        std::move(config), [](const Reference& r, const FlightMeasurement& m, FuzzyState& s, const FuzzyConfig& k,
                              double dt, AttitudeCommand* cmd) { return fuzzy_step(r, m, s, k, dt, cmd); });
  };
  return t;
}

ControllerType cascaded_pid_type() {
  ControllerType t;
  t.name = "cascaded_pid";
  t.display = "cascaded PID";
  t.doc = "a PID cascade in PX4's structure (position P, velocity PID, attitude P on the quaternion, rate PID) with "
          "integral action";
  t.default_params = [] { return ControllerParams(CascadedPidParams{}); };
  t.compile = [](const ControllerParams& params, const ControllerContext& c) {
    const CascadedPidParams& p = params.get<CascadedPidParams>();
    validate(p);
    return cascade_design<CascadedPidConfig, CascadedPidState>(
        cascaded_pid_config(p, c.airframe, c.gravity_m_s2),
        [](const Reference& r, const FlightMeasurement& m, CascadedPidState& s, const CascadedPidConfig& k, double dt,
           AttitudeCommand* cmd) { return cascaded_pid_step(r, m, s, k, dt, cmd); });
  };
  return t;
}

ControllerType se3_type() {
  ControllerType t;
  t.name = "se3";
  t.display = "SE(3)";
  t.doc = "geometric tracking on SE(3) (Lee, Leok and McClamroch 2010) with a position integral and the reference's "
          "jerk and snap fed forward";
  t.default_params = [] { return ControllerParams(Se3Params{}); };
  t.compile = [](const ControllerParams& params, const ControllerContext& c) {
    const Se3Params& p = params.get<Se3Params>();
    validate(p);
    return cascade_design<Se3Config, Se3State>(
        se3_config(p, c.airframe, c.gravity_m_s2),
        [](const Reference& r, const FlightMeasurement& m, Se3State& s, const Se3Config& k, double dt,
           AttitudeCommand* cmd) { return se3_step(r, m, s, k, dt, cmd); });
  };
  return t;
}

ControllerType open_loop_type() {
  ControllerType t;
  t.name = "open_loop";
  t.display = "open loop";
  t.doc = "rotor speeds from a table (what `quadsim run --export-inputs` writes)";
  t.default_params = [] { return ControllerParams(OpenLoopParams{}); };
  t.compile = [](const ControllerParams& params, const ControllerContext&) -> std::shared_ptr<const ControllerDesign> {
    std::vector<RotorSpeedRow> rows;
    for (const std::vector<double>& r : params.get<OpenLoopParams>().rotor_speeds_rad_s.rows) {
      rows.push_back({r[0], RotorVector(r[1], r[2], r[3], r[4])});
    }
    if (rows.empty()) throw ConfigError(FieldPath() / "rotor_speeds_rad_s", "must have at least one row");
    return std::make_shared<OpenLoopDesign>(RotorSpeedTable(std::move(rows)));
  };
  return t;
}

}  // namespace

ControllerSpec open_loop_controller(TimedTable table) {
  ControllerSpec c;
  c.type = "open_loop";
  c.params = ControllerParams(OpenLoopParams{std::move(table)});
  return c;
}

ControllerType sitl_type();  // scenario/config/sitl_controller.cpp

void register_builtin_controllers(ControllerRegistry& registry) {
  registry.add(pd_type());
  registry.add(fuzzy_type());
  registry.add(open_loop_type());
  registry.add(cascaded_pid_type());
  registry.add(se3_type());
  registry.add(sitl_type());
}

}  // namespace quadsim
