// The scenario spec's fields: one line per key of docs/scenarios.md, and the mappings a
// file writes otherwise than as their fields (the airframe's preset, the expectations'
// one key, the vehicles at the root or in a list).

#include "quadsim/scenario/config/spec.hpp"

#include <algorithm>

#include "quadsim/scenario/config/kinds.hpp"

namespace quadsim {

namespace {

constexpr Range kWindowEnd{0.0, kInf, false, false, false};  // before_s: infinity is the run's end
constexpr Range kOpenBound{-kInf, kInf, false, false, false};
const std::array<std::string_view, 6> kVehicleKeys{"airframe", "vehicle", "initial", "sensors", "controller", "reference"};

std::size_t index_of(std::span<const std::string_view> names, std::string_view name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

// A GroupRef whose defaults are `make()`'s, bound by `bind` (a spec whose defaults depend
// on what it holds: the controller type, the airframe preset, the expectation kind).
template <class T, class Make, class Bind>
GroupRef group_with_defaults(T& t, Make make, Bind bind) {
  const auto bound = [bind](std::shared_ptr<T> d) {
    GroupRef of_default;
    of_default.fields = [d, bind] { return bind(*d); };
    return DefaultGroup{d, of_default};
  };
  GroupRef g;
  g.fields = [&t, bind] { return bind(t); };
  g.defaults = [make, bound] { return bound(std::make_shared<T>(make())); };
  g.untagged_defaults = [bound] { return bound(std::make_shared<T>()); };
  g.reset = [&t] { t = T{}; };
  return g;
}

}  // namespace

// --- SourceMap ---------------------------------------------------------------------------

void SourceMap::set_read(std::map<FieldPath, SourcePosition> positions) {
  read_ = std::make_shared<const std::map<FieldPath, SourcePosition>>(std::move(positions));
  set_.clear();
}

void SourceMap::set_by(const FieldPath& path, const std::string& origin) {
  set_.emplace_back(path, origin);
  if (std::find(origins_.begin(), origins_.end(), origin) == origins_.end()) origins_.push_back(origin);
}

std::optional<SourcePosition> SourceMap::nearest(const FieldPath& path) const {
  // The last thing set at or above the path names it; else the file's position nearest it.
  for (auto it = set_.rbegin(); it != set_.rend(); ++it) {
    if (path.starts_with(it->first)) return SourcePosition{it->second};
  }
  if (!read_) return std::nullopt;
  for (FieldPath p = path;; p = p.parent()) {
    if (const auto it = read_->find(p); it != read_->end()) return it->second;
    if (p.empty()) return std::nullopt;
  }
}

// --- controller configs --------------------------------------------------------------------

void describe(Binder& b, FuzzyTermSpec& t) {
  b(t.name, {"name", "-", kAny, "the term's name, as the rule tables use it", Presence::required});
  b(t.triangular, {"triangular", "-", kAny, "[a, b, c], a <= b <= c"});
  b(t.trapezoidal, {"trapezoidal", "-", kAny, "[a, b, c, d], non-decreasing"});
  b(t.gaussian, {"gaussian", "-", kAny, "[mean, sigma], sigma > 0; exactly one shape"});
}

void describe(Binder& b, FuzzyInputSpec& i) {
  b(i.scale, {"scale", "input unit", kPositive, "the normalisation: the terms live on input / scale", Presence::required});
  b(i.peaks, {"peaks", "-", kAny, "seven increasing peaks of NB..PB (default: uniform on [-1, 1])"});
  b(i.terms, {"terms", "", kAny, "instead of peaks: terms of any shape"});
}

void describe(Binder& b, FuzzyChannelSpec& c) {
  b(c.rules, {"rules", "-", kAny, "the CSV rule table (docs/controllers.md), relative to the config", Presence::required});
  b(c.error, {"error", "", kAny, "the first input, set point - measurement", Presence::required});
  b(c.rate, {"rate", "", kAny, "the second input, the feedback signal's rate", Presence::required});
  b(c.output, {"output", "", kAny, "command = gain (y - neutral)", Presence::required});
}

void describe(Binder& b, FuzzyChannelsSpec& c) {
  b(c.x, {"x", "", kAny, "", Presence::required});
  b(c.y, {"y", "", kAny, "", Presence::required});
  b(c.z, {"z", "", kAny, "", Presence::required});
  b(c.phi, {"phi", "", kAny, "", Presence::required});
  b(c.theta, {"theta", "", kAny, "", Presence::required});
  b(c.psi, {"psi", "", kAny, "", Presence::required});
}

void describe(Binder& b, FuzzyDesign& d) {
  b(d.t_norm, {"t_norm", "-", kAny, "how a rule's antecedents combine"});
  b(d.limits, {"limits"});
  b(d.channels, {"channels", "", kAny, "one two-input system per channel", Presence::required});
}

// --- controller ----------------------------------------------------------------------------

ControllerSpec::ControllerSpec() : type("pd"), params(default_controllers()->find("pd")->default_params()) {}

void describe(Binder& b, ControllerSpec& c) {
  const ControllerRegistry& r = c.registry ? *c.registry : *default_controllers();
  ChoiceRef type{r.names(), [&c, &r] { return std::optional(index_of(r.names(), c.type)); },
                 [&c, &r](std::optional<std::size_t> i) {
                   const std::string_view name = r.names()[*i];
                   if (name == c.type) return;
                   c.type = name;
                   c.params = r.find(name)->default_params();
                 },
                 true};
  b.add({"type", "-", kAny, "a built-in type or one of your own (docs/controllers.md)"}, std::move(type));
  for (Field& f : c.params.group().fields()) b.add(f.info, std::move(f.ref));
}

GroupRef make_group(ControllerSpec& c) {
  return group_with_defaults(
      c,
      [&c] {
        ControllerSpec d;
        d.registry = c.registry;
        d.type = c.type;
        d.params = (c.registry ? *c.registry : *default_controllers()).find(c.type)->default_params();
        return d;
      },
      [](ControllerSpec& s) { return Binder::fields_of(s); });
}

// --- vehicle ---------------------------------------------------------------------------------

GroupRef make_group(AirframeSpec& a) {
  const auto bind = [](AirframeSpec& s) {
    Fields f;
    Binder b(f);
    const std::span<const std::string_view> names = airframe_preset_names();
    b.add({"preset", "-", kAny, "the airframe the other keys start from (docs/airframes.md)"},
          ChoiceRef{names, [&s, names] { return std::optional(index_of(names, s.preset)); },
                    [&s, names](std::optional<std::size_t> i) {
                      s.preset = names[*i];
                      s.params = airframe_preset(s.preset);
                    },
                    true});
    describe(b, s.params);
    return f;
  };
  GroupRef g = group_with_defaults(
      a,
      [&a] {
        AirframeSpec d;
        d.preset = a.preset;
        d.params = airframe_preset(a.preset);
        return d;
      },
      bind);
  g.scalar_form = [&a, bind] { return bind(a).front(); };  // `airframe: luukkonen2011`
  return g;
}

void describe(Binder& b, InitialSpec& i) {
  b(i.p_W_m, {"p_W_m", "m", kAny, "centre of mass"});
  b(i.v_W_m_s, {"v_W_m_s", "m/s", kAny, "velocity"});
  b(i.euler_deg, {"euler_deg", "deg", kAny, "[phi, theta, psi], ZYX"});
  b(i.w_B_rad_s, {"w_B_rad_s", "rad/s", kAny, "body rates (p, q, r)"});
  b.add({"rotor_speeds_rad_s", "rad/s", kNonNegative,
         "`hover` (sqrt(m g / 4 k); open loop: the table's first speeds), a number for all four, or [w1, w2, w3, w4]"},
        NumbersRef{i.rotor_speeds_rad_s.data(), 4, true, &i.hover, "hover"});
}

void describe(Binder& b, SensorsSpec& s) {
  describe(b, s.config);
  b(s.measurement, {"measurement", "-", kAny, "what the controller sees: truth, the pose sensor and the gyro, or the EKF's estimate"});
}

void describe(Binder& b, VehicleSpec& v) {
  b(v.airframe, {"airframe", "", kAny, "a preset name, or a mapping that starts from a preset"});
  b(v.vehicle, {"vehicle", "", kAny, "the collision mesh"});
  b(v.initial, {"initial", "", kAny, "the state at t = 0"});
  b(v.sensors, {"sensors", "", kAny, "every rate divides physics_rate_hz"});
  b(v.controller, {"controller", "", kAny, "who flies it; default {type: pd}"});
  b(v.reference, {"reference", "", kAny, "the set point it follows; default: hold the initial position and yaw"});
}

// --- world -------------------------------------------------------------------------------

void describe(Binder& b, ObstacleSpec& o) {
  b(o.name, {"name", "-", kAny, "unique, not `ground`: named by contacts and expectations", Presence::required});
  b.inline_variant(o.shape);
  b(o.p_W_m, {"p_W_m", "m", kAny, "origin of O"});
  b(o.euler_deg, {"euler_deg", "deg", kAny, "orientation of O, ZYX [phi, theta, psi]"});
  b(o.material, {"material", "", kAny, "as for `vehicle`"});
}

void describe(Binder& b, TurbulenceSpec& t) {
  b(t.intensity, {"intensity", "-", kAny, "W20 = 15, 30, 45 knots; exactly one of intensity and w20_m_s"});
  b(t.w20_m_s, {"w20_m_s", "m/s", kNonNegative, "the wind speed at 20 ft, sigma_w = 0.1 W20"});
  b(t.airspeed_floor_m_s, {"airspeed_floor_m_s", "m/s", kPositive, "the least airspeed the frozen-turbulence filters run at"});
}

void describe(Binder& b, WindSpec& w) {
  b(w.mean_W_m_s, {"mean_W_m_s", "m/s", kAny, "the mean wind, world frame; with `shear`, at the reference height"});
  b(w.shear, {"shear", "", kAny, "how the mean scales with the height above the ground"});
  b(w.table_W_m_s, {"table_W_m_s", "m/s", kAny, "rows [t_s, wx, wy, wz] added to the mean, linear between rows, or {file: CSV}"}, 4,
    "t,wx,wy,wz");
  b(w.gusts, {"gusts", "", kAny, "MIL-F-8785C discrete 1 - cos gusts, added up"});
  b(w.turbulence, {"turbulence", "", kAny, "Dryden turbulence, MIL-F-8785C low altitude, seeded by `seed`"});
}

void describe(Binder& b, WorldSpec& w) {
  b(w.g_W_m_s2, {"g_W_m_s2", "m/s^2", kAny, "gravity"});
  b(w.ground, {"ground"});
  b(w.obstacles, {"obstacles", "", kAny, "static obstacles"});
  b(w.downwash, {"downwash"});
  b(w.wind, {"wind"});
  b(w.ground_effect, {"ground_effect"});
  b(w.site, {"site", "", kAny, "where W is on Earth, its air and magnetic field (docs/sensors.md)"});
}

void describe(Binder& b, OutputsSpec& o) {
  b(o.telemetry_decimation, {"telemetry_decimation", "ticks", {1.0, 1e6},
                             "log every n-th physics tick (and t = 0); expectations and metrics use the logged rows"});
}

// --- expectations --------------------------------------------------------------------------

void describe(Binder& b, TimeWindow& w) {
  b(w.after_s, {"after_s", "s", kNonNegative, "the window's start (default 0)"});
  b(w.before_s, {"before_s", "s", kWindowEnd, "the window's end, >= after_s (default: the run's end)"});
}

void describe(Binder& b, NoCollision& e) {
  b(e.ignore, {"ignore", "-", kAny, "bodies whose contacts are allowed"});
  describe(b, e.window);
}

void describe(Binder& b, CollidesWith& e) {
  b(e.name, {"name", "-", kAny, "an obstacle, `ground`, or another vehicle", Presence::required});
  b(e.part, {"part", "-", kAny, "the judged vehicle's mesh part, e.g. rotor_4"});
  describe(b, e.window);
}

void describe(Binder& b, FinalPosition& e) {
  b(e.p_W_m, {"p_W_m", "m", kAny, "", Presence::required});
  b(e.tolerance_m, {"tolerance_m", "m", kPositive});
}

void describe(Binder& b, MaxTilt& e) {
  b(e.max_deg, {"max_deg", "deg", {0.0, 180.0, true}, "the angle between z_B and z_W", Presence::required});
  describe(b, e.window);
}

void describe(Binder& b, MinClearance& e) {
  b(e.obstacles, {"obstacles", "-", kAny, "primitive obstacles (default: every one)"});
  b(e.min_m, {"min_m", "m", kAny, "", Presence::required});
}

void describe(Binder& b, MinBatteryVoltage& e) {
  b(e.min_V, {"min_V", "V", kPositive, "the battery's loaded voltage", Presence::required});
  describe(b, e.window);
}

void describe(Binder& b, MetricBound& e) {
  b(e.signal, {"signal", "-", kAny, "against the reference position or attitude", Presence::required});
  b(e.metric, {"name", "-", kAny, "the metric (docs/controllers.md)", Presence::required});
  b(e.max, {"max", "metric's unit", kWindowEnd, "at least one of max and min"});
  b(e.min, {"min", "metric's unit", kOpenBound, "in [0, max]"});
  b(e.settling_band, {"settling_band", "-", {0.0, 1.0, true}, "band of the step's size, for the step metrics"});
  b(e.window_s, {"window_s", "s", kPositive, "trailing window of steady_state_error"});
  describe(b, e.window);
}

void describe(Binder& b, MinSeparationSpec& e) {
  b(e.min_m, {"min_m", "m", kPositive, "", Presence::required});
  b(e.vehicles, {"vehicles", "-", kAny, "at least two (default: every vehicle)"});
}

void describe(Binder& b, Landed& e) {
  b(e.within_m, {"within_m", "m", kPositive, "horizontal distance of the touchdown from p_W_m", Presence::required});
  b(e.p_W_m, {"p_W_m", "m", kAny, "x, y, z; default: where the vehicle's first fault began"});
  b(e.max_vertical_speed_m_s,
    {"max_vertical_speed_m_s", "m/s", {0.0, kInf, true, false, false}, "descent speed before the touchdown"});
  describe(b, e.window);
}

void describe(Binder& b, NoFlyAway& e) {
  b(e.max_m, {"max_m", "m", kPositive, "horizontal distance from where the fault began", Presence::required});
}

void describe(Binder& b, MinAltitude& e) {
  b(e.min_m, {"min_m", "m", kAny, "the centre of mass's z_W", Presence::required});
  describe(b, e.window);
}

namespace {

// The mapping under an expectation's one key: the vehicle it judges, then its own fields.
GroupRef expectation_body(ExpectationSpec& e) {
  GroupRef g;
  g.fields = [&e] {
    Fields f;
    Binder b(f);
    if (!std::holds_alternative<MinSeparationSpec>(e.kind)) {
      b(e.vehicle, {"vehicle", "-", kAny, "with several vehicles: the one judged"});
    }
    std::visit([&b](auto& kind) { describe(b, kind); }, e.kind);
    return f;
  };
  g.defaults = [&e] {
    auto d = std::make_shared<ExpectationSpec>();
    emplace_alternative(d->kind, e.kind.index());
    return DefaultGroup{d, expectation_body(*d)};
  };
  if (auto* c = std::get_if<CollidesWith>(&e.kind)) g.scalar_form = [c] { return Field{{""}, TextRef{&c->name}}; };
  if (auto* t = std::get_if<MaxTilt>(&e.kind)) {
    g.scalar_form = [t] { return Field{{"", "deg", {0.0, 180.0, true}}, NumberRef{&t->max_deg}}; };
  }
  if (auto* n = std::get_if<NoCollision>(&e.kind)) {
    g.scalar_form = [&e] { return Field{{""}, BooleanRef{&e.enabled}}; };
    g.written_as_scalar = [&e, n] { return e.vehicle.empty() && n->ignore.empty() && n->window.after_s == 0.0 && n->window.before_s == kInf; };
  }
  return g;
}

}  // namespace

GroupRef make_group(ExpectationSpec& e) {
  GroupRef g;
  g.keyed = VariantNames<ExpectationKindSpec>::names;
  g.alternative = [&e] { return e.kind.index(); };
  g.select = [&e](std::size_t i) {
    if (i != e.kind.index()) emplace_alternative(e.kind, i);
  };
  g.fields = [&e] {
    return Fields{{{VariantNames<ExpectationKindSpec>::names[e.kind.index()]},
                   std::make_shared<GroupRef>(expectation_body(e))}};
  };
  g.reset = [&e] { e = ExpectationSpec{}; };
  return g;
}

// --- faults ------------------------------------------------------------------------------

void describe(Binder& b, FaultSpec& f) {
  b.inline_variant(f.kind);
  b(f.vehicle, {"vehicle", "-", kAny, "with several vehicles: the one it breaks"});
  describe(b, f.timing);
}

// --- the whole scenario ----------------------------------------------------------------------

ScenarioSpec::ScenarioSpec() : vehicles(1), controllers(default_controllers()) {}

namespace {

// An entry of `vehicles:`, with its name.
GroupRef listed_vehicle(VehicleSpec& v) {
  const auto bind = [](VehicleSpec& s) {
    Fields f;
    Binder b(f);
    b(s.name, {"name", "-", kAny,
               "letters, digits, `_`, `-`, `.`; unique, and not an obstacle's nor `ground`; names its output files",
               Presence::required});
    describe(b, s);
    return f;
  };
  GroupRef g;
  g.fields = [&v, bind] { return bind(v); };
  g.defaults = [bind] {
    auto d = std::make_shared<VehicleSpec>();
    GroupRef of_default;
    of_default.fields = [d, bind] { return bind(*d); };
    return DefaultGroup{d, of_default};
  };
  g.reset = [&v] { v = VehicleSpec{}; };
  return g;
}

}  // namespace

void describe(Binder& b, ScenarioSpec& s) {
  for (VehicleSpec& v : s.vehicles) v.controller.registry = s.controllers.get();
  b(s.name, {"name", "-", kAny,
             "shown in tables, JUnit, summary.json; the output subfolder of `check --out` (default: the file's stem)"});
  b(s.duration_s, {"duration_s", "s", kPositive, "simulated time"});
  b(s.seed, {"seed", "-", kAny, "seeds the sensor noise and the turbulence (a stream each); same seed, same bytes"});
  b(s.physics_rate_hz, {"physics_rate_hz", "Hz", kPhysicsRate_hz, "fixed physics step 1/rate"});
  b(s.control_rate_hz, {"control_rate_hz", "Hz", kPositive, "closed-loop controller rate; divides physics_rate_hz"});
  b(s.backend, {"backend", "-", kAny, "`analytical` is RK4 with no ground, obstacles or contacts"});
  b(s.stop_on_first_contact,
    {"stop_on_first_contact", "-", kAny, "end the run (normally, expectations evaluated) at the first contact"});
  if (s.listed) {
    b.list_of(s.vehicles, {"vehicles", "", kAny, "several vehicles, each with a name", Presence::required},
              listed_vehicle);
  } else {
    describe(b, s.vehicles.front());
  }
  b(s.world, {"world", "", kAny, "gravity, ground, obstacles, downwash, wind, ground effect, site"});
  b(s.limits, {"limits", "", kAny, "a run whose state leaves these stops as diverged"});
  b(s.outputs, {"outputs"});
  b(s.expectations, {"expectations", "", kAny, "what must hold at the end"});
  b(s.faults, {"faults", "", kAny, "what breaks, and when (docs/faults.md)"});
}

GroupRef scenario_group(ScenarioSpec& s) {
  GroupRef g = group_of(s);
  g.prepare = [&s](const std::vector<std::string>& keys) {
    s.listed = std::find(keys.begin(), keys.end(), "vehicles") != keys.end();
    if (!s.listed) s.vehicles.resize(1);
  };
  g.misplaced = [&s](std::string_view key) -> std::string {
    if (!s.listed || std::find(kVehicleKeys.begin(), kVehicleKeys.end(), key) == kVehicleKeys.end()) return "";
    return "'" + std::string(key) + "' belongs in each entry of 'vehicles' (this scenario lists its vehicles)";
  };
  return g;
}

}  // namespace quadsim
