// The plots of apps/plot.cpp: names are shown as written, and a tracking axis spans at
// least its minimum.

#include <gtest/gtest.h>
#include <filesystem>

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

}  // namespace
}  // namespace quadsim
