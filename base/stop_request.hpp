#pragma once
// A graceful stop on SIGINT or SIGTERM (Ctrl-C; the warning a batch scheduler sends before it
// kills a job): the handler only records the signal, and long loops poll stop_requested() and end
// at a consistent point (a run writes its checkpoint and summary, then stops). A second signal of
// the same kind takes its default action, so a stuck process can still be killed.
#include <stdexcept>

namespace capsflow {

// Thrown by a run, ensemble or sweep that stopped on request after saving what it computed; the
// program exits with exit_status_for_signal(stop_signal()). Rerunning the same command (a run:
// with --resume) continues bitwise as if it had not stopped.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs the handlers for the lifetime of the object (the command-line program does; a library
// user, e.g. Python, keeps its own signal handling) and restores the previous ones on destruction.
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
};

// The signal that asked for the stop (SIGINT or SIGTERM), or 0 while none has.
int stop_signal();
inline bool stop_requested() { return stop_signal() != 0; }

// Exit status of a program stopped by `signal`: 128 + signal, as a shell reports it.
inline int exit_status_for_signal(int signal) { return 128 + signal; }

}  // namespace capsflow
