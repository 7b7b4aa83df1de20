// The plots of apps/plot.cpp: names are shown as written, and a tracking axis spans at
// least its minimum.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/plot.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& file) {
  std::ostringstream out;
  out << std::ifstream(file).rdbuf();
  return out.str();
}

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("quadsim_plot_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

TEST(Plot, NamesWithUnderscoresCaretsAndBracesAreShownAsWritten) {
  const fs::path dir = scratch();
  Figure f;
  f.title = "s2_x_pd: a^2 {b}";
  f.panels = {{"z_ref [m]", {{"w_1^{cmd}", {0.0, 1.0}, {0.0, 1.0}, false}}}};
  render_figure(f, dir / "names.svg");
  const std::string svg = read(dir / "names.svg");
  // Enhanced text would split "s2_x_pd" into "s2" and a subscript "x", and drop the braces.
  EXPECT_NE(svg.find("s2_x_pd: a^2 {b}"), std::string::npos);
  EXPECT_NE(svg.find("z_ref [m]"), std::string::npos);
  EXPECT_NE(svg.find("w_1^{cmd}"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Plot, AHeldValueGetsTheMinimumSpanAndAManoeuvreItsOwn) {
  const fs::path dir = scratch();
  Figure f;
  f.panels = {{"held", {{"x", {0.0, 1.0, 2.0}, {5.0, 5.0, 5.0}, false}}, 0.01},
              {"moved", {{"x", {0.0, 1.0}, {0.0, 3.0}, false}}, 0.01},
              {"free", {{"x", {0.0, 1.0}, {0.0, 1e-9}, false}}}};
  render_figure(f, dir / "spans.png");
  const std::string gp = read(dir / "spans.gp");
  EXPECT_NE(gp.find("set yrange [4.995:5.005]\nset ylabel 'held'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set autoscale y\nset ylabel 'moved'"), std::string::npos);
  EXPECT_NE(gp.find("set autoscale y\nset ylabel 'free'"), std::string::npos);
  EXPECT_GT(fs::file_size(dir / "spans.png"), 1000u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadsim
