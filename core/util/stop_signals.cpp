#include "core/util/stop_signals.hpp"

#include <string>

#include <csignal>

namespace railcar {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void on_stop_signal(int sig) {
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);  // the first signal decides the exit status
  g_stop.store(true);
}

}  // namespace

const std::atomic<bool>& install_stop_handlers() {
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    // No SA_RESETHAND: a second signal (an impatient Ctrl-C, `timeout` sending
    // TERM then INT) would otherwise kill the process mid-swap with nothing saved.
    sa.sa_flags = SA_RESTART;
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
    return true;
  }();
  (void)installed;
  return g_stop;
}

void ignore_write_signals() {
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
}

int stop_signal() { return g_signal.load(); }

int interrupted_exit_code() { return 128 + (stop_signal() ? stop_signal() : SIGINT); }

void throw_if_stopped(const char* what) {
  if (const int sig = stop_signal())
    throw Interrupted(std::string(what) + ": interrupted by signal " + std::to_string(sig) + "; nothing written");
}

}  // namespace railcar
