// The plots of apps/plot.cpp: names are shown as written, a tracking axis spans at least
// its minimum, and the one style (the x range, the legend, references on top, aligned
// panels, event marks); apps/flight_plots.cpp's estimate plot shows the estimate's error
// and its bounds, and a flight's events are its contacts and its early end.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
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
  f.panels = {{"z_ref [m]", {{"w_1^{cmd}", {0.0, 1.0}, {0.0, 1.0}}}}};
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
  f.panels = {{"held", {{"x", {0.0, 1.0, 2.0}, {5.0, 5.0, 5.0}}}, 0.01},
              {"moved", {{"x", {0.0, 1.0}, {0.0, 3.0}}}, 0.01},
              {"free", {{"x", {0.0, 1.0}, {0.0, 1e-9}}}}};
  render_figure(f, dir / "spans.png");
  const std::string gp = test::read_file(dir / "spans.gp");
  EXPECT_NE(gp.find("set yrange [4.995:5.005]\nset ylabel 'held'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set autoscale y\nset ylabel 'moved'"), std::string::npos);
  EXPECT_NE(gp.find("set autoscale y\nset ylabel 'free'"), std::string::npos);
  EXPECT_GT(fs::file_size(dir / "spans.png"), 1000u);
  fs::remove_all(dir);
}

// One column (0: x, 1: y) of an inline data block ($dP_S) of a script; "nan" is NaN.
std::vector<double> data_block(const std::string& gp, const std::string& name, int column = 1) {
  const std::size_t start = gp.find("$" + name + " << EOD\n");
  std::istringstream in(gp.substr(start, gp.find("EOD\n", start + name.size() + 8) - start));
  std::string line;
  std::getline(in, line);
  std::vector<double> out;
  for (std::string x, y; in >> x >> y;) out.push_back(std::strtod((column == 0 ? x : y).c_str(), nullptr));
  return out;
}

// Every line of the script that starts with `prefix`.
std::vector<std::string> lines_starting(const std::string& gp, const std::string& prefix) {
  std::istringstream in(gp);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with(prefix)) out.push_back(line);
  }
  return out;
}

Figure two_panel_figure() {
  Figure f;
  f.title = "style";
  f.panels = {{"x [m]",
               {{"reference", {0.0, 7.5, 15.0}, {1.0, 1.0, 1.0}, SeriesStyle::reference},
                {"actual", {0.0, 7.5, 15.0}, {0.0, 0.9, 1.0}},
                {"commanded", {0.0, 15.0}, {0.5, 0.5}, SeriesStyle::reference}}},
              {"a much longer legend entry [rad]", {{"a much longer legend entry", {0.25, 14.0}, {0.0, 1.0}}}}};
  f.events = {{3.25, "rotor_4 / pole"}, {9.0, "diverged"}};
  return f;
}

TEST(Plot, TheTimeAxisSpansExactlyTheData) {
  const std::string gp = figure_script(two_panel_figure(), "style.png");
  EXPECT_EQ(lines_starting(gp, "set xrange"), std::vector<std::string>{"set xrange [0:15]"})
      << "not gnuplot's rounding to 0..16";
  Figure cut_short;
  cut_short.panels = {{"x [m]", {{"actual", {0.0, 1.0}, {0.0, 1.0}}}}};
  cut_short.events = {{1.25, "diverged"}};
  EXPECT_EQ(lines_starting(figure_script(cut_short, "c.png"), "set xrange"), std::vector<std::string>{"set xrange [0:1.25]"})
      << "a run's end after its last row stays in view";
  Figure scatter;
  scatter.panels = {{"y [m]", {{"pass", {-1.0, 1.0}, {0.0, 1.0}, SeriesStyle::points}}}};
  EXPECT_EQ(lines_starting(figure_script(scatter, "s.png"), "set xrange"),
            std::vector<std::string>{"set xrange [-1.06:1.06]"})
      << "a scatter plot keeps its points off the border";
}

TEST(Plot, ReferencesAreDrawnLastOverTheResponsesAndDashed) {
  const std::vector<std::string> plots = lines_starting(figure_script(two_panel_figure(), "style.png"), "plot ");
  ASSERT_EQ(plots.size(), 2u);
  const std::string& first = plots[0];
  const std::size_t actual = first.find("'actual'"), reference = first.find("'reference'"),
                    commanded = first.find("'commanded'");
  EXPECT_LT(actual, reference) << first;
  EXPECT_LT(reference, commanded) << first;
  EXPECT_NE(first.find("lc rgb 'black' dt (8,5) title 'reference'"), std::string::npos) << first;
  EXPECT_NE(first.find("lc rgb '#707070' dt (2,3) title 'commanded'"), std::string::npos) << first;
}

TEST(Plot, TheLegendIsOutsideAndStackedPanelsShareTheirEdges) {
  const Figure f = two_panel_figure();
  const std::string gp = figure_script(f, "style.png");
  EXPECT_EQ(lines_starting(gp, "set key"), std::vector<std::string>{"set key outside right top vertical Left reverse samplen 3"});
  // Left and right edges set once for every panel; the right one leaves the legend room
  // for its longest entry (26 characters at 12 pt: (0.65 * 26 + 8) * 12 px of 1000).
  const std::vector<std::string> left = lines_starting(gp, "set lmargin"), right = lines_starting(gp, "set rmargin");
  ASSERT_EQ(left.size(), 1u);
  ASSERT_EQ(right.size(), 1u);
  EXPECT_EQ(left[0], "set lmargin at screen 0.132");
  EXPECT_NEAR(std::stod(right[0].substr(right[0].rfind(' '))), 1.0 - (0.65 * 26 + 8) * 12 / 1000.0, 1e-12);
  // Equal panel heights, top to bottom, none overlapping.
  const std::vector<std::string> tops = lines_starting(gp, "set tmargin"), bottoms = lines_starting(gp, "set bmargin");
  ASSERT_EQ(tops.size(), 2u);
  ASSERT_EQ(bottoms.size(), 2u);
  const auto at = [](const std::string& line) { return std::stod(line.substr(line.rfind(' '))); };
  EXPECT_NEAR(at(tops[0]) - at(bottoms[0]), at(tops[1]) - at(bottoms[1]), 1e-12);
  EXPECT_GT(at(bottoms[0]), at(tops[1]));
}

TEST(Plot, EventsAreLabelledVerticalLinesAtTheirTimes) {
  const std::string gp = figure_script(two_panel_figure(), "style.png");
  const std::vector<std::string> arrows = lines_starting(gp, "set arrow"), labels = lines_starting(gp, "set label");
  ASSERT_EQ(arrows.size(), 2u);
  EXPECT_TRUE(arrows[0].starts_with("set arrow from first 3.25, graph 0 to first 3.25, graph 1 nohead")) << arrows[0];
  EXPECT_TRUE(arrows[1].starts_with("set arrow from first 9, graph 0 to first 9, graph 1 nohead")) << arrows[1];
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_TRUE(labels[0].starts_with("set label 'rotor_4 / pole' at first 3.25, graph 0.98")) << labels[0];
  // The labels go on the top panel only; the lines stay on every panel.
  EXPECT_LT(gp.find("unset label"), gp.find("set ylabel 'a much longer legend entry [rad]'"));
  EXPECT_EQ(gp.find("unset arrow"), std::string::npos);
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
  const std::vector<double> x_error = data_block(gp, "d0_0"), x_bounds = data_block(gp, "d0_1");
  ASSERT_EQ(x_error.size(), 2u);
  EXPECT_DOUBLE_EQ(x_error[0], 0.25);
  EXPECT_DOUBLE_EQ(x_error[1], 0.5);
  // One bounds series: +3 sigma, a NaN that breaks the line, -3 sigma.
  ASSERT_EQ(x_bounds.size(), 5u);
  EXPECT_DOUBLE_EQ(x_bounds[1], 0.9);
  EXPECT_TRUE(std::isnan(x_bounds[2]));
  EXPECT_DOUBLE_EQ(x_bounds[3], -0.9);
  EXPECT_DOUBLE_EQ(data_block(gp, "d1_0")[0], -0.5);
  EXPECT_DOUBLE_EQ(data_block(gp, "d1_1")[3], -0.8);
  EXPECT_NEAR(data_block(gp, "d5_0")[0], 2.0 * std::numbers::pi - 6.2, 1e-12);
  EXPECT_DOUBLE_EQ(data_block(gp, "d5_1")[0], 0.03) << "the yaw's bound is the rotation vector's z";
  EXPECT_NE(gp.find("set ylabel 'psi error [rad]'"), std::string::npos);
  EXPECT_GT(fs::file_size(dir / "estimate.png"), 1000u);
  fs::remove_all(dir);
}

ContactEvent contact(double t_s, ContactPhase phase, int vehicle, std::string part, std::string other,
                     int other_vehicle = -1, std::string other_part = "") {
  ContactEvent e;
  e.t_s = t_s;
  e.phase = phase;
  e.vehicle = vehicle;
  e.part = std::move(part);
  e.other = std::move(other);
  e.other_vehicle = other_vehicle;
  e.other_part = std::move(other_part);
  return e;
}

TEST(FlightEvents, EachContactIsMarkedOnceASecondAndARunCutShortAtItsEnd) {
  RunReport run;
  run.vehicles.resize(2);
  run.vehicles[0].name = "a";
  run.vehicles[1].name = "b";
  using P = ContactPhase;
  run.contacts = {contact(1.0, P::begin, 0, "rotor_1", "ground"), contact(1.1, P::end, 0, "rotor_1", "ground"),
                  contact(1.2, P::begin, 0, "arm_2", "pole"),     contact(1.5, P::begin, 0, "rotor_1", "ground"),
                  contact(2.6, P::begin, 0, "rotor_1", "ground"), contact(2.7, P::begin, 1, "leg_1", "ground"),
                  contact(3.0, P::begin, 1, "rotor_3", "a", 0, "arm_1")};
  run.outcome = Outcome::diverged;
  run.status.t_s = 4.0;
  const std::vector<PlotEvent> events = flight_events(run, 0);
  ASSERT_EQ(events.size(), 5u);
  const std::pair<double, std::string> expected[] = {
      {1.0, "rotor_1 / ground"}, {1.2, "arm_2 / pole"}, {2.6, "rotor_1 / ground"}, {3.0, "arm_1 / b:rotor_3"}, {4.0, "diverged"}};
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].x, expected[i].first) << i;
    EXPECT_EQ(events[i].label, expected[i].second) << i;
  }
  const std::vector<PlotEvent> b = flight_events(run, 1);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[1].label, "rotor_3 / a:arm_1");

  RunReport busy;
  for (int k = 0; k < 20; ++k) busy.contacts.push_back(contact(0.1 * k, P::begin, 0, "rotor_1", "box_" + std::to_string(k)));
  const std::vector<PlotEvent> first = flight_events(busy, 0);
  ASSERT_EQ(first.size(), kMaxMarkedContacts);
  EXPECT_EQ(first.back().label, "rotor_1 / box_7");
}

}  // namespace
}  // namespace quadsim
