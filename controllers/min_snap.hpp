#pragma once
// Minimum-snap trajectories through waypoints (Mellinger and Kumar 2011): per axis, the
// piecewise polynomial that minimises the integral of the squared snap (the fourth
// derivative) through the waypoints at the given segment times, starting and ending at
// rest (velocity, acceleration and jerk zero). Its Euler-Lagrange equation makes each
// piece a polynomial of degree 7 and the whole continuous to the sixth derivative at the
// interior waypoints, which, with the waypoints and the rest conditions, is a square
// linear system of 8 equations per segment (docs/controllers.md, "Minimum-snap references").

#include <Eigen/Core>
#include <vector>

namespace quadsim {

class MinSnapTrajectory {
 public:
  // Through points (at least two) with segment_s[i] the time from point i to point i + 1
  // (each > 0), starting at t_start_s. Throws std::invalid_argument otherwise.
  MinSnapTrajectory(const std::vector<Eigen::Vector3d>& points_W_m, const std::vector<double>& segment_s,
                    double t_start_s);

  // The order-th time derivative at t (0 position [m], 1 velocity [m/s], 2 acceleration,
  // 3 jerk, 4 snap, up to 7), W: the first point before t_start_s and the last after the
  // end, at rest.
  Eigen::Vector3d derivative(double t_s, int order) const;
  // The same on segment i at its normalised time s in [0, 1], for the knots' continuity.
  Eigen::Vector3d segment_derivative(std::size_t i, double s, int order) const;

  std::size_t segments() const { return coefficients_.size(); }
  double start_s() const { return knots_s_.front(); }
  double end_s() const { return knots_s_.back(); }
  const std::vector<double>& knots_s() const { return knots_s_; }

 private:
  std::vector<double> knots_s_;  // t_start, then each segment's end [s]
  // Per segment, p(s) = sum_j c_j s^j with s = (t - t_i) / T_i: row j holds c_j (x, y, z).
  std::vector<Eigen::Matrix<double, 8, 3>> coefficients_;
};

// The time allocation rule: T_i = max(|p_{i+1} - p_i| / speed, min_segment_s), the
// straight-line distance at the mean speed, each segment at least min_segment_s long.
std::vector<double> segment_times_s(const std::vector<Eigen::Vector3d>& points_W_m, double speed_m_s,
                                    double min_segment_s);

}  // namespace quadsim
