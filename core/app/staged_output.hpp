// Nothing lost, nothing half-overwritten: a command writes every output file
// into a staging folder `DIR.tmp-<pid>` next to DIR, and commit() swaps it in
// by renames (DIR -> DIR.old-<pid>, staging -> DIR, then the old one removed).
// An existing DIR is therefore either the previous complete output or the new
// complete one. A failed or interrupted run still commits: its files hold what
// was computed and summary.json says why. Only an internal error (an exception
// before commit) leaves DIR untouched and removes the staging folder.
#pragma once

#include <filesystem>
#include <string>

namespace railcar {

class StagedOutput {
 public:
  /// Creates the staging folder (and DIR's parent); throws BadInput naming the
  /// folder if it cannot be written, so the command fails before it computes.
  explicit StagedOutput(const std::filesystem::path& dir);
  ~StagedOutput();  // removes the staging folder if not committed
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// Where to write `name` now (inside the staging folder).
  std::filesystem::path path(const std::string& name) const { return staging_ / name; }
  /// Writes a whole file; throws std::runtime_error if it cannot.
  void write(const std::string& name, const std::string& text) const;
  /// Swaps the staging folder in as DIR.
  void commit();
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_, staging_;
  bool committed_ = false;
};

}  // namespace railcar
