// Child processes without a shell (docs/robustness.md): started by
// posix_spawnp from an argument vector, so no character of a path or name is
// ever interpreted. The child gets the default SIGPIPE action back (railcar
// ignores it, and an ignored signal is inherited across exec) and an empty
// signal mask.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace railcar {

/// Runs argv[0] (looked up in PATH) with `argv`, in `cwd` (if not empty), its
/// stdin from /dev/null, stdout to `out` and stderr to `err` (empty: inherited;
/// "/dev/null" to discard). Returns the exit status, 127 if it could not be
/// started, 128 + the signal if one ended it.
int run_child(const std::vector<std::string>& argv, const std::filesystem::path& cwd = {},
              const std::filesystem::path& out = {}, const std::filesystem::path& err = {});

}  // namespace railcar
