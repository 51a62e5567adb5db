// The exit status of every railcar command (docs/cli.md, README): scripts and
// sweeps branch on it, so each value has one meaning across commands.
#pragma once

#include <stdexcept>

namespace railcar {

enum ExitCode : int {
  kExitCompleted = 0,
  kExitInternal = 1,    // a bug or an unexpected system failure
  kExitBadInput = 2,    // usage, option values, assembly or track errors, an output that cannot be
                        // written or replaced (not a railcar output, disk full, stdout closed)
  kExitRunFailed = 3,   // a run failed: non-finite or runaway state, a plugin that threw mid-run, or a sweep case did
  kExitSighup = 129,    // 128 + SIGHUP
  kExitSigint = 130,    // 128 + SIGINT: interrupted, partial outputs written
  kExitSigterm = 143,   // 128 + SIGTERM
};

/// Bad input found after the command line was parsed: printed after
/// `railcar: error: ` (core/output/bad_input_report.hpp) and the command exits
/// with kExitBadInput.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Bad input that railcar's own diagnostics already describe: whole lines in
/// `file:line:col: error: ...` form (core/spec/diagnostics.hpp), each ending in
/// a newline, printed as they are. Only a throw site holding such lines uses it
/// (a message that merely contains ": error: " is no diagnostic).
struct DiagnosedInput : BadInput {
  using BadInput::BadInput;
};

}  // namespace railcar
