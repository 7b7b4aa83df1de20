#include "apps/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <charconv>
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
std::string terminal(const std::filesystem::path& image, int width_px, int height_px) {
  std::ostringstream out;
  out << "set terminal " << (image.extension() == ".svg" ? "svg" : "pngcairo") << " noenhanced size " << width_px << ","
      << height_px << " font 'DejaVu Sans,10'\n"
      << "set output " << quoted(image.string()) << "\n";
  return out.str();
}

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

std::string script(const Figure& f, const std::filesystem::path& image) {
  std::ostringstream gp;
  const int height_px = f.panel_height_px * static_cast<int>(f.panels.size());
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    for (std::size_t s = 0; s < f.panels[p].series.size(); ++s) {
      gp << data_block(block_name(p, s), f.panels[p].series[s]);
    }
  }
  gp << terminal(image, f.width_px, height_px) << "set grid\nset key top right\n"
     << "set multiplot layout " << f.panels.size() << ",1 title " << quoted(f.title) << "\n";
  for (std::size_t p = 0; p < f.panels.size(); ++p) {
    const PlotPanel& panel = f.panels[p];
    gp << y_range(panel) << "set ylabel " << quoted(panel.y_label) << "\n"
       << "set xlabel " << quoted(p + 1 == f.panels.size() ? f.x_label : "") << "\n"
       << "plot ";
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      const PlotSeries& series = panel.series[s];
      gp << (s ? ", " : "") << block_name(p, s) << " using 1:2 with "
         << (series.points ? "points pt 7 ps 0.5" : "lines lw 2") << (series.dashed ? " dt 2" : "")
         << " title " << quoted(series.title);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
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
     << terminal(image, f.width_px, f.height_px) << "set title " << quoted(f.title) << "\nset xlabel "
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

void render_figure(const Figure& figure, const std::filesystem::path& image) {
  render_script(script(figure, image), image);
}

void render_surface(const SurfaceFigure& figure, const std::filesystem::path& image) {
  render_script(surface_script(figure, image), image);
}

}  // namespace quadsim
