// railcar's conventions for its command lines, shared by main and by rerun's
// parse of a recorded command line: every scalar option given twice takes its
// last value (docs/cli.md; scripts append overrides), and a usage error is
// railcar's own line, never CLI11's text for a program ("This should be
// caught in your main function", "At Most 1 required").
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace railcar {

/// Sets the option defaults of `app`; call before adding its subcommands (they copy them).
void use_railcar_option_defaults(CLI::App& app);

/// The message for a usage error, naming the option and what was expected; `command` is the
/// (sub)command being parsed when `e` was thrown (its options name what they expect).
std::string usage_message(const CLI::ParseError& e, const CLI::App& command);

/// The (sub)command `app`'s parse reached: the deepest one selected, else `app` itself.
const CLI::App& parsed_command(const CLI::App& app);

}  // namespace railcar
