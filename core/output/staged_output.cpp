#include "core/output/staged_output.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cerrno>
#include <sstream>
#include <chrono>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>
#include <unistd.h>

#include "core/util/exit_codes.hpp"
#include "core/util/file_text.hpp"

namespace railcar {

namespace fs = std::filesystem;

namespace {

fs::path folder(const fs::path& dir) { return dir.has_filename() ? dir : dir.parent_path(); }  // "out/" is "out"

fs::path sibling(const fs::path& dir, const std::string& tag, long pid) {
  return dir.string() + "." + tag + "-" + std::to_string(pid);
}

/// The pid of `name` if it is `<base>.<tag>-<digits>`, else 0.
long staging_pid(const std::string& name, const std::string& base, const std::string& tag) {
  const std::string prefix = base + "." + tag + "-";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string digits = name.substr(prefix.size());
  if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return 0;
  return std::strtol(digits.c_str(), nullptr, 10);
}

bool dead(long pid) { return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

void note(std::string& log, const std::string& line) {
  std::fprintf(stderr, "railcar: %s\n", line.c_str());
  log += line + "\n";
}

}  // namespace

bool is_railcar_output(const fs::path& dir) {
  std::error_code ec;
  const fs::path m = dir / kOutputMarker;
  if (!fs::is_regular_file(fs::symlink_status(m, ec))) return false;  // a link is not railcar's marker
  try {
    return read_file_text(m, 256) == kOutputMarkerText;
  } catch (const UnreadableFile&) {
    return false;  // replaced by a FIFO since, unreadable, or too large: not the marker
  }
}

std::string output_folder_problem(const std::string& out) {
  if (out.empty()) return "expected a folder name, got an empty one";
  // The last part as written ("a/b/.." is "..", not "a"; "a/" is "a").
  fs::path n(out);
  while (!n.has_filename() && n.has_relative_path()) n = n.parent_path();
  const fs::path name = n.filename();
  if (name.empty() || name == "." || name == "..")
    return "'" + out + "' is " + (name.empty() ? "the root folder" : name == "." ? "the current folder" : "a parent folder") +
           ": railcar writes its output as a folder of its own, which replaces DIR whole; name one, e.g. '" +
           (fs::path(out) / "railcar-out").lexically_normal().string() + "'";
  return "";
}

void check_replaceable(const fs::path& dir_in, bool force, const std::string& option) {
  const fs::path dir = folder(dir_in);
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st))
    throw BadInput(option + ": '" + dir.string() + "' exists and is not a folder: refusing to replace it");
  if (force || is_railcar_output(dir)) return;
  const bool empty = fs::is_empty(dir, ec);
  if (!ec && empty) return;  // nothing in it to lose
  throw BadInput(option + ": '" + dir.string() + "' exists and is not a railcar output (it has no " + kOutputMarker +
                 " file): refusing to replace it; choose another folder, or pass --force to replace it and all it holds");
}

std::string clean_stale_staging(const fs::path& dir_in) {
  const fs::path dir = folder(dir_in);
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  const std::string base = dir.filename().string();
  std::string log;
  std::error_code ec;
  std::vector<std::pair<fs::path, long>> tmps, olds;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (const long p = staging_pid(name, base, "tmp"); dead(p)) tmps.emplace_back(it->path(), p);
    if (const long p = staging_pid(name, base, "old"); dead(p)) olds.emplace_back(it->path(), p);
  }
  auto unproven = [&](const fs::path& f, long pid) {
    if (is_railcar_output(f)) return false;
    note(log, "left '" + f.string() + "' alone: named like the staging folder of process " + std::to_string(pid) +
                  " (not running) but without railcar's " + kOutputMarker + " marker");
    return true;
  };
  for (const auto& [old, pid] : olds) {
    if (unproven(old, pid)) continue;  // not provably ours: left alone (a --force'd user folder, or not railcar's)
    std::error_code e;
    if (!fs::exists(dir, e)) {
      // The swap of process `pid` stopped between its two renames: this is the previous output.
      fs::rename(old, dir, e);
      note(log, e ? "cannot restore '" + old.string() + "' (left by process " + std::to_string(pid) +
                        ") as '" + dir.string() + "': " + e.message()
                  : "restored '" + dir.string() + "' from '" + old.string() + "' (left by process " +
                        std::to_string(pid) + ", which died during its output swap)");
    } else {
      fs::remove_all(old, e);
      note(log, (e ? "cannot remove stale '" : "removed stale '") + old.string() + "' (left by process " +
                    std::to_string(pid) + ")" + (e ? ": " + e.message() : std::string()));
    }
  }
  for (const auto& [tmp, pid] : tmps) {
    if (unproven(tmp, pid)) continue;
    std::error_code e;
    fs::remove_all(tmp, e);
    note(log, (e ? "cannot remove stale staging folder '" : "removed stale staging folder '") + tmp.string() +
                  "' (left by process " + std::to_string(pid) + ")" + (e ? ": " + e.message() : std::string()));
  }
  return log;
}

std::string clean_stale_parts(const fs::path& folder, const std::string& name) {
  std::string log;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const long pid = staging_pid(it->path().filename().string(), name, "part");
    std::error_code e;
    if (!dead(pid) || !fs::is_regular_file(fs::symlink_status(it->path(), e))) continue;
    fs::remove(it->path(), e);
    note(log, (e ? "cannot remove stale '" : "removed stale '") + it->path().string() + "' (left by process " +
                  std::to_string(pid) + ")" + (e ? ": " + e.message() : std::string()));
  }
  return log;
}

StagedOutput::StagedOutput(const fs::path& dir, bool force) : dir_(folder(dir)), force_(force) {
  if (const std::string problem = output_folder_problem(dir.string()); !problem.empty())
    throw BadInput("--out: " + problem);
  check_replaceable(dir_, force);
  clean_stale_staging(dir_);
  staging_ = sibling(dir_, "tmp", getpid());
  std::error_code ec;
  if (fs::exists(staging_, ec) && !is_railcar_output(staging_))
    throw BadInput("--out: '" + staging_.string() + "' exists and is not railcar's staging folder: refusing to use it");
  fs::remove_all(staging_, ec);  // railcar's own (its marker, above); a link is removed, not followed
  ec.clear();
  if (!dir_.parent_path().empty()) fs::create_directories(dir_.parent_path(), ec);
  // A fresh folder, made here (an existing one, even a planted link, fails):
  // nothing in it can point elsewhere. Its files are created exclusively too.
  bool created = false;
  if (!ec) created = fs::create_directory(staging_, ec);
  if (!ec && !created) ec = std::make_error_code(std::errc::file_exists);
  // The marker first: from here on the folder is provably railcar's.
  std::string marker_error;
  if (!ec) try {
      write_new_file(staging_ / kOutputMarker, kOutputMarkerText);
    } catch (const UnwritableFile& e) {
      marker_error = e.what();
    }
  if (ec || !marker_error.empty()) {
    std::error_code e;
    if (created) fs::remove_all(staging_, e);
    throw BadInput("output directory '" + dir_.string() + "' cannot be written (could not create '" +
                   staging_.string() + "'" + (ec ? ": " + ec.message() : ": " + marker_error) + ")");
  }
}

StagedOutput::~StagedOutput() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedOutput::write(const std::string& name, const std::string& text) const {
  try {
    write_new_file(path(name), text);
  } catch (const UnwritableFile& e) {
    throw BadInput(e.what());
  }
}

bool StagedOutput::commit() {
  const fs::path old = sibling(dir_, "old", getpid());
  std::error_code ec;
  if (fs::exists(old, ec) && is_railcar_output(old)) fs::remove_all(old, ec);
  // The marker may have been lost with a full disk: without it the folder could not be replaced next time.
  if (!is_railcar_output(staging_)) {
    fs::remove(staging_ / kOutputMarker, ec);  // a marker cut short: ours, made in our fresh folder
    write(kOutputMarker, kOutputMarkerText);
  }
  // Checked again: DIR may have appeared (or changed) while the command computed.
  // From here on a failure keeps the staging folder: it holds the computed output.
  try {
    check_replaceable(dir_, force_);
  } catch (const BadInput& e) {
    committed_ = true;
    throw BadInput(std::string(e.what()) + "; the new output is left in '" + staging_.string() + "'");
  }
  const bool had_old = fs::exists(dir_, ec);
  if (had_old) {
    fs::rename(dir_, old, ec);
    if (ec) committed_ = true;
    if (ec)
      throw BadInput("cannot replace output directory '" + dir_.string() + "' (rename to '" + old.string() +
                     "': " + ec.message() + "); the new output is left in '" + staging_.string() + "'");
  }
  // Test seam (docs/robustness.md): the signal tests stop here, between the two renames.
  if (const char* pause = std::getenv("RAILCAR_TEST_SWAP_PAUSE_MS"))
    std::this_thread::sleep_for(std::chrono::milliseconds(std::atol(pause)));
  fs::rename(staging_, dir_, ec);
  if (ec) {
    committed_ = true;
    std::string why = "cannot create output directory '" + dir_.string() + "' (rename from '" + staging_.string() +
                      "': " + ec.message() + ")";
    if (had_old) {
      std::error_code back;
      fs::rename(old, dir_, back);  // put the previous output back
      if (back) why += "; the previous output could not be put back and is in '" + old.string() + "'";
    }
    throw BadInput(why + "; the new output is left in '" + staging_.string() + "'");
  }
  committed_ = true;
  if (!had_old) return true;
  fs::remove_all(old, ec);
  if (!ec) return true;
  std::fprintf(stderr, "railcar: error: the new output is in '%s', but the previous one could not be removed: '%s' is left (%s)\n",
               dir_.c_str(), old.c_str(), ec.message().c_str());
  return false;
}

}  // namespace railcar
