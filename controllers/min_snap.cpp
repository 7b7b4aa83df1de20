#include "quadsim/controllers/min_snap.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadsim {

namespace {

constexpr int kCoefficients = 8;  // degree 7

// The row that, dotted with a segment's coefficients, gives its order-th time derivative
// at normalised time s on a segment of duration T: d^k/dt^k s^j = j!/(j-k)! s^(j-k) / T^k.
Eigen::Matrix<double, 1, kCoefficients> derivative_row(int order, double s, double T) {
  Eigen::Matrix<double, 1, kCoefficients> row = Eigen::Matrix<double, 1, kCoefficients>::Zero();
  for (int j = order; j < kCoefficients; ++j) {
    double falling = 1.0;
    for (int m = 0; m < order; ++m) falling *= j - m;
    row[j] = falling * std::pow(s, j - order) / std::pow(T, order);
  }
  return row;
}

}  // namespace

MinSnapTrajectory::MinSnapTrajectory(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& T,
                                     double t_start_s) {
  if (points.size() < 2) throw std::invalid_argument("a minimum-snap trajectory needs at least two points");
  if (T.size() + 1 != points.size()) throw std::invalid_argument("one segment time per pair of points");
  if (std::any_of(T.begin(), T.end(), [](double t) { return !(t > 0.0); })) {
    throw std::invalid_argument("every segment time must be > 0");
  }
  const int M = static_cast<int>(T.size());
  const int n = kCoefficients * M;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 3);
  int row = 0;
  const auto at = [&](int segment, int order, double s) {
    A.block(row, kCoefficients * segment, 1, kCoefficients) += derivative_row(order, s, T[static_cast<std::size_t>(segment)]);
  };
  for (int i = 0; i < M; ++i) {  // each segment from its point to the next
    at(i, 0, 0.0);
    b.row(row++) = points[static_cast<std::size_t>(i)].transpose();
    at(i, 0, 1.0);
    b.row(row++) = points[static_cast<std::size_t>(i) + 1].transpose();
  }
  for (int k = 1; k <= 3; ++k) {  // at rest at both ends
    at(0, k, 0.0);
    ++row;
    at(M - 1, k, 1.0);
    ++row;
  }
  for (int i = 0; i + 1 < M; ++i) {  // continuous to the sixth derivative at interior points
    for (int k = 1; k <= 6; ++k) {
      at(i, k, 1.0);
      A.block(row, kCoefficients * (i + 1), 1, kCoefficients) -= derivative_row(k, 0.0, T[static_cast<std::size_t>(i) + 1]);
      ++row;
    }
  }
  const Eigen::MatrixXd c = A.fullPivLu().solve(b);
  knots_s_.push_back(t_start_s);
  for (int i = 0; i < M; ++i) {
    knots_s_.push_back(knots_s_.back() + T[static_cast<std::size_t>(i)]);
    coefficients_.push_back(c.block<kCoefficients, 3>(kCoefficients * i, 0));
  }
}

Eigen::Vector3d MinSnapTrajectory::segment_derivative(std::size_t i, double s, int order) const {
  const double T = knots_s_[i + 1] - knots_s_[i];
  return (derivative_row(order, s, T) * coefficients_[i]).transpose();
}

Eigen::Vector3d MinSnapTrajectory::derivative(double t_s, int order) const {
  if (t_s <= start_s()) return order == 0 ? segment_derivative(0, 0.0, 0) : Eigen::Vector3d::Zero();
  if (t_s >= end_s()) return order == 0 ? segment_derivative(segments() - 1, 1.0, 0) : Eigen::Vector3d::Zero();
  const auto after = std::upper_bound(knots_s_.begin(), knots_s_.end(), t_s);
  const auto i = static_cast<std::size_t>(after - knots_s_.begin()) - 1;
  return segment_derivative(i, (t_s - knots_s_[i]) / (knots_s_[i + 1] - knots_s_[i]), order);
}

std::vector<double> segment_times_s(const std::vector<Eigen::Vector3d>& points, double speed_m_s, double min_segment_s) {
  std::vector<double> T;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    T.push_back(std::max((points[i + 1] - points[i]).norm() / speed_m_s, min_segment_s));
  }
  return T;
}

}  // namespace quadsim
