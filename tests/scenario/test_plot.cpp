// The plots of apps/plot.cpp: names are shown as written, and a tracking axis spans at
// least its minimum; apps/flight_plots.cpp's estimate plot shows the estimate's error and
// its bounds.

#include <gtest/gtest.h>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "apps/flight_plots.hpp"
#include "apps/plot.hpp"
#include "scratch.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

TEST(Plot, NamesWithUnderscoresCaretsAndBracesAreShownAsWritten) {
  const fs::path dir = test::scratch_dir("plot");
  Figure f;
  f.title = "s2_x_pd: a^2 {b}";
  f.panels = {{"z_ref [m]", {{"w_1^{cmd}", {0.0, 1.0}, {0.0, 1.0}, false}}}};
  render_figure(f, dir / "names.svg");
  const std::string svg = test::read_file(dir / "names.svg");
  // Enhanced text would split "s2_x_pd" into "s2" and a subscript "x", and drop the braces.
  EXPECT_NE(svg.find("s2_x_pd: a^2 {b}"), std::string::npos);
  EXPECT_NE(svg.find("z_ref [m]"), std::string::npos);
  EXPECT_NE(svg.find("w_1^{cmd}"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Plot, AHeldValueGetsTheMinimumSpanAndAManoeuvreItsOwn) {
  const fs::path dir = test::scratch_dir("plot");
  Figure f;
  f.panels = {{"held", {{"x", {0.0, 1.0, 2.0}, {5.0, 5.0, 5.0}, false}}, 0.01},
              {"moved", {{"x", {0.0, 1.0}, {0.0, 3.0}, false}}, 0.01},
              {"free", {{"x", {0.0, 1.0}, {0.0, 1e-9}, false}}}};
  render_figure(f, dir / "spans.png");
  const std::string gp = test::read_file(dir / "spans.gp");
  EXPECT_NE(gp.find("set yrange [4.995:5.005]\nset ylabel 'held'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set autoscale y\nset ylabel 'moved'"), std::string::npos);
  EXPECT_NE(gp.find("set autoscale y\nset ylabel 'free'"), std::string::npos);
  EXPECT_GT(fs::file_size(dir / "spans.png"), 1000u);
  fs::remove_all(dir);
}

// The numbers of one inline data block ($dP_S) of a script: the second column.
std::vector<double> data_block(const std::string& gp, const std::string& name) {
  const std::size_t start = gp.find("$" + name + " << EOD\n");
  std::istringstream in(gp.substr(start, gp.find("EOD\n", start + name.size() + 8) - start));
  std::string line;
  std::getline(in, line);
  std::vector<double> out;
  for (double t, v; in >> t >> v;) out.push_back(v);
  return out;
}

TEST(Plot, TheEstimatePlotShowsTheErrorAgainstTheBounds) {
  const fs::path dir = test::scratch_dir("plot");
  std::vector<LogRow> rows(2);
  for (int i = 0; i < 2; ++i) {
    rows[i].t_s = i;
    rows[i].state.p_W = {1.0, 2.0, 3.0};
    rows[i].eta = {0.1, 0.2, 3.1};
  }
  plot_estimate("no filter", rows, dir / "none.png");
  EXPECT_FALSE(fs::exists(dir / "none.gp")) << "a vehicle on truth has no estimate plot";
  for (int i = 0; i < 2; ++i) {
    EstimateSample e;
    e.p_W = rows[i].state.p_W + Eigen::Vector3d(0.25 * (i + 1), -0.5, 0.0);
    e.eta = {0.1, 0.2, -3.1};  // 0.0832 rad on from 3.1 across the wrap
    e.three_sigma << 0.9, 0.8, 0.7, 0, 0, 0, 0.01, 0.02, 0.03;
    rows[i].estimate = e;
  }
  plot_estimate("filter", rows, dir / "estimate.png");
  const std::string gp = test::read_file(dir / "estimate.gp");
  const std::vector<double> x_error = data_block(gp, "d0_0"), x_upper = data_block(gp, "d0_1");
  ASSERT_EQ(x_error.size(), 2u);
  EXPECT_DOUBLE_EQ(x_error[0], 0.25);
  EXPECT_DOUBLE_EQ(x_error[1], 0.5);
  EXPECT_DOUBLE_EQ(x_upper[1], 0.9);
  EXPECT_DOUBLE_EQ(data_block(gp, "d1_0")[0], -0.5);
  EXPECT_DOUBLE_EQ(data_block(gp, "d1_2")[0], -0.8);
  EXPECT_NEAR(data_block(gp, "d5_0")[0], 2.0 * std::numbers::pi - 6.2, 1e-12);
  EXPECT_DOUBLE_EQ(data_block(gp, "d5_1")[0], 0.03) << "the yaw's bound is the rotation vector's z";
  EXPECT_NE(gp.find("set ylabel 'psi error [rad]'"), std::string::npos);
  EXPECT_GT(fs::file_size(dir / "estimate.png"), 1000u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadsim
