#include "apps/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

extern char** environ;

namespace quadsim {

namespace {

// gnuplot single-quoted string: only the quote itself needs doubling.
std::string quoted(const std::string& s) {
  std::string out(1, '\'');
  for (char c : s) {
    if (c == '\'') out.push_back('\'');
    out.push_back(c);
  }
  out.push_back('\'');
  return out;
}

void append_shortest(std::string& out, double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, result.ptr);
}

// The name of series s of panel p's inline data block.
std::string block_name(std::size_t p, std::size_t s) {
  std::ostringstream name;
  name << "$d" << p << "_" << s;
  return name.str();
}

std::string data_block(const std::string& name, const PlotSeries& s) {
  std::string out = name;
  out += " << EOD\n";
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    append_shortest(out, s.x[i]);
    out += ' ';
    append_shortest(out, s.y[i]);
    out += '\n';
  }
  return out + "EOD\n";
}

// The terminal for the image's extension, without gnuplot's enhanced text mode (which
// would read _ ^ { } @ & in names as markup).
std::string terminal(const std::filesystem::path& image, int width_px, int height_px, int font_pt) {
  std::ostringstream out;
  out << "set terminal " << (image.extension() == ".svg" ? "svg" : "pngcairo") << " noenhanced size " << width_px << ","
      << height_px << " font 'DejaVu Sans," << font_pt << "'\n"
      << "set output " << quoted(image.string()) << "\n";
  return out.str();
}

// The text size: 10 pt up to 800 px wide, larger on wider figures, so that a figure shown
// at half its width (640 px of 1280) stays readable.
int font_pt(int width_px) { return std::max(10, width_px / 80); }

// "set yrange [...]" to at least min_span around the middle of the panel's data, else
// autoscaling.
std::string y_range(const PlotPanel& panel) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PlotSeries& s : panel.series) {
    for (double y : s.y) lo = std::min(lo, y), hi = std::max(hi, y);
  }
  if (!(panel.min_span > 0.0) || !(hi >= lo) || hi - lo >= panel.min_span) return "set autoscale y\n";
  const double middle = 0.5 * (lo + hi);
  std::string out = "set yrange [";
  append_shortest(out, middle - 0.5 * panel.min_span);
  out += ':';
  append_shortest(out, middle + 0.5 * panel.min_span);
  return out + "]\n";
}

bool scatter(const Figure& f) {
  for (const PlotPanel& panel : f.panels) {
    for (const PlotSeries& s : panel.series) {
      if (s.style != SeriesStyle::points) return false;
    }
  }
  return true;
}

// "set xrange [...]": the span of the data and the events (a run's end may come after its
// last row); a scatter plot's with 3 % on each side, so that no point sits on the border,
// and its y axis likewise; else autoscaling.
std::string x_range(const Figure& f) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PlotEvent& e : f.events) lo = std::min(lo, e.x), hi = std::max(hi, e.x);
  for (const PlotPanel& panel : f.panels) {
    for (const PlotSeries& s : panel.series) {
      for (double x : s.x) {
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
      }
    }
  }
  if (!(hi > lo)) return "set autoscale x\n";
  const double pad = scatter(f) ? 0.03 * (hi - lo) : 0.0;
  std::string out = "set xrange [";
  append_shortest(out, lo - pad);
  out += ':';
  append_shortest(out, hi + pad);
  return out + "]\n" + (scatter(f) ? "set autoscale yfix\nset offsets 0, 0, graph 0.03, graph 0.03\n" : "");
}

// Where the panels go, as fractions of the image: the same left and right edges for
// every panel, room on the right for the legend, on top for the title and between panels
// for the tic labels.
struct Layout {
  double left = 0.0, right = 1.0;
  std::vector<double> top, bottom;  // per panel
};

Layout layout(const Figure& f, int height_px, int pt) {
  std::size_t longest = 0;
  for (const PlotPanel& panel : f.panels) {
    for (const PlotSeries& s : panel.series) longest = std::max(longest, s.title.size());
  }
  const double w = f.width_px, h = height_px;
  const double left_px = 11.0 * pt, legend_px = (0.65 * double(longest) + 8.0) * pt;
  const double title_px = 3.5 * pt, bottom_px = 4.5 * pt, gap_px = 2.5 * pt;
  const auto n = static_cast<double>(f.panels.size());
  const double panel_px = (h - title_px - bottom_px - (n - 1.0) * gap_px) / n;
  Layout out{left_px / w, 1.0 - legend_px / w, {}, {}};
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const double top_px = title_px + double(p) * (panel_px + gap_px);
    out.top.push_back(1.0 - top_px / h);
    out.bottom.push_back(1.0 - (top_px + panel_px) / h);
  }
  return out;
}

// The responses' colours, in order (matplotlib's, red second: "pass" and "fail" are the
// first two series of a sweep's scatter plot).
constexpr const char* kResponseColours =
    "set linetype 1 lc rgb '#1f77b4'\nset linetype 2 lc rgb '#d62728'\nset linetype 3 lc rgb '#2ca02c'\n"
    "set linetype 4 lc rgb '#ff7f0e'\nset linetype 5 lc rgb '#9467bd'\nset linetype 6 lc rgb '#8c564b'\n";

// The line styles: responses in kResponseColours, references black then grey, dashed.
std::string series_style(const PlotSeries& s, int reference_index) {
  switch (s.style) {
    case SeriesStyle::points: return "points pt 7 ps 0.6";
    case SeriesStyle::reference: return reference_index == 0 ? "lines lw 2.5 lc rgb 'black' dt (8,5)"
                                                             : "lines lw 2 lc rgb '#707070' dt (2,3)";
    case SeriesStyle::response: break;
  }
  return "lines lw 2";
}

// The panel's plot command: responses and points first, then the references over them.
std::string plot_command(const PlotPanel& panel, std::size_t p) {
  std::string out = "plot ";
  int colour = 1, reference = 0;
  bool first = true;
  for (const bool references : {false, true}) {
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      const PlotSeries& series = panel.series[s];
      if ((series.style == SeriesStyle::reference) != references) continue;
      out += first ? "" : ", ";
      first = false;
      out += block_name(p, s) + " using 1:2 with " + series_style(series, references ? reference++ : 0);
      if (!references) out += " lc " + std::to_string(colour++);
      out += " title " + quoted(series.title);
    }
  }
  return out + "\n";
}

// The events' vertical lines (every panel keeps them) and labels (the top panel's).
std::string event_marks(const Figure& f) {
  std::string out;
  for (const PlotEvent& e : f.events) {
    std::string x;
    append_shortest(x, e.x);
    out += "set arrow from first " + x + ", graph 0 to first " + x + ", graph 1 nohead lw 1.5 lc rgb '#c00000' dt (4,3) front\n";
    out += "set label " + quoted(e.label) + " at first " + x + ", graph 0.98 rotate by 90 right offset -0.6,0 tc rgb '#c00000' boxed front\n";
  }
  return out;
}

std::string surface_script(const SurfaceFigure& f, const std::filesystem::path& image) {
  std::ostringstream gp;
  gp << "$surface << EOD\n";
  std::string line;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    for (std::size_t j = 0; j < f.y.size(); ++j) {
      line.clear();
      for (double v : {f.x[i], f.y[j], f.z[i * f.y.size() + j]}) {
        append_shortest(line, v);
        line += ' ';
      }
      gp << line << '\n';
    }
    gp << '\n';  // gnuplot's grid scans are separated by blank lines
  }
  gp << "EOD\n"
     << terminal(image, f.width_px, f.height_px, font_pt(f.width_px)) << "set title " << quoted(f.title) << "\nset xlabel "
     << quoted(f.x_label) << "\nset ylabel " << quoted(f.y_label) << "\nset zlabel " << quoted(f.z_label)
     << " rotate parallel\n"
     << "set ticslevel 0\nset pm3d depthorder border lc 'black' lw 0.3\nset view 55, 35\nset palette rgb 33,13,10\n"
     << "splot $surface using 1:2:3 with pm3d notitle\n";
  return gp.str();
}

// Runs `gnuplot script`, its messages into `log`; returns gnuplot's exit status, or -1
// if it could not be started.
int run_gnuplot(const std::filesystem::path& script_file, const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = "gnuplot";
  std::string arg = script_file.string();
  char* argv[] = {program.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

void render_script(const std::string& text, const std::filesystem::path& image) {
  std::filesystem::path script_file = image;
  script_file.replace_extension(".gp");
  {
    std::ofstream out(script_file);
    out << text;
    if (!out) throw PlotError("cannot write plot script " + script_file.string());
  }
  std::filesystem::path log = script_file;
  log += ".log";
  const int status = run_gnuplot(script_file, log);
  if (status < 0) throw PlotError("cannot run gnuplot for " + image.string() + " (is gnuplot installed?)");
  if (status != 0) {
    throw PlotError("gnuplot failed on " + script_file.string() + " (exit " + std::to_string(status) + ", see " +
                    log.string() + ")");
  }
  std::filesystem::remove(log);
}

}  // namespace

std::string figure_script(const Figure& f, const std::filesystem::path& image) {
  std::ostringstream gp;
  const int height_px = f.panel_height_px * static_cast<int>(f.panels.size());
  const int pt = font_pt(f.width_px);
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    for (std::size_t s = 0; s < f.panels[p].series.size(); ++s) {
      gp << data_block(block_name(p, s), f.panels[p].series[s]);
    }
  }
  const Layout at = layout(f, height_px, pt);
  gp << terminal(image, f.width_px, height_px, pt) << kResponseColours << "set grid xtics ytics lw 1 lc rgb '#d0d0d0' dt solid\n"
     << "set style textbox opaque noborder\n"
     << "set key outside right top vertical Left reverse samplen 3\n"
     << "set lmargin at screen " << at.left << "\nset rmargin at screen " << at.right << "\n"
     << x_range(f) << event_marks(f) << "set multiplot title " << quoted(f.title) << "\n";
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const PlotPanel& panel = f.panels[p];
    gp << "set tmargin at screen " << at.top[p] << "\nset bmargin at screen " << at.bottom[p] << "\n"
       << y_range(panel) << "set ylabel " << quoted(panel.y_label) << "\n"
       << "set xlabel " << quoted(p + 1 == f.panels.size() ? f.x_label : "") << "\n"
       << plot_command(panel, p) << (p == 0 ? "unset label\n" : "");
  }
  gp << "unset multiplot\n";
  return gp.str();
}

void render_figure(const Figure& figure, const std::filesystem::path& image) {
  render_script(figure_script(figure, image), image);
}

void render_surface(const SurfaceFigure& figure, const std::filesystem::path& image) {
  render_script(surface_script(figure, image), image);
}

}  // namespace quadsim
