#pragma once
// Plots through gnuplot (Debian's gnuplot-nox, installed by apps/setup.sh): a figure is
// written as a self-contained gnuplot script (data inline) next to its PNG, then gnuplot
// renders it. The script stays, so a user can restyle and re-run it.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadsim {

class PlotError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

struct PlotSeries {
  std::string title;
  std::vector<double> x, y;  // same length
  bool dashed = false;       // references are dashed, responses solid
  bool points = false;       // markers only, no line (a scatter plot)
};

// One stacked panel of a figure, sharing the figure's x axis.
struct PlotPanel {
  std::string y_label;
  std::vector<PlotSeries> series;
  // The y axis spans at least this much around the data's middle, in the axis' unit, so
  // that rounding noise on a held value does not look like a manoeuvre; 0: autoscale.
  double min_span = 0.0;
};

struct Figure {
  std::string title;
  std::string x_label = "t [s]";
  std::vector<PlotPanel> panels;
  int width_px = 1000;
  int panel_height_px = 300;
};

// z over a rectangular grid, like the control surface of the paper's Fig. 6.
struct SurfaceFigure {
  std::string title, x_label, y_label, z_label;
  std::vector<double> x, y;  // grid lines
  std::vector<double> z;     // z[i * y.size() + j] at (x[i], y[j])
  int width_px = 900;
  int height_px = 700;
};

// Writes <image without extension>.gp and renders the image with gnuplot: PNG, or SVG if
// the file ends in .svg. Every title, label and key is shown as written (no gnuplot
// "enhanced text": s2_x_pd is not "s2" with a subscript). Throws PlotError naming the
// file if the script cannot be written, gnuplot is missing, or it fails.
void render_figure(const Figure& figure, const std::filesystem::path& image);
void render_surface(const SurfaceFigure& figure, const std::filesystem::path& image);

}  // namespace quadsim
