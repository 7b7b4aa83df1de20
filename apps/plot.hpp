#pragma once
// Plots through gnuplot (Debian's gnuplot-nox, installed by apps/setup.sh): a figure is
// written as a self-contained gnuplot script (data inline) next to its PNG, then gnuplot
// renders it. The script stays, so a user can restyle and re-run it.
//
// Every figure has one style (docs/gallery.md shows it): the legend outside the data, to
// the right; references drawn after the responses, black and dashed, so they are never
// hidden; the x axis spanning exactly the data; panels of a figure stacked with the same
// left and right edges, so their time axes line up; events (contacts, the end of a run
// cut short) as labelled vertical lines on every panel.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadsim {

class PlotError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

enum class SeriesStyle {
  response,   // a solid line in the next colour
  reference,  // dashed, black (then grey), drawn on top of the responses
  points,     // markers only (a scatter plot)
};

struct PlotSeries {
  std::string title;
  std::vector<double> x, y;  // same length; a NaN y breaks the line
  SeriesStyle style = SeriesStyle::response;
};

// One stacked panel of a figure, sharing the figure's x axis.
struct PlotPanel {
  std::string y_label;
  std::vector<PlotSeries> series;
  // The y axis spans at least this much around the data's middle, in the axis' unit, so
  // that rounding noise on a held value does not look like a manoeuvre; 0: autoscale.
  double min_span = 0.0;
};

// A moment marked on every panel: a vertical line at x, its label on the top panel.
struct PlotEvent {
  double x = 0.0;
  std::string label;
};

struct Figure {
  std::string title;
  std::string x_label = "t [s]";
  std::vector<PlotPanel> panels;
  std::vector<PlotEvent> events;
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

// The script render_figure writes for `image` (PNG, or SVG if it ends in .svg).
std::string figure_script(const Figure& figure, const std::filesystem::path& image);

// Writes <image without extension>.gp and renders the image with gnuplot: PNG, or SVG if
// the file ends in .svg. Every title, label and key is shown as written (no gnuplot
// "enhanced text": s2_x_pd is not "s2" with a subscript). Throws PlotError naming the
// file if the script cannot be written, gnuplot is missing, or it fails.
void render_figure(const Figure& figure, const std::filesystem::path& image);
void render_surface(const SurfaceFigure& figure, const std::filesystem::path& image);

}  // namespace quadsim
