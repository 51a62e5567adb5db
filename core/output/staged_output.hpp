// Nothing lost, nothing half-overwritten, nothing destroyed that railcar did
// not create (docs/robustness.md). A command writes every output file into a
// staging folder `DIR.tmp-<pid>` next to DIR, and commit() swaps it in by
// renames (DIR -> DIR.old-<pid>, staging -> DIR, then the old one removed). An
// existing DIR is therefore either the previous complete output or the new
// complete one. A failed or interrupted run still commits: its files hold what
// was computed and summary.json says why. Only an internal error (an exception
// before commit) leaves DIR untouched and removes the staging folder.
//
// Every folder railcar writes holds the marker file `.railcar-output`. An
// existing DIR is replaced only if it holds the marker (or is empty); anything
// else is refused as bad input unless `force`. Staging folders left by a
// railcar process that died (SIGKILL, power loss) are recognised by their name
// `DIR.tmp-<pid>` / `DIR.old-<pid>`, their marker and the pid being dead, and
// cleaned up (or put back, for an old output whose DIR is missing) by the next
// command writing into DIR, which says so on stderr.
#pragma once

#include <filesystem>
#include <string>

namespace railcar {

/// The marker's file name and its content line.
inline constexpr const char* kOutputMarker = ".railcar-output";
inline constexpr const char* kOutputMarkerText = "railcar output folder: railcar may replace it (docs/cli.md)\n";

/// Does `dir` hold railcar's marker (a regular file whose content is kOutputMarkerText)?
bool is_railcar_output(const std::filesystem::path& dir);

/// Why `out` cannot be an output folder ("" if it can): empty, or a name
/// whose last part is the root, "." or ".." (a folder that cannot be swapped
/// out whole). Checked before anything is computed.
std::string output_folder_problem(const std::string& out);

/// Throws BadInput unless `dir` may receive railcar's files: it does not
/// exist, is empty, holds the marker, or `force`.
void check_replaceable(const std::filesystem::path& dir, bool force, const std::string& option = "--out");

/// Removes (or restores) the staging folders of dead railcar processes next to
/// `dir`; returns one line per folder acted on (each also printed on stderr).
std::string clean_stale_staging(const std::filesystem::path& dir);

/// Removes the part files `folder/<name>.part-<pid>` (a file being written as
/// `name`, then renamed in: psd's `.psd.csv.part-PID`) whose process is dead:
/// regular files only (a link or a folder so named is left alone); returns one
/// line per file acted on (each also printed on stderr).
std::string clean_stale_parts(const std::filesystem::path& folder, const std::string& name);

class StagedOutput {
 public:
  /// Checks DIR (check_replaceable), cleans stale staging folders, creates the
  /// staging folder with the marker (and DIR's parent); throws BadInput naming
  /// the folder if it cannot be written, so the command fails before it computes.
  explicit StagedOutput(const std::filesystem::path& dir, bool force = false);
  ~StagedOutput();  // removes the staging folder if not committed
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// Where to write `name` now (inside the staging folder).
  std::filesystem::path path(const std::string& name) const { return staging_ / name; }
  /// Writes a whole new file (core/util/file_text.hpp: created exclusively,
  /// following no link); throws BadInput (an unwritable output) if it cannot.
  void write(const std::string& name, const std::string& text) const;
  /// Swaps the staging folder in as DIR. Throws BadInput if DIR cannot be
  /// replaced (the previous DIR put back; the message names any folder left).
  /// If the new DIR is in place but the previous one cannot be removed, says
  /// so on stderr and returns false (the command then exits non-zero).
  bool commit();
  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& staging() const { return staging_; }

 private:
  std::filesystem::path dir_, staging_;
  bool force_ = false, committed_ = false;
};

}  // namespace railcar
