#include "base/stop_request.hpp"

#include <atomic>
#include <csignal>

namespace capsflow {
namespace {

// Lock-free, hence safe to store from a signal handler ([support.signal]).
std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free);

struct sigaction previous_int, previous_term;

extern "C" void record_stop(int signal) { requested.store(signal, std::memory_order_relaxed); }

void install(int signal, struct sigaction* previous) {
  struct sigaction action {};
  action.sa_handler = record_stop;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a blocking system call the signal interrupts (a wait, a write to a pipe) resumes
  // instead of failing with EINTR;
  // SA_RESETHAND: the second signal gets the default action.
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(signal, &action, previous);
}

}  // namespace

StopOnSignals::StopOnSignals() {
  install(SIGINT, &previous_int);
  install(SIGTERM, &previous_term);
}

StopOnSignals::~StopOnSignals() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

int stop_signal() { return requested.load(std::memory_order_relaxed); }

}  // namespace capsflow
