// Runs the real railcar executable (RAILCAR_EXE, from CMake) as a child
// process with an argument list (no shell), capturing stdout, stderr and the
// exit status; or starts it in the background for the signal test.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/output/csv_header.hpp"

extern char** environ;

namespace railcar::cli_test {

namespace fs = std::filesystem;

struct Result {
  int status = -1;  // exit status, or -1 if killed by a signal
  std::string out, err;
};

/// JSON as railcar writes it (core/output/json_text.hpp): keys in file order.
using Json = nlohmann::ordered_json;

/// The JSON file at `p`; throws if it is not JSON.
inline Json json_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return Json::parse(f);
}

/// A CSV cell (%.17g, "nan"/"inf") and a JSON number (null for a non-finite
/// one) that hold the same double, bit for bit (for -0.0 too).
inline bool same_number(const std::string& cell, const Json& v) {
  if (v.is_null()) return cell == "nan" || cell == "inf" || cell == "-inf";
  if (!v.is_number()) return false;
  const double a = std::strtod(cell.c_str(), nullptr), b = v.get<double>();
  return a == b && std::signbit(a) == std::signbit(b);
}

/// What a run's summary.json holds for a sweep.csv value column (docs/cli.md):
/// metrics.NAME, aar_pass, aar_carbodies.BODY.pass, ride.BODY.POINT.INDEX, else
/// results.NAME. null if the summary has no such field.
inline Json summary_field(const Json& sum, const std::string& column) {
  if (column.rfind("metrics.", 0) == 0) return sum["metrics"].value(column.substr(8), Json());
  if (column == "aar_pass") return sum["aar"]["pass"];
  if (column.rfind("aar_carbodies.", 0) == 0) {
    for (const Json& v : sum["aar_carbodies"])
      if ("aar_carbodies." + v["body"].get<std::string>() + ".pass" == column) return v["pass"];
    return Json();
  }
  if (column.rfind("ride.", 0) == 0) {
    for (const Json& p : sum["ride"]) {
      const std::string prefix = "ride." + p["body"].get<std::string>() + "." + p["point"].get<std::string>() + ".";
      if (column.rfind(prefix, 0) == 0 && column.find('.', prefix.size()) == std::string::npos)
        return p.value(column.substr(prefix.size()), Json());
    }
    return Json();
  }
  return sum["results"].value(column, Json());
}

/// A sweep.csv cell against summary_field: the same double, or 1/0 for a verdict.
inline bool same_field(const std::string& cell, const Json& field) {
  if (field.is_boolean()) return cell == (field.get<bool>() ? "1" : "0");
  return same_number(cell, field);
}

inline std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// A scratch folder per test (ctest runs the tests in parallel).
inline fs::path scratch(const std::string& test) {
  const fs::path d = fs::path(RAILCAR_TEST_TMP) / test;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// railcar's argument and environment vectors (execve's), with the strings they point into.
struct Command {
  std::vector<std::string> words, env_words;
  std::vector<char*> argv, envp;
  /// `path`, if not empty, replaces PATH; each NAME=VALUE of `env` replaces NAME
  /// or adds it. An inherited NAME is left out, not merely followed: getenv
  /// returns the first entry of a name.
  Command(const std::vector<std::string>& args, const std::string& path, const std::vector<std::string>& env = {}) {
    std::vector<std::string> set = env;
    if (!path.empty()) set.push_back("PATH=" + path);
    for (char** e = environ; *e; ++e) {
      const std::string entry = *e;
      bool replaced = false;
      for (const auto& s : set) replaced = replaced || entry.rfind(s.substr(0, s.find('=') + 1), 0) == 0;
      if (!replaced) env_words.push_back(entry);
    }
    env_words.insert(env_words.end(), set.begin(), set.end());
    words = {RAILCAR_EXE};
    words.insert(words.end(), args.begin(), args.end());
    for (auto& w : env_words) envp.push_back(w.data());
    envp.push_back(nullptr);
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
  }
};

/// Starts railcar with `args`, stdout and stderr to the given files; returns its
/// pid (-1 if it could not be started). `path`, if given, replaces the PATH it
/// sees; `env` sets NAME=VALUE entries for it only.
inline pid_t start(const std::vector<std::string>& args, const fs::path& out, const fs::path& err,
                   const std::string& path = "", const std::vector<std::string>& env = {}) {
  Command c(args, path, env);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  if (posix_spawn(&pid, c.argv[0], &fa, nullptr, c.argv.data(), c.envp.data()) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

/// The exit status of `pid`; -1 if a signal ended it or it was never started
/// (pid -1: waitpid(-1) would wait for any child, or report none as status 0).
inline int wait_status(pid_t pid) {
  if (pid < 0) return -1;
  int raw = 0;
  if (waitpid(pid, &raw, 0) != pid) return -1;
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/// Runs railcar to the end; `dir` holds the captured streams. `path` and `env` as for start().
inline Result railcar(const std::vector<std::string>& args, const fs::path& dir, const std::string& path = "",
                      const std::vector<std::string>& env = {}) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  Result r;
  r.status = wait_status(start(args, out, err, path, env));
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// How spawn() starts railcar, beyond its arguments.
struct Launch {
  fs::path out, err;              // stdout and stderr files ("" with the fds below)
  int out_fd = -1, err_fd = -1;   // or these descriptors (e.g. a pipe's write end)
  std::string path;               // replaces PATH if not empty
  std::vector<std::string> env;   // extra NAME=VALUE
  long file_size_limit = -1;      // RLIMIT_FSIZE [bytes] (a full disk), SIGXFSZ ignored; -1: none
  bool sigxfsz_default = false;   // with file_size_limit: leave SIGXFSZ's default action (railcar must ignore it)
  unsigned timeout_s = 0;         // SIGALRM kills it after this long (a hang fails the test, never blocks it); 0: none
  std::string cwd;                // its working directory ("" : this one)
  // Called with its pid while it is stopped just before execve (to plant files
  // named after its pid); it continues when this returns.
  std::function<void(pid_t)> while_stopped;
};

/// fork + execve (no shell): for what posix_spawn cannot set (a file size limit).
inline pid_t spawn(const std::vector<std::string>& args, const Launch& l) {
  Command c(args, l.path, l.env);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // The child: only async-signal-safe calls from here.
  const int out = l.out_fd >= 0 ? l.out_fd : open(l.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = l.err_fd >= 0 ? l.err_fd : open(l.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  dup2(out, 1);
  dup2(err, 2);
  if (!l.cwd.empty() && chdir(l.cwd.c_str()) != 0) _exit(126);
  if (l.timeout_s > 0) alarm(l.timeout_s);  // a pending alarm survives execve
  if (l.file_size_limit >= 0) {
    // Writes beyond the limit fail with EFBIG, as on a full disk (or, at the
    // default action, SIGXFSZ kills the process unless it ignores it itself).
    signal(SIGXFSZ, l.sigxfsz_default ? SIG_DFL : SIG_IGN);
    const rlimit r{static_cast<rlim_t>(l.file_size_limit), static_cast<rlim_t>(l.file_size_limit)};
    setrlimit(RLIMIT_FSIZE, &r);
  }
  if (l.while_stopped) raise(SIGSTOP);
  execve(c.argv[0], c.argv.data(), c.envp.data());
  _exit(126);
}

/// spawn() to the end; `dir` holds the captured streams.
inline Result railcar_with(const std::vector<std::string>& args, const fs::path& dir, Launch l) {
  l.out = dir / "stdout.txt";
  l.err = dir / "stderr.txt";
  Result r;
  const pid_t pid = spawn(args, l);
  if (l.while_stopped && pid > 0) {
    int raw = 0;
    if (waitpid(pid, &raw, WUNTRACED) == pid && WIFSTOPPED(raw)) l.while_stopped(pid);
    kill(pid, SIGCONT);
  }
  r.status = wait_status(pid);
  r.out = slurp(l.out);
  r.err = slurp(l.err);
  return r;
}

/// The pid of a process that has exited (and been reaped): a dead railcar's.
inline pid_t dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

inline bool have_gnuplot() {
  for (const char* d : {"/usr/bin", "/usr/local/bin", "/bin"})
    if (fs::exists(fs::path(d) / "gnuplot")) return true;
  return false;
}

inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}

inline std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> v;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) v.push_back(f);
  return v;
}

/// A CSV header's column names without their units ("carbody.roll [rad]" -> "carbody.roll").
inline std::vector<std::string> names(const std::vector<std::string>& header) {
  std::vector<std::string> v;
  for (const auto& h : header) v.push_back(split_csv_header(h).name);
  return v;
}

inline const std::string kCar = RAILCAR_ASSEMBLIES_DIR "/listing_car.toml";

}  // namespace railcar::cli_test
