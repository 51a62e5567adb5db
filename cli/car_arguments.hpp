// What railcar modes and railcar equilibrium read alike from their argument
// lists (the words after the command name, which tests pass directly): the
// car file and its overrides, the load with its bad-input report, and the
// exit statuses of a usage error and an internal one (docs/cli.md).
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/case/analysis_model.hpp"

namespace railcar {

/// ASSEMBLY.toml, --numerics, --set and --unset.
struct CarArguments {
  std::string file, numerics;
  std::vector<std::string> sets;    // --set dotted.path=value, validated by the loader
  std::vector<std::string> unsets;  // --unset dotted.path
};

/// A mistake in the argument list: `railcar: error: <what>` and the command's usage, exit status 2.
struct ArgumentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A command's own option `word`; `value()` takes the word after it (an ArgumentError if none).
/// Returns false for an option the command does not have.
using OwnOption = std::function<bool(const std::string& word, const std::function<std::string()>& value)>;

/// The car arguments of `args`, each other option given to `own`; throws ArgumentError.
CarArguments read_car_arguments(const std::vector<std::string>& args, const OwnOption& own);

/// The car `a` names, loaded and assembled; none after its bad-input report on stderr (exit status 2).
std::optional<AnalysisModel> load_car(const CarArguments& a);

/// `body()`'s exit status; an ArgumentError is reported with `usage` (2), any other exception as internal (1).
int car_command(const char* usage, const std::function<int()>& body);

}  // namespace railcar
