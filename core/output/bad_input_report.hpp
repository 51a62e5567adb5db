// How a refusal reaches stderr: railcar's own diagnostics (DiagnosedInput,
// whole `file:line:col: error:` lines) as they are, every other message after
// `railcar: error: `, and in both the control characters of echoed input
// (a record's value, a file or option name) escaped, so that a hostile
// summary.json can neither forge a diagnostic line nor send the terminal an
// escape sequence.
#pragma once

#include <exception>
#include <string>

namespace railcar {

/// The text to print for `e` (a BadInput, UnreadableFile, UnwritableFile or any
/// other message about bad input), ending in a newline.
std::string bad_input_report(const std::exception& e);

}  // namespace railcar
