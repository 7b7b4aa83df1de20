#include "quadsim/scenario/run/trajectory.hpp"

#include <algorithm>
#include <optional>

#include "quadsim/scenario/config/detail/text.hpp"
#include "quadsim/scenario/run/detail/log_columns.hpp"

namespace quadsim {

namespace detail {

Columns::Columns(const csv::Table& table, const std::map<std::string, std::string>& rename)
    : table_(table), header_(table.lines().front()), rename_(rename) {}

std::optional<std::size_t> Columns::find(const std::string& name) const {
  const auto it = rename_.find(name);
  const std::string& wanted = it == rename_.end() ? name : it->second;
  for (std::size_t i = 0; i < header_.fields.size(); ++i) {
    if (header_.fields[i].text == wanted) return i;
  }
  return std::nullopt;
}

bool Columns::has_all(std::initializer_list<const char*> names) const {
  return std::all_of(names.begin(), names.end(), [&](const char* n) { return find(n).has_value(); });
}

std::size_t Columns::require(const std::string& name, const std::string& alternative) const {
  if (const auto i = find(name)) return *i;
  const auto it = rename_.find(name);
  std::string what = "missing column " + schema::in_quotes(it == rename_.end() ? name : it->second);
  if (!alternative.empty()) what += " (" + alternative + ")";
  if (it == rename_.end()) what += "; map another name with --columns " + name + "=NAME";
  table_.fail(header_.number, 1, what);
}

StateRows read_state_rows(const csv::Table& table, const Columns& columns) {
  const auto three = [&](const char* a, const char* b, const char* c, const std::string& why = "") {
    return std::array<std::size_t, 3>{columns.require(a, why), columns.require(b, why), columns.require(c, why)};
  };
  const std::size_t t = columns.require("t");
  const auto p = three("x", "y", "z");
  const bool quaternion = columns.has_all({"qw", "qx", "qy", "qz"});
  const std::array<std::size_t, 3> eta = quaternion ? std::array<std::size_t, 3>{} : three("phi", "theta", "psi", "or qw, qx, qy, qz");
  const std::array<std::size_t, 4> q = quaternion ? std::array<std::size_t, 4>{*columns.find("qw"), *columns.find("qx"),
                                                                                *columns.find("qy"), *columns.find("qz")}
                                                  : std::array<std::size_t, 4>{};
  StateRows out;
  out.has_velocity = columns.has_all({"vx", "vy", "vz"});
  out.has_body_rate = columns.has_all({"p", "q", "r"});
  const auto v = out.has_velocity ? three("vx", "vy", "vz") : std::array<std::size_t, 3>{};
  const auto w = out.has_body_rate ? three("p", "q", "r") : std::array<std::size_t, 3>{};
  const std::size_t width = table.lines().front().fields.size();
  for (std::size_t r = 1; r < table.lines().size(); ++r) {
    const csv::Line& line = table.lines()[r];
    if (line.fields.size() != width) {
      table.fail(line.number, 1, "expected " + std::to_string(width) + " fields, got " + std::to_string(line.fields.size()));
    }
    const auto number = [&](std::size_t c) { return table.number(line, line.fields[c]); };
    const auto vector = [&](const std::array<std::size_t, 3>& c) { return Eigen::Vector3d(number(c[0]), number(c[1]), number(c[2])); };
    TrajectoryPoint point;
    point.t_s = number(t);
    if (!out.points.empty() && !(point.t_s > out.points.back().t_s)) {
      table.fail(line.number, line.fields[t].column, "times must increase");
    }
    point.state.p_W = vector(p);
    point.state.q_WB = quaternion ? Eigen::Quaterniond(number(q[0]), number(q[1]), number(q[2]), number(q[3])).normalized()
                                  : quaternion_from_euler(vector(eta));
    if (out.has_velocity) point.state.v_W = vector(v);
    if (out.has_body_rate) point.state.w_B = vector(w);
    out.points.push_back(point);
  }
  if (out.points.size() < 2) table.fail(table.lines().front().number, 1, "needs at least two rows after the header");
  return out;
}

}  // namespace detail

Trajectory Trajectory::load(const std::filesystem::path& file, const std::map<std::string, std::string>& rename) {
  const csv::Table table(file, "trajectory");
  detail::StateRows rows = detail::read_state_rows(table, detail::Columns(table, rename));
  Trajectory out;
  out.file_ = file;
  out.points_ = std::move(rows.points);
  out.has_velocity_ = rows.has_velocity;
  out.has_body_rate_ = rows.has_body_rate;
  return out;
}

RigidBodyState Trajectory::at(double t_s) const {
  const auto after = std::upper_bound(points_.begin() + 1, points_.end() - 1, t_s,
                                      [](double t, const TrajectoryPoint& p) { return t < p.t_s; });
  const TrajectoryPoint& a = *(after - 1);
  const TrajectoryPoint& b = *after;
  const double f = (t_s - a.t_s) / (b.t_s - a.t_s);
  RigidBodyState s;
  s.p_W = a.state.p_W + f * (b.state.p_W - a.state.p_W);
  s.v_W = a.state.v_W + f * (b.state.v_W - a.state.v_W);
  s.w_B = a.state.w_B + f * (b.state.w_B - a.state.w_B);
  s.q_WB = a.state.q_WB.slerp(f, b.state.q_WB);
  return s;
}

}  // namespace quadsim
