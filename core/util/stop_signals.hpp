// SIGINT, SIGTERM and SIGHUP stop a run cleanly: the handler only sets an
// atomic flag (async-signal-safe), the run loop polls it (RunSettings::stop),
// and the command writes what was computed, swaps its output folder in whole
// and exits with 128 + the first signal's number. Further stop signals are
// noted and change nothing: they must not abandon the staging of what the
// first one asked to save (SIGKILL still ends a stuck process; the next run
// into the same folder cleans up after it, core/output/staged_output.hpp).
// SIGPIPE is ignored (a closed progress pipe must not kill a run): writes to
// the closed pipe fail with EPIPE instead, and stdout's are reported at exit.
#pragma once

#include <atomic>
#include <stdexcept>

namespace railcar {

/// Thrown where a stop signal ends work that has nothing to save yet (a
/// sweep's planning); railcar_main says so and exits 128 + the signal.
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws Interrupted("<what>: interrupted by signal N; nothing written") if a
/// stop signal has come.
void throw_if_stopped(const char* what);

/// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& install_stop_handlers();

/// Ignores SIGPIPE and SIGXFSZ (every command, from main()): a closed pipe or
/// a file beyond `ulimit -f` is then a write error (EPIPE, EFBIG), reported
/// as an output that cannot be written and the staging folder cleaned up,
/// instead of a silent death that leaves it behind. Child processes get
/// SIGPIPE's default action back (core/util/child_process.hpp) but keep SIGXFSZ
/// ignored: gnuplot's PNG beyond the limit is then an incomplete file, which
/// plot reports as unwritten, not a gnuplot crash.
void ignore_write_signals();

/// The first stop signal received, 0 if none.
int stop_signal();

/// 130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP (128 + the first signal).
int interrupted_exit_code();

}  // namespace railcar
