#include "quadsim/scenario/run/monitors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/world/geometry.hpp"

namespace quadsim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// The vehicles' names, for what is said of contacts between them.
using VehicleNames = std::vector<std::string>;

// "wall at 1.2 s (rotor_1)"; between vehicles "b at 1.2 s (rotor_1 on its rotor_3)".
std::string describe(const ContactEvent& e) {
  std::string parts = e.part + (e.other_part.empty() ? "" : " on its " + e.other_part);
  return e.other + " at " + format(e.t_s) + " s" + (parts.empty() ? "" : " (" + parts + ")");
}

// The same contact as the other vehicle of a vehicle pair sees it.
ContactEvent mirrored(const ContactEvent& e, const SimModel& model) {
  ContactEvent m = e;
  m.vehicle = e.other_vehicle;
  m.other_vehicle = e.vehicle;
  m.other_id = model.vehicle_body_id(e.vehicle);
  m.other = model.body_name(m.other_id);
  std::swap(m.part, m.other_part);
  m.n_W = -e.n_W;
  return m;
}

// Angle between z_B and z_W [deg]; atan2 rather than acos(R_22), which loses small angles.
double tilt_deg(const RigidBodyState& s) {
  const Eigen::Vector3d z_B_in_W = s.q_WB.toRotationMatrix().col(2);
  return std::atan2(z_B_in_W.head<2>().norm(), z_B_in_W.z()) * kRadToDeg;
}

const Obstacle& obstacle_named(const WorldDesc& world, const std::string& name) {
  for (const Obstacle& o : world.obstacles) {
    if (o.name == name) return o;
  }
  throw std::invalid_argument("no obstacle named " + name);  // the loader checked the names
}

}  // namespace

double psi_reference_rad(const Reference& r) { return r.attitude_direct ? r.eta_d.z() : r.psi_rad; }

double set_point(const Reference& r, TrackedSignal signal) {
  const auto axis = static_cast<int>(signal);
  if (axis < 3) return r.p_W[axis];
  return axis == 5 ? psi_reference_rad(r) : r.eta_d[axis - 3];
}

SignalSample signal_sample(const LogRow& row, TrackedSignal signal) {
  const auto axis = static_cast<int>(signal);
  const double actual = axis < 3 ? row.state.p_W[axis] : row.eta[axis - 3];
  return {row.t_s, set_point(row.reference, signal), actual};
}

// --- expectations ----------------------------------------------------------------------------

// One expectation's judgement so far.
// Rows and contacts reach it as its vehicle sees them: its own, or every vehicle's (and
// each contact between two vehicles once from each side) when it judges them all.
struct ExpectationMonitor::Judge {
  virtual ~Judge() = default;
  virtual void on_row(int /*vehicle*/, const LogRow&) {}
  virtual void on_contact(const ContactEvent&) {}
  virtual ExpectationResult result() const = 0;
  int vehicle = 0;
  std::string label;
  // With several vehicles, "NAME: " before what it says of one of them; else "".
  std::string about(int v) const { return names.size() > 1 ? names[static_cast<std::size_t>(v)] + ": " : ""; }
  VehicleNames names;
};

namespace {

using Judge = ExpectationMonitor::Judge;

struct NoCollisionJudge final : Judge {
  explicit NoCollisionJudge(NoCollision e) : e(std::move(e)) {}
  bool ignored(const std::string& body) const { return std::find(e.ignore.begin(), e.ignore.end(), body) != e.ignore.end(); }
  void on_contact(const ContactEvent& c) override {
    // Between two vehicles, ignoring either ignores the contact.
    const bool skip = ignored(c.other) || (c.other_vehicle >= 0 && ignored(names[static_cast<std::size_t>(c.vehicle)]));
    if (c.phase == ContactPhase::begin && e.window.contains(c.t_s) && !skip && !first) {
      first = std::pair(c.t_s, about(c.vehicle) + "contact with " + describe(c));
    }
  }
  ExpectationResult result() const override {
    if (first) return {"", false, first->first, first->second};
    return {"", true, kNaN, "no contact"};
  }
  NoCollision e;
  std::optional<std::pair<double, std::string>> first;
};

struct CollidesWithJudge final : Judge {
  explicit CollidesWithJudge(CollidesWith e) : e(std::move(e)) {}
  void on_contact(const ContactEvent& c) override {
    if (c.phase != ContactPhase::begin || c.other != e.name || (!e.part.empty() && c.part != e.part)) return;
    auto& slot = e.window.contains(c.t_s) ? inside : outside;
    if (!slot) slot = std::pair(c.t_s, std::pair(about(c.vehicle), describe(c)));
  }
  ExpectationResult result() const override {
    if (inside) return {"", true, inside->first, inside->second.first + "contact with " + inside->second.second};
    if (outside) {
      return {"", false, outside->first,
              outside->second.first + "contact only outside the window: " + outside->second.second};
    }
    return {"", false, kNaN, "no contact with " + e.name};
  }
  CollidesWith e;
  // When, and who touched what: ("NAME: " or "", describe()).
  std::optional<std::pair<double, std::pair<std::string, std::string>>> inside, outside;
};

struct FinalPositionJudge final : Judge {
  explicit FinalPositionJudge(FinalPosition e) : e(std::move(e)) {}
  void on_row(int, const LogRow& row) override { last = row.state.p_W; }
  ExpectationResult result() const override {
    const Eigen::Vector3d& p = *last;
    const double error_m = (p - e.p_W_m).norm();
    std::ostringstream detail;
    detail << "ended at (" << p.x() << ", " << p.y() << ", " << p.z() << "), " << error_m << " m away";
    return {"", error_m <= e.tolerance_m, error_m, detail.str()};
  }
  FinalPosition e;
  std::optional<Eigen::Vector3d> last;
};

struct MaxTiltJudge final : Judge {
  explicit MaxTiltJudge(MaxTilt e) : e(std::move(e)) {}
  void on_row(int v, const LogRow& row) override {
    if (!e.window.contains(row.t_s)) return;
    const double tilt = tilt_deg(row.state);
    if (tilt > worst_deg || std::isnan(at_s)) worst_deg = tilt, at_s = row.t_s, who = v;
  }
  ExpectationResult result() const override {
    if (std::isnan(at_s)) return {"", false, kNaN, "no logged sample in the window"};
    return {"", worst_deg <= e.max_deg, worst_deg,
            about(who) + "max tilt " + format(worst_deg) + " deg at " + format(at_s) + " s"};
  }
  MaxTilt e;
  double worst_deg = 0.0, at_s = kNaN;
  int who = 0;
};

// The lowest loaded battery voltage in the window.
struct MinBatteryVoltageJudge final : Judge {
  explicit MinBatteryVoltageJudge(MinBatteryVoltage e) : e(e) {}
  void on_row(int v, const LogRow& row) override {
    if (!e.window.contains(row.t_s)) return;
    if (row.power.supply_V < lowest_V || std::isnan(at_s)) lowest_V = row.power.supply_V, at_s = row.t_s, who = v;
  }
  ExpectationResult result() const override {
    if (std::isnan(at_s)) return {"", false, kNaN, "no logged sample in the window"};
    return {"", lowest_V >= e.min_V, lowest_V,
            about(who) + "lowest battery voltage " + format(lowest_V) + " V at " + format(at_s) + " s"};
  }
  MinBatteryVoltage e;
  double lowest_V = kInf, at_s = kNaN;
  int who = 0;
};

// The closest approach to each obstacle; the worst of them, obstacles in their order.
struct MinClearanceJudge final : Judge {
  MinClearanceJudge(MinClearance e, const SimModel& model) : e(std::move(e)) {
    for (const std::string& name : this->e.obstacles) {
      obstacles.push_back({&obstacle_named(model.config.world, name), kInf, kNaN, 0});
    }
    for (const VehicleConstants& v : model.vehicles) radius_m.push_back(v.radius_m);
  }
  void on_row(int v, const LogRow& row) override {
    for (Closest& c : obstacles) {
      const double clearance =
          distance_to_obstacle_m(*c.obstacle, row.state.p_W) - radius_m[static_cast<std::size_t>(v)];
      if (clearance < c.worst_m) c.worst_m = clearance, c.at_s = row.t_s, c.who = v;
    }
  }
  ExpectationResult result() const override {
    const Closest* worst = &obstacles.front();
    for (const Closest& c : obstacles) {
      if (c.worst_m < worst->worst_m) worst = &c;
    }
    return {"", worst->worst_m >= e.min_m, worst->worst_m,
            about(worst->who) + "min clearance " + format(worst->worst_m) + " m to " + worst->obstacle->name + " at " +
                format(worst->at_s) + " s"};
  }
  struct Closest {
    const Obstacle* obstacle;
    double worst_m, at_s;
    int who;
  };
  MinClearance e;
  std::vector<double> radius_m;  // per vehicle
  std::vector<Closest> obstacles;
};

// The closest approach of any two listed vehicles, judged at each logged tick once the
// last of them has logged its row (the recorder logs the vehicles in order).
struct MinSeparationJudge final : Judge {
  MinSeparationJudge(MinSeparation e, int vehicle_count)
      : e(std::move(e)), p_W_m(static_cast<std::size_t>(vehicle_count)) {}
  void on_row(int v, const LogRow& row) override {
    p_W_m[static_cast<std::size_t>(v)] = row.state.p_W;
    if (v != e.vehicles.back()) return;
    for (std::size_t i = 0; i < e.vehicles.size(); ++i) {
      for (std::size_t j = i + 1; j < e.vehicles.size(); ++j) {
        const int a = e.vehicles[i], b = e.vehicles[j];
        const double d_m = (p_W_m[static_cast<std::size_t>(a)] - p_W_m[static_cast<std::size_t>(b)]).norm();
        if (d_m < worst_m) worst_m = d_m, at_s = row.t_s, pair = {a, b};
      }
    }
  }
  ExpectationResult result() const override {
    if (std::isnan(at_s)) return {"", false, kNaN, "no logged sample"};
    return {"", worst_m >= e.min_m, worst_m,
            "min separation " + format(worst_m) + " m between " + names[static_cast<std::size_t>(pair.first)] +
                " and " + names[static_cast<std::size_t>(pair.second)] + " at " + format(at_s) + " s"};
  }
  MinSeparation e;
  std::vector<Eigen::Vector3d> p_W_m;  // per vehicle, at the tick being logged
  double worst_m = kInf, at_s = kNaN;
  std::pair<int, int> pair{0, 0};
};

// Where each vehicle's first fault began: its position at the first row with one active.
struct FaultOrigins {
  explicit FaultOrigins(int vehicle_count) : p_W_m(static_cast<std::size_t>(vehicle_count)) {}
  void on_row(int v, const LogRow& row) {
    std::optional<Eigen::Vector3d>& p = p_W_m[static_cast<std::size_t>(v)];
    if (!p && row.faults_active != 0) p = row.state.p_W;
  }
  const std::optional<Eigen::Vector3d>& of(int v) const { return p_W_m[static_cast<std::size_t>(v)]; }
  std::vector<std::optional<Eigen::Vector3d>> p_W_m;
};

double horizontal_m(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).head<2>().norm(); }

// The vehicles a judge answers for: its own, or every one.
std::vector<int> judged(const Judge& j) {
  if (j.vehicle != kAllVehicles) return {j.vehicle};
  std::vector<int> all(j.names.size());
  for (std::size_t v = 0; v < all.size(); ++v) all[v] = static_cast<int>(v);
  return all;
}

// Over the judged vehicles: the first that failed, else the largest measured value.
template <class Of>
ExpectationResult worst_of(const Judge& j, Of&& of) {
  std::optional<ExpectationResult> worst;
  for (const int v : judged(j)) {
    ExpectationResult r = of(v);
    if (!r.passed) return r;
    if (!worst || r.measured > worst->measured) worst = std::move(r);
  }
  return *worst;
}

// Each vehicle's first touchdown in the window (after its fault began, when measured from
// there), its descent speed taken from the row before the contact's tick.
struct LandedJudge final : Judge {
  struct Track {
    double last_t_s = kNaN, last_vz_m_s = 0.0, previous_vz_m_s = 0.0;
    Eigen::Vector3d last_p_W_m = Eigen::Vector3d::Zero();
    std::optional<std::pair<double, Eigen::Vector3d>> touchdown;  // (t_s, p_W_m)
    double descent_m_s = 0.0;
  };
  LandedJudge(Landed e, int vehicle_count)
      : e(std::move(e)), origins(vehicle_count), tracks(static_cast<std::size_t>(vehicle_count)) {}
  bool from_fault() const { return e.p_W_m.empty(); }
  void on_row(int v, const LogRow& row) override {
    origins.on_row(v, row);
    Track& t = tracks[static_cast<std::size_t>(v)];
    t.previous_vz_m_s = t.last_vz_m_s;
    t.last_vz_m_s = row.state.v_W.z();
    t.last_t_s = row.t_s;
    t.last_p_W_m = row.state.p_W;
  }
  void on_contact(const ContactEvent& c) override {
    Track& t = tracks[static_cast<std::size_t>(c.vehicle)];
    if (c.phase != ContactPhase::begin || c.other != kGroundName || t.touchdown || !e.window.contains(c.t_s)) return;
    if (from_fault() && !origins.of(c.vehicle)) return;
    t.touchdown = std::pair(c.t_s, t.last_p_W_m);
    t.descent_m_s = -(t.last_t_s == c.t_s ? t.previous_vz_m_s : t.last_vz_m_s);
  }
  ExpectationResult result() const override {
    return worst_of(*this, [this](int v) { return of(v); });
  }
  ExpectationResult of(int v) const {
    const Track& t = tracks[static_cast<std::size_t>(v)];
    const std::optional<Eigen::Vector3d> point =
        from_fault() ? origins.of(v) : std::optional(Eigen::Vector3d(e.p_W_m[0], e.p_W_m[1], e.p_W_m[2]));
    if (!point) return {"", false, kNaN, about(v) + "no fault began"};
    if (!t.touchdown) return {"", false, kNaN, about(v) + "no touchdown on the ground in the window"};
    const double d_m = horizontal_m(t.touchdown->second, *point);
    const bool passed = d_m <= e.within_m && t.descent_m_s <= e.max_vertical_speed_m_s;
    return {"", passed, d_m,
            about(v) + "touched down at " + format(t.touchdown->first) + " s, " + format(d_m) + " m away, descending at " +
                format(t.descent_m_s) + " m/s"};
  }
  Landed e;
  FaultOrigins origins;
  std::vector<Track> tracks;
};

// The farthest each vehicle got, horizontally, from where its fault began.
struct NoFlyAwayJudge final : Judge {
  NoFlyAwayJudge(NoFlyAway e, int vehicle_count)
      : e(e), origins(vehicle_count), farthest_m(static_cast<std::size_t>(vehicle_count), 0.0),
        at_s(static_cast<std::size_t>(vehicle_count), kNaN) {}
  void on_row(int v, const LogRow& row) override {
    origins.on_row(v, row);
    if (!origins.of(v)) return;
    const auto i = static_cast<std::size_t>(v);
    const double d_m = horizontal_m(row.state.p_W, *origins.of(v));
    if (d_m > farthest_m[i] || std::isnan(at_s[i])) farthest_m[i] = d_m, at_s[i] = row.t_s;
  }
  ExpectationResult result() const override {
    return worst_of(*this, [this](int v) -> ExpectationResult {
      const auto i = static_cast<std::size_t>(v);
      if (!origins.of(v)) return {"", false, kNaN, about(v) + "no fault began"};
      return {"", farthest_m[i] <= e.max_m, farthest_m[i],
              about(v) + "farthest " + format(farthest_m[i]) + " m from where the fault began, at " + format(at_s[i]) + " s"};
    });
  }
  NoFlyAway e;
  FaultOrigins origins;
  std::vector<double> farthest_m, at_s;
};

// The lowest the centre of mass got inside the window.
struct MinAltitudeJudge final : Judge {
  explicit MinAltitudeJudge(MinAltitude e) : e(e) {}
  void on_row(int v, const LogRow& row) override {
    if (!e.window.contains(row.t_s)) return;
    if (row.state.p_W.z() < lowest_m || std::isnan(at_s)) lowest_m = row.state.p_W.z(), at_s = row.t_s, who = v;
  }
  ExpectationResult result() const override {
    if (std::isnan(at_s)) return {"", false, kNaN, "no logged sample in the window"};
    return {"", lowest_m >= e.min_m, lowest_m, about(who) + "lowest z " + format(lowest_m) + " m at " + format(at_s) + " s"};
  }
  MinAltitude e;
  double lowest_m = kInf, at_s = kNaN;
  int who = 0;
};

struct MetricJudge final : Judge {
  MetricJudge(MetricBound e, double r_final)
      : e(e), step(r_final, e.settling_band), steady(e.window_s), tracking(e.window.after_s, e.window.before_s) {}
  void on_row(int, const LogRow& row) override {
    const SignalSample s = signal_sample(row, e.signal);
    switch (e.metric) {
      case MetricKind::overshoot_percent:
      case MetricKind::settling_time_s:
      case MetricKind::rise_time_s:
        step.add(s.t_s, s.reference, s.actual);
        break;
      case MetricKind::steady_state_error:
        steady.add(s.t_s, s.reference, s.actual);
        break;
      case MetricKind::rms_error:
      case MetricKind::max_error:
        tracking.add(s.t_s, s.reference, s.actual);
        break;
    }
  }
  double value() const {
    switch (e.metric) {
      case MetricKind::overshoot_percent:
        return step.result().overshoot_percent;
      case MetricKind::settling_time_s:
        return step.result().settling_time_s;
      case MetricKind::rise_time_s:
        return step.result().rise_time_s;
      case MetricKind::steady_state_error:
        return steady.value();
      case MetricKind::rms_error:
        return tracking.result().rms_error;
      case MetricKind::max_error:
        return tracking.result().max_error;
    }
    return kNaN;
  }
  ExpectationResult result() const override {
    try {
      const double v = value();
      return {"", v >= e.min && v <= e.max, v, std::string(name_of(e.metric)) + " = " + format(v)};
    } catch (const std::invalid_argument& error) {
      return {"", false, kNaN, error.what()};
    }
  }
  MetricBound e;
  StepAccumulator step;
  SteadyStateError steady;
  TrackingAccumulator tracking;
};

std::unique_ptr<Judge> judge_for(const Scenario& s, const Expectation& x) {
  return std::visit(
      [&](const auto& e) -> std::unique_ptr<Judge> {
        using E = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<E, NoCollision>) return std::make_unique<NoCollisionJudge>(e);
        if constexpr (std::is_same_v<E, CollidesWith>) return std::make_unique<CollidesWithJudge>(e);
        if constexpr (std::is_same_v<E, FinalPosition>) return std::make_unique<FinalPositionJudge>(e);
        if constexpr (std::is_same_v<E, MaxTilt>) return std::make_unique<MaxTiltJudge>(e);
        if constexpr (std::is_same_v<E, MinClearance>) return std::make_unique<MinClearanceJudge>(e, *s.model);
        if constexpr (std::is_same_v<E, MinBatteryVoltage>) return std::make_unique<MinBatteryVoltageJudge>(e);
        if constexpr (std::is_same_v<E, Landed>) return std::make_unique<LandedJudge>(e, s.model->vehicle_count());
        if constexpr (std::is_same_v<E, NoFlyAway>) return std::make_unique<NoFlyAwayJudge>(e, s.model->vehicle_count());
        if constexpr (std::is_same_v<E, MinAltitude>) return std::make_unique<MinAltitudeJudge>(e);
        if constexpr (std::is_same_v<E, MinSeparation>) {
          return std::make_unique<MinSeparationJudge>(e, s.model->vehicle_count());
        }
        if constexpr (std::is_same_v<E, MetricBound>) {
          return std::make_unique<MetricJudge>(e, set_point(final_reference(s, x.vehicle), e.signal));
        }
      },
      x.kind);
}

}  // namespace

ExpectationMonitor::ExpectationMonitor(const Scenario& s) {
  VehicleNames names;
  for (const VehicleConfig& v : s.model->config.vehicles) names.push_back(v.name);
  for (const Expectation& x : s.expectations) {
    judges_.push_back(judge_for(s, x));
    judges_.back()->vehicle = x.vehicle;
    judges_.back()->label = x.label;
    judges_.back()->names = names;
  }
}

ExpectationMonitor::~ExpectationMonitor() = default;

std::int64_t ExpectationMonitor::observe(const SimModel&, const SimData&) { return kNeverTick; }

void ExpectationMonitor::observe_contacts(const SimModel& model, const SimData& data) {
  for (const ContactEvent& c : data.contacts) {
    if (c.phase == ContactPhase::persist) continue;
    for (auto& j : judges_) {
      if (j->vehicle == kAllVehicles || j->vehicle == c.vehicle) j->on_contact(c);
    }
    if (c.other_vehicle < 0) continue;
    const ContactEvent other_side = mirrored(c, model);
    for (auto& j : judges_) {
      if (j->vehicle == kAllVehicles || j->vehicle == other_side.vehicle) j->on_contact(other_side);
    }
  }
}

void ExpectationMonitor::on_row(int vehicle, const LogRow& row) {
  for (auto& j : judges_) {
    if (j->vehicle == kAllVehicles || j->vehicle == vehicle) j->on_row(vehicle, row);
  }
}

std::vector<ExpectationResult> ExpectationMonitor::results() const {
  std::vector<ExpectationResult> out;
  for (const auto& j : judges_) {
    out.push_back(j->result());
    out.back().label = j->label;
  }
  return out;
}

// --- summary metrics -------------------------------------------------------------------------

FlightMetrics::FlightMetrics(const Scenario& s) {
  for (int v = 0; v < s.model->vehicle_count(); ++v) {
    const Reference r0 = initial_reference(s, v), r1 = final_reference(s, v);
    std::vector<Signal>& signals = vehicles_.emplace_back();
    for (std::size_t i = 0; i < EnumNames<TrackedSignal>::names.size(); ++i) {
      const auto signal = static_cast<TrackedSignal>(i);
      Signal& sig = signals.emplace_back(Signal{signal, TrackingAccumulator(-kInf, kInf), std::nullopt});
      if (set_point(r0, signal) != set_point(r1, signal)) sig.step.emplace(set_point(r1, signal));
    }
  }
}

void FlightMetrics::on_row(int vehicle, const LogRow& row) {
  for (Signal& s : vehicles_[static_cast<std::size_t>(vehicle)]) {
    const SignalSample x = signal_sample(row, s.signal);
    s.tracking.add(x.t_s, x.reference, x.actual);
    if (s.step) s.step->add(x.t_s, x.reference, x.actual);
  }
}

std::vector<SignalMetrics> FlightMetrics::results(int vehicle) const {
  std::vector<SignalMetrics> out;
  for (const Signal& s : vehicles_[static_cast<std::size_t>(vehicle)]) {
    try {
      SignalMetrics m{s.signal, s.tracking.result(), std::nullopt};
      if (s.step) m.step = s.step->result();
      out.push_back(m);
    } catch (const std::invalid_argument&) {
      // Fewer than two rows, or a step that the run never reached: no metrics.
    }
  }
  return out;
}

std::vector<SignalMetrics> FlightMetrics::layout(int vehicle) const {
  std::vector<SignalMetrics> out;
  for (const Signal& s : vehicles_[static_cast<std::size_t>(vehicle)]) {
    SignalMetrics m{s.signal, TrackingMetrics{}, std::nullopt};
    if (s.step) m.step = StepMetrics{};
    out.push_back(m);
  }
  return out;
}

std::vector<std::pair<std::string_view, double>> metric_fields(const SignalMetrics& m) {
  std::vector<std::pair<std::string_view, double>> out{{"rms_error", m.tracking.rms_error},
                                                       {"max_error", m.tracking.max_error}};
  if (!m.step) return out;
  const StepMetrics& s = *m.step;
  out.insert(out.end(), {{"t_step_s", s.t_step_s},
                         {"rise_time_s", s.rise_time_s},
                         {"settling_time_s", s.settling_time_s},
                         {"overshoot_percent", s.overshoot_percent},
                         {"steady_state_error", s.steady_state_error}});
  return out;
}

// --- contacts and trace --------------------------------------------------------------------

std::int64_t ContactLog::observe(const SimModel&, const SimData&) { return kNeverTick; }

void ContactLog::observe_contacts(const SimModel&, const SimData& data) {
  for (const ContactEvent& e : data.contacts) {
    if (e.phase == ContactPhase::persist) continue;
    if (events_.size() < max_events_) {
      events_.push_back(e);
    } else {
      ++dropped_;
    }
  }
}

// 100 Hz from a 1 kHz log: plenty for a figure.
constexpr std::size_t kTraceEvery = 10;

Trace::Trace(int vehicle_count) {
  const auto n = static_cast<std::size_t>(vehicle_count);
  vehicles_.assign(n, Thinned<LogRow>(kTraceEvery, std::max<std::size_t>(512, 8192 / n)));
}

void Trace::on_row(int vehicle, const LogRow& row) { vehicles_[static_cast<std::size_t>(vehicle)].add(row); }

std::span<const LogRow> Trace::rows(int vehicle) const {
  const auto v = static_cast<std::size_t>(vehicle);
  return v < vehicles_.size() ? vehicles_[v].items() : std::span<const LogRow>();
}

}  // namespace quadsim
