#include "core/app/usage_errors.hpp"

namespace railcar {

void use_railcar_option_defaults(CLI::App& app) {
  // A list option's values are all kept: TakeLast keeps as many values as the option takes.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

std::string usage_message(const CLI::ParseError& e) {
  // --help and --version are "errors" of CLI11 that only its main-function handler should see.
  if (dynamic_cast<const CLI::CallForHelp*>(&e) || dynamic_cast<const CLI::CallForAllHelp*>(&e))
    return "--help asks for the help text, not for a command to run";
  if (dynamic_cast<const CLI::CallForVersion*>(&e)) return "--version asks for the version, not for a command to run";
  return e.what();
}

}  // namespace railcar
