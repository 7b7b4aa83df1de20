#include "quadsim/scenario/expectations.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "quadsim/controllers/metrics.hpp"
#include "quadsim/scenario/telemetry.hpp"

namespace quadsim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string describe(const ContactEvent& e) {
  return e.other + " at " + format(e.t_s) + " s" + (e.part.empty() ? "" : " (" + e.part + ")");
}

bool ignored(const NoCollision& e, const std::string& name) {
  return std::find(e.ignore.begin(), e.ignore.end(), name) != e.ignore.end();
}

const Obstacle& obstacle_named(const Scenario& s, const std::string& name) {
  for (const Obstacle& o : s.sim.world.obstacles) {
    if (o.name == name) return o;
  }
  throw std::invalid_argument("no obstacle named " + name);  // the loader checked the names
}

// Angle between z_B and z_W [deg]; atan2 rather than acos(R_22), which loses small angles.
double tilt_deg(const RigidBodyState& s) {
  const Eigen::Vector3d z_B_in_W = s.q_WB.toRotationMatrix().col(2);
  return std::atan2(z_B_in_W.head<2>().norm(), z_B_in_W.z()) * kRadToDeg;
}

struct Evaluator {
  const Scenario& scenario;
  const FlightRecord& record;

  ExpectationResult operator()(const NoCollision& e) const {
    for (const ContactEvent& c : record.contacts) {
      if (c.phase == ContactPhase::begin && e.window.contains(c.t_s) && !ignored(e, c.other)) {
        return {"", false, c.t_s, "contact with " + describe(c)};
      }
    }
    return {"", true, kNaN, "no contact"};
  }

  ExpectationResult operator()(const CollidesWith& e) const {
    const ContactEvent* outside = nullptr;
    for (const ContactEvent& c : record.contacts) {
      if (c.phase != ContactPhase::begin || c.other != e.name || (!e.part.empty() && c.part != e.part)) continue;
      if (e.window.contains(c.t_s)) return {"", true, c.t_s, "contact with " + describe(c)};
      if (!outside) outside = &c;
    }
    return {"", false, outside ? outside->t_s : kNaN,
            outside ? "contact only outside the window: " + describe(*outside) : "no contact with " + e.name};
  }

  ExpectationResult operator()(const FinalPosition& e) const {
    const Eigen::Vector3d p = record.log.back().state.p_W;
    const double error_m = (p - e.p_W_m).norm();
    std::ostringstream detail;
    detail << "ended at (" << p.x() << ", " << p.y() << ", " << p.z() << "), " << error_m << " m away";
    return {"", error_m <= e.tolerance_m, error_m, detail.str()};
  }

  ExpectationResult operator()(const MaxTilt& e) const {
    double worst_deg = 0.0, at_s = kNaN;
    for (const LogRow& row : record.log) {
      if (!e.window.contains(row.t_s)) continue;
      const double tilt = tilt_deg(row.state);
      if (tilt > worst_deg || std::isnan(at_s)) worst_deg = tilt, at_s = row.t_s;
    }
    if (std::isnan(at_s)) return {"", false, kNaN, "no logged sample in the window"};
    return {"", worst_deg <= e.max_deg, worst_deg, "max tilt " + format(worst_deg) + " deg at " + format(at_s) + " s"};
  }

  ExpectationResult operator()(const MinClearance& e) const {
    double worst_m = std::numeric_limits<double>::infinity(), at_s = kNaN;
    std::string closest;
    for (const std::string& name : e.obstacles) {
      const Obstacle& o = obstacle_named(scenario, name);
      for (const LogRow& row : record.log) {
        const double clearance = distance_to_obstacle_m(o, row.state.p_W) - record.vehicle_radius_m;
        if (clearance < worst_m) worst_m = clearance, at_s = row.t_s, closest = name;
      }
    }
    return {"", worst_m >= e.min_m, worst_m,
            "min clearance " + format(worst_m) + " m to " + closest + " at " + format(at_s) + " s"};
  }

  ExpectationResult operator()(const MetricBound& e) const {
    const SignalSeries s = signal_series(record.log, e.signal);
    double value = kNaN;
    try {
      value = metric_value(e, s);
    } catch (const std::invalid_argument& error) {
      return {"", false, kNaN, error.what()};
    }
    return {"", value <= e.max, value, std::string(to_string(e.metric)) + " = " + format(value)};
  }

  static double metric_value(const MetricBound& e, const SignalSeries& s) {
    switch (e.metric) {
      case MetricKind::overshoot_percent:
        return step_metrics(s.t_s, s.reference, s.actual, e.settling_band).overshoot_percent;
      case MetricKind::settling_time_s:
        return step_metrics(s.t_s, s.reference, s.actual, e.settling_band).settling_time_s;
      case MetricKind::rise_time_s:
        return step_metrics(s.t_s, s.reference, s.actual, e.settling_band).rise_time_s;
      case MetricKind::steady_state_error:
        return steady_state_error(s.t_s, s.reference, s.actual, e.window_s);
      case MetricKind::rms_error:
        return tracking_metrics(s.t_s, s.reference, s.actual, e.window.after_s, e.window.before_s).rms_error;
      case MetricKind::max_error:
        return tracking_metrics(s.t_s, s.reference, s.actual, e.window.after_s, e.window.before_s).max_error;
    }
    return kNaN;
  }
};

}  // namespace

std::vector<ExpectationResult> evaluate_expectations(const Scenario& scenario, const FlightRecord& record) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : scenario.expectations) {
    ExpectationResult r = std::visit(Evaluator{scenario, record}, e.kind);
    r.label = e.label;
    results.push_back(std::move(r));
  }
  return results;
}

double bounding_radius_m(const MeshAsset& mesh) {
  double r2 = 0.0;
  for (const MeshPart& part : mesh.parts) {
    for (const Eigen::Vector3f& p : part.positions_m) r2 = std::max(r2, p.cast<double>().squaredNorm());
  }
  return std::sqrt(r2);
}

double distance_to_obstacle_m(const Obstacle& o, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_O = o.q_WO.conjugate() * (p_W - o.p_W_m);
  // Outside: length of the positive parts; inside: the largest (least negative) part.
  const auto from_excess = [](const auto& excess) {
    return excess.maxCoeff() > 0.0 ? excess.cwiseMax(0.0).matrix().norm() : excess.maxCoeff();
  };
  if (const auto* box = std::get_if<BoxShape>(&o.shape)) {
    return from_excess((p_O.cwiseAbs() - box->half_extents_m).array());
  }
  if (const auto* sphere = std::get_if<SphereShape>(&o.shape)) return p_O.norm() - sphere->radius_m;
  if (const auto* cylinder = std::get_if<CylinderShape>(&o.shape)) {
    const Eigen::Array2d excess(p_O.head<2>().norm() - cylinder->radius_m, std::abs(p_O.z()) - cylinder->half_height_m);
    return from_excess(excess);
  }
  if (const auto* capsule = std::get_if<CapsuleShape>(&o.shape)) {
    const double z = std::clamp(p_O.z(), -capsule->half_height_m, capsule->half_height_m);
    return (p_O - Eigen::Vector3d(0.0, 0.0, z)).norm() - capsule->radius_m;
  }
  throw std::invalid_argument("no analytic distance to the mesh obstacle " + o.name);
}

SignalSeries signal_series(std::span<const LogRow> log, TrackedSignal signal) {
  SignalSeries s;
  const auto axis = static_cast<int>(signal);
  for (const LogRow& row : log) {
    s.t_s.push_back(row.t_s);
    if (axis < 3) {
      s.reference.push_back(row.reference.p_W[axis]);
      s.actual.push_back(row.state.p_W[axis]);
      continue;
    }
    const int angle = axis - 3;
    s.reference.push_back(angle == 2 ? psi_reference_rad(row.reference) : row.reference.eta_d[angle]);
    s.actual.push_back(row.eta[angle]);
  }
  return s;
}

}  // namespace quadsim
