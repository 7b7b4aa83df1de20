// The wind and ground-effect keys flown by the PD controller: in ground effect the steady
// rotor speed is the one the Cheeseman-Bennett ratio predicts, over the ground and over a
// platform's top.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "quadsim/models/ground_effect.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {
namespace {

struct SteadyHover {
  double w_rad_s;      // the mean rotor speed at the end
  double hub_z_m;      // the rotors' height [m]
  GroundEffectParams ground_effect;
  AirframeParams airframe;
  double g_m_s2;
};

SteadyHover hover(const std::string& yaml) {
  const Scenario s = parse_scenario(yaml, "ground_effect.yaml");
  RowBuffer rows;
  RunRequest request;
  request.row_sinks = {&rows};
  EXPECT_EQ(run_scenario(s, request).outcome, Outcome::ok);
  const LogRow& last = rows.rows(0).back();
  const SimConfig& c = s.model->config;
  const AirframeParams& a = c.vehicles[0].airframe;
  return {last.w_rad_s.mean(), last.state.p_W.z() + a.rotor_height_m, c.ground_effect, a, -c.world.g_W_m_s2.z()};
}

// The steady speed that carries m g with every rotor at ratio c: w_hover / sqrt(c).
double predicted_rad_s(const SteadyHover& h, double surface_z_m) {
  const double ratio = ground_effect_ratio(h.ground_effect, h.airframe.rotor_radius_m, h.hub_z_m - surface_z_m);
  return hover_rotor_speed_rad_s(h.airframe, h.g_m_s2) / std::sqrt(ratio);
}

std::string hover_yaml(double hub_z_m, const std::string& world) {
  const double z_m = hub_z_m - AirframeParams{}.rotor_height_m;
  return "duration_s: 6\ninitial: {p_W_m: [0, 0, " + std::to_string(z_m) + "]}\nworld: {ground_effect: {enabled: true}" +
         world + "}\ncontroller: {type: pd}\nreference: {type: axes, z: " + std::to_string(z_m) + "}\n";
}

TEST(GroundEffect, SteadyPdHoverSpeedIsTheCheesemanBennettPrediction) {
  const double R = AirframeParams{}.rotor_radius_m;
  for (double z_over_R : {1.25, 1.5, 2.0, 4.0}) {
    const SteadyHover h = hover(hover_yaml(z_over_R * R, ""));
    const double predicted = predicted_rad_s(h, 0.0);
    const double out_of_ground_effect = hover_rotor_speed_rad_s(h.airframe, h.g_m_s2);
    std::printf("z/R = %.2f: %.3f rad/s against %.3f predicted (%.3f out of ground effect)\n", h.hub_z_m / R,
                h.w_rad_s, predicted, out_of_ground_effect);
    EXPECT_NEAR(h.w_rad_s / predicted, 1.0, 0.005) << "z/R = " << z_over_R;
    EXPECT_LT(h.w_rad_s, out_of_ground_effect) << "the ground effect lightens the rotors";
  }
}

TEST(GroundEffect, FollowsThePlatformsTop) {
  const double R = AirframeParams{}.rotor_radius_m;
  const std::string platform =
      ", obstacles: [{name: platform, shape: box, half_extents_m: [1, 1, 0.5], p_W_m: [0, 0, 0.5]}]";
  const SteadyHover h = hover(hover_yaml(1.0 + 1.5 * R, platform));
  EXPECT_NEAR(h.w_rad_s / predicted_rad_s(h, 1.0), 1.0, 0.005) << "1.5 R above the top";
  EXPECT_LT(predicted_rad_s(h, 1.0), predicted_rad_s(h, 0.0) - 1.0) << "rad/s: the top, not the ground, counts";
}

// Without integral action the PD holds off in a constant wind: the tilt that balances the
// drag, tan(theta) = D w / m g, is what the x loop commands, theta = kp_x e, with
// kp_x = slow fast / g from the loop's poles (assets/rules/pd.yaml: 1.2 and 3.0 rad/s).
TEST(Wind, PdHoldsOffByTheTiltThatBalancesTheDrag) {
  const Scenario s = load_scenario(asset_path("scenarios/paper/s2_x_pd.yaml"),
                                   {{{"world.wind.mean_W_m_s", "[5, 0, 0]", "test"}, {"duration_s", "25", "test"}}});
  RowBuffer rows;
  RunRequest request;
  request.row_sinks = {&rows};
  run_scenario(s, request);
  const AirframeParams a = s.model->config.vehicles[0].airframe;
  const double g = -s.model->config.world.g_W_m_s2.z();
  const double expected_m = std::atan(a.linear_drag_kg_s.x() * 5.0 / (a.mass_kg * g)) / (1.2 * 3.0 / g);
  const double offset_m = rows.rows(0).back().state.p_W.x() - 5.0;  // downwind
  std::printf("x offset in 5 m/s wind: %.4f m against %.4f m\n", offset_m, expected_m);
  EXPECT_NEAR(offset_m / expected_m, 1.0, 1e-6);
}

}  // namespace
}  // namespace quadsim
