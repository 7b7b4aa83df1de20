#include "apps/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace quadsim {

namespace {

constexpr int kBarWidth = 30;  // characters
constexpr std::chrono::milliseconds kRedrawPeriod{100};

}  // namespace

ProgressBar::ProgressBar(std::string label, double total_s, bool enabled, std::string unit)
    : label_(std::move(label)),
      total_s_(total_s),
      unit_(std::move(unit)),
      enabled_(enabled && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - kRedrawPeriod) {}

void ProgressBar::update(double t_s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < kRedrawPeriod) return;
  last_draw_ = now;
  const double fraction = std::clamp(total_s_ > 0.0 ? t_s / total_s_ : 1.0, 0.0, 1.0);
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  // Constant speed so far: the rest takes elapsed (1 - f) / f.
  const double eta_s = fraction > 0.0 ? elapsed_s * (1.0 - fraction) / fraction : 0.0;
  const int filled = static_cast<int>(fraction * kBarWidth);
  const bool time = unit_.empty();
  std::fprintf(stderr, "\r%s [%s%s] %3d%%  %s%.*f/%.*f %s  ETA %.0f s ", label_.c_str(),
               std::string(filled, '#').c_str(), std::string(kBarWidth - filled, '.').c_str(),
               static_cast<int>(fraction * 100.0), time ? "t " : "", time ? 2 : 0, t_s, time ? 2 : 0, total_s_,
               time ? "s" : unit_.c_str(), eta_s);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r\033[K");  // carriage return, erase the line
  std::fflush(stderr);
}

}  // namespace quadsim
