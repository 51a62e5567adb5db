// SIGINT and SIGTERM stop a run cleanly: the handler only sets an atomic flag
// (async-signal-safe), the run loop polls it (RunSettings::stop), and the
// command writes what was computed and exits with 128 + the signal number.
#pragma once

#include <atomic>

namespace railcar {

/// Installs the handlers (once) and returns the flag they set. A second signal
/// of the same kind gets the default action (a stuck run can still be killed).
const std::atomic<bool>& install_stop_handlers();

/// The first stop signal received, 0 if none.
int stop_signal();

/// 130 for SIGINT, 143 for SIGTERM (128 + the signal).
int interrupted_exit_code();

}  // namespace railcar
