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

/// The message for a usage error, naming the option and what was expected.
std::string usage_message(const CLI::ParseError& e);

}  // namespace railcar
