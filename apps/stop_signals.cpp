#include "apps/stop_signals.hpp"

#include <csignal>

namespace quadsim {

namespace {

StopFlag g_stop{0};
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Async-signal-safe: a lock-free store, and signal().
extern "C" void on_stop_signal(int signal) {
  int none = 0;
  g_stop.compare_exchange_strong(none, signal);  // the first signal is the one reported
  for (const int s : kStopSignals) std::signal(s, SIG_DFL);
}

}  // namespace

StopFlag& stop_flag() { return g_stop; }

void handle_stop_signals() {
  for (const int s : kStopSignals) std::signal(s, on_stop_signal);
}

}  // namespace quadsim
