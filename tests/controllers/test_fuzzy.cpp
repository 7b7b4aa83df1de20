// Takagi-Sugeno engine and the fuzzy controller: membership functions, Table 1 at every
// pair of peaks, hand-computed interpolation for both t-norms, exact hover, analytic
// single-axis commands, rule-table errors naming file and row, and the surface export.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "quadsim/controllers/fuzzy_controller.hpp"
#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {
namespace {

constexpr double kG = 9.81;

FuzzyConfig default_config() { return load_fuzzy_config(asset_path("rules/fuzzy.yaml"), luukkonen2011(), kG); }

// Peak of each term of a seven-term partition, in input units.
double peak(const FuzzyInput& in, std::size_t term) {
  const MembershipFunction& mf = in.terms[term].mf;
  if (const auto* t = std::get_if<Triangular>(&mf)) return t->b * in.scale;
  const auto& z = std::get<Trapezoidal>(mf);
  return (std::isfinite(z.b) ? z.b : z.c) * in.scale;
}

TEST(Membership, ShapesHaveTheirClosedForms) {
  EXPECT_DOUBLE_EQ(membership(Triangular{0.0, 1.0, 3.0}, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(membership(Triangular{0.0, 1.0, 3.0}, 2.5), 0.25);
  EXPECT_EQ(membership(Triangular{0.0, 1.0, 3.0}, 3.5), 0.0);
  EXPECT_DOUBLE_EQ(membership(Trapezoidal{0.0, 1.0, 2.0, 4.0}, 1.5), 1.0);
  EXPECT_DOUBLE_EQ(membership(Trapezoidal{0.0, 1.0, 2.0, 4.0}, 3.0), 0.5);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(membership(Trapezoidal{-inf, -inf, 1.0, 2.0}, -1e9), 1.0);  // shoulder
  EXPECT_DOUBLE_EQ(membership(Gaussian{1.0, 2.0}, 3.0), std::exp(-0.5));
}

TEST(Membership, SevenTermPartitionSumsToOne) {
  const FuzzyInput in = seven_term_partition(2.0, {-3, -2, -1, 0, 1, 2, 3});
  for (double x : {-100.0, -5.9, -2.1, -0.3, 0.0, 0.7, 3.3, 5.99, 7.0}) {
    double sum = 0.0;
    for (const FuzzyTerm& t : in.terms) sum += membership(t.mf, x / in.scale);
    EXPECT_DOUBLE_EQ(sum, 1.0) << "x = " << x;
  }
}

TEST(TsEngine, WeightedAverageOfGaussianRules) {
  // One input, two Gaussian terms: y = (mu1 c1 + mu2 c2) / (mu1 + mu2).
  TsSystem s;
  s.inputs = {FuzzyInput{1.0, {{"low", Gaussian{0.0, 1.0}}, {"high", Gaussian{2.0, 1.0}}}}};
  s.rules = {{{0}, -1.0}, {{1}, 3.0}};
  validate(s);
  const std::array<double, 1> x{0.5};
  const double mu1 = std::exp(-0.125), mu2 = std::exp(-1.125);
  EXPECT_DOUBLE_EQ(evaluate(s, x), (-mu1 + 3.0 * mu2) / (mu1 + mu2));
}

TEST(TsEngine, FallbackWhenNoRuleFires) {
  TsSystem s;
  s.inputs = {FuzzyInput{1.0, {{"a", Triangular{0.0, 1.0, 2.0}}}}};
  s.rules = {{{0}, 5.0}};
  s.fallback_output = -7.0;
  const std::array<double, 1> x{3.0};
  EXPECT_EQ(evaluate(s, x), -7.0);
}

TEST(TsEngine, ValidateRejectsBadAntecedents) {
  TsSystem s;
  s.inputs = {FuzzyInput{1.0, {{"a", Triangular{0.0, 1.0, 2.0}}}}};
  s.rules = {{{1}, 5.0}};
  EXPECT_THROW(validate(s), std::invalid_argument);
}

// The paper's Table 1: rows e_z PB..NB, columns z_dot PB..NB.
constexpr double kTable1[7][7] = {{80, 80, 80, 80, 80, 80, 80}, {80, 80, 80, 80, 80, 80, 80},
                                  {80, 40, 15, 80, 80, 70, 80}, {47, 20, 10, 60, 80, 70, 80},
                                  {10, 10, 10, 10, 10, 42, 60}, {10, 10, 10, 10, 10, 20, 45},
                                  {10, 10, 10, 10, 10, 10, 10}};

TEST(FuzzyAltitude, EveryPeakPairGivesTable1) {
  const FuzzyChannel& z = default_config().z;
  const FuzzyInput &e = z.system.inputs[0], &r = z.system.inputs[1];
  for (std::size_t row = 0; row < 7; ++row)
    for (std::size_t col = 0; col < 7; ++col) {
      // Term index 0 is NB; Table 1 runs PB..NB.
      const double y = rule_output(z, peak(e, 6 - row), peak(r, 6 - col));
      EXPECT_DOUBLE_EQ(y, kTable1[row][col]) << "row " << row << ", column " << col;
    }
}

TEST(FuzzyAltitude, InterpolatesAsProductAndMinSay) {
  FuzzyChannel z = default_config().z;
  const double e_ps = peak(z.system.inputs[0], 4), r_ps = peak(z.system.inputs[1], 4);
  // A quarter of the way from Z to PS on both inputs: mu_Z = 3/4, mu_PS = 1/4. Rules
  // (Z,Z) = 60, (Z,PS) = 10, (PS,Z) = 80, (PS,PS) = 15.
  const double e = 0.25 * e_ps, r = 0.25 * r_ps;
  // Product: weights 9/16, 3/16, 3/16, 1/16 (sum 1).
  EXPECT_DOUBLE_EQ(rule_output(z, e, r), 0.5625 * 60 + 0.1875 * 10 + 0.1875 * 80 + 0.0625 * 15);  // 51.5625
  // Min: weights 3/4, 1/4, 1/4, 1/4 (sum 3/2).
  z.system.t_norm = TNorm::min;
  EXPECT_DOUBLE_EQ(rule_output(z, e, r), (0.75 * 60 + 0.25 * 10 + 0.25 * 80 + 0.25 * 15) / 1.5);  // 47.5
}

TEST(FuzzyController, ZeroErrorGivesExactlyHover) {
  const FuzzyConfig c = default_config();
  FuzzyState s;
  FlightMeasurement m;
  m.p_W = {1.0, -2.0, 3.0};
  m.eta = {0.0, 0.0, 0.4};
  Reference r;
  r.p_W = m.p_W;
  r.psi_rad = 0.4;
  EXPECT_EQ(fuzzy_step(r, m, s, c, 0.002), ControlInput(c.model.mass_kg * kG, 0.0, 0.0, 0.0));
}

TEST(FuzzyController, AltitudeErrorGivesThrustOnTheOutputScale) {
  const FuzzyConfig c = default_config();
  FuzzyState s;
  Reference r;
  r.p_W.z() = 0.5 * peak(c.z.system.inputs[0], 4);  // halfway Z..PS at z_dot = 0: y = (60 + 80)/2
  const ControlInput U = fuzzy_step(r, FlightMeasurement{}, s, c, 0.002);
  EXPECT_DOUBLE_EQ(U[0], c.model.mass_kg * kG + c.z.output.gain * (70.0 - 60.0));
  EXPECT_EQ(U.tail<3>(), Eigen::Vector3d::Zero());
}

TEST(FuzzyController, RollErrorGivesTheLinearRegionTorque) {
  // Inside the diagonal band the rule base is linear: y = 3 e / scale_e, torque = gain y.
  const FuzzyConfig c = default_config();
  FuzzyState s;
  Reference r;
  r.attitude_direct = true;
  r.eta_d.x() = 0.2 * c.phi.system.inputs[0].scale;
  const ControlInput U = fuzzy_step(r, FlightMeasurement{}, s, c, 0.002);
  EXPECT_DOUBLE_EQ(U[0], c.model.mass_kg * kG);
  EXPECT_NEAR(U[1], c.phi.output.gain * 3.0 * 0.2, 1e-15);
  EXPECT_EQ(U[2], 0.0);
  EXPECT_EQ(U[3], 0.0);
}

TEST(FuzzyController, RateInputOpposesMotion) {
  const FuzzyConfig c = default_config();
  FuzzyState s;
  Reference r;
  r.attitude_direct = true;
  FlightMeasurement m;
  m.w_B.y() = 0.1 * c.theta.system.inputs[1].scale;  // theta' = q at zero attitude
  const ControlInput U = fuzzy_step(r, m, s, c, 0.002);
  EXPECT_NEAR(U[2], -c.theta.output.gain * 3.0 * 0.1, 1e-15);
}

TEST(ControlSurface, CsvGridHasEveryPointAndTheRuleOutput) {
  const FuzzyChannel& z = default_config().z;
  std::ostringstream out;
  write_control_surface_csv(out, z, {-1.0, 1.0, 3}, {-2.0, 2.0, 5});
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "error,rate,output");
  int rows = 0;
  while (std::getline(in, line)) {
    double e = 0, r = 0, y = 0;
    char c1 = 0, c2 = 0;
    std::istringstream(line) >> e >> c1 >> r >> c2 >> y;
    EXPECT_NEAR(y, rule_output(z, e, r), 1e-4) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 15);
}

}  // namespace
}  // namespace quadsim
