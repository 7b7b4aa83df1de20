#pragma once
// The signals that stop a run cleanly: SIGINT (Ctrl-C), SIGTERM (how Slurm, Kubernetes and
// docker stop a job) and SIGHUP (a closed terminal or ssh session). The first of them is
// stored in the stop flag, which every run polls at the end of its tick: the outputs are
// completed and marked interrupted, and the exit code names the signal (129, 130, 143;
// scenario/run/exit_codes.hpp). A second one gets the default action, in case something
// does not poll.

#include "quadsim/engine/input.hpp"

namespace quadsim {

// The process's stop flag: 0 until a stop signal arrives, then its number.
StopFlag& stop_flag();

// Installs the handlers for the three signals.
void handle_stop_signals();

}  // namespace quadsim
