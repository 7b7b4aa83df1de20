#pragma once
// Progress of one run (or a sweep) on stderr: a bar with the sim time (or the count) and an ETA when stderr is a
// terminal, nothing otherwise (logs and CI want the final lines only).

#include <chrono>
#include <string>

namespace quadsim {

class ProgressBar {
 public:
  // Draws only if `enabled` and stderr is a terminal. The progress is sim time [s], or a
  // count of `unit` (e.g. "samples") if one is given.
  ProgressBar(std::string label, double total_s, bool enabled, std::string unit = "");
  void update(double t_s);  // redraws at most 10 times a second
  void finish();            // erases the bar

 private:
  std::string label_;
  double total_s_;
  std::string unit_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace quadsim
