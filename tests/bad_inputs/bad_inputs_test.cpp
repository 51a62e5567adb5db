// The bad-input corpus (docs/robustness.md): every entry of expect.txt must
// fail to load with a `file:line:col: error: <message>` line matching its
// pattern, never crash. Two suites over the same corpus:
//  - LoadAssembly: load_assembly (and assemble and check_generator_rail, for the problems found there)
//    in-process: fast, and what the sanitizer build exercises;
//  - RailcarRun: the real executable, `railcar run FILE --out DIR`, must exit
//    with 2, print the line on stderr and not create DIR.
// The corpus is copied to a temporary folder first, where the unreadable
// truck file (chmod 000) and two named pipes are made (git stores neither).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/util/child_process.hpp"
#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/rail_check.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;

struct Entry {
  std::string file, pattern;
};
void PrintTo(const Entry& e, std::ostream* os) { *os << e.file << ": " << e.pattern; }

std::vector<Entry> corpus() {
  std::vector<Entry> out;
  std::ifstream in(RAILCAR_BAD_INPUTS_DIR "/expect.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t colon = line.find(": ");
    if (colon == std::string::npos) continue;
    out.push_back({line.substr(0, colon), line.substr(colon + 2)});
  }
  return out;
}

/// The copy of the corpus all tests read, made once per process, removed at exit.
struct CorpusCopy {
  fs::path dir = fs::temp_directory_path() / ("railcar_bad_inputs_" + std::to_string(::getpid()));
  CorpusCopy() {
    fs::remove_all(dir);
    fs::copy(RAILCAR_BAD_INPUTS_DIR, dir, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    const fs::path unreadable = dir / "unreadable.inc.toml";
    fs::copy_file(dir / "small_truck.inc.toml", unreadable);
    fs::permissions(unreadable, fs::perms::none);
    // A named pipe where a truck file should be: reading it would block (git cannot store one either).
    if (::mkfifo((dir / "pipe.inc.toml").c_str(), 0644) != 0) ADD_FAILURE() << "mkfifo failed";
    // And where a measured track should be (measured_csv_fifo.toml).
    if (::mkfifo((dir / "fifo_track.csv").c_str(), 0644) != 0) ADD_FAILURE() << "mkfifo failed";
  }
  ~CorpusCopy() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const fs::path& corpus_copy() {
  static const CorpusCopy copy;
  return copy.dir;
}

/// True if some line of `text` is `<file>:<line>:<col>: error: <message>` with the message matching `pattern`.
bool has_error_line(const std::string& text, const std::string& pattern) {
  const std::regex line_re("^[^:\\n]+:[0-9]+:[0-9]+: error: (.*)$");
  const std::regex want(pattern);
  std::istringstream in(text);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_match(line, m, line_re) && std::regex_search(m[1].str(), want)) return true;
  return false;
}

/// Root reads a chmod-000 file: as root, that entry is loaded in a child that
/// has become user nobody, and the executable is run as nobody (setpriv, util-linux).
bool unreadable_entry(const Entry& e) { return e.file == "truck_unreadable.toml"; }
bool skip_for_root(const Entry& e) { return unreadable_entry(e) && ::geteuid() == 0; }
bool have_setpriv() { return run_child({"setpriv", "--version"}, {}, "/dev/null", "/dev/null") == 0; }

class LoadAssembly : public ::testing::TestWithParam<Entry> {};

/// Root: load the unreadable entry in a child process that has become user
/// nobody (root reads a chmod-000 file); its exit status says whether the message matched.
bool matches_as_nobody(const Entry& e) {
  const fs::path file = corpus_copy() / e.file;
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
    const LoadResult r = load_assembly(file);
    ::_exit(has_error_line(r.diagnostics.text(), e.pattern) ? 0 : 1);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST_P(LoadAssembly, FailsWithItsMessage) {
  const Entry& e = GetParam();
  if (skip_for_root(e)) {
    EXPECT_TRUE(matches_as_nobody(e)) << e.file << ": loaded as user nobody, no line matching '" << e.pattern << "'";
    return;
  }
  const LoadResult r = load_assembly(corpus_copy() / e.file);
  std::string text = r.diagnostics.text();
  if (r.ok()) {  // the problems found when assembling (references, support, the rail input)
    Diagnostics diag;
    const auto model = assemble(r.spec, diag);
    if (model) check_generator_rail(r.spec, *model, diag);  // the rail check the command runs
    EXPECT_FALSE(diag.ok()) << e.file << " assembled";
    text = diag.text();
  }
  EXPECT_TRUE(has_error_line(text, e.pattern)) << e.file << ": no error line matching '" << e.pattern << "' in\n"
                                               << text;
}

std::string name_of(const ::testing::TestParamInfo<Entry>& info) {
  std::string n = info.param.file.substr(0, info.param.file.find('.'));
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Corpus, LoadAssembly, ::testing::ValuesIn(corpus()), name_of);

struct Outcome {
  int status = -1;
  std::string err;
};

/// `railcar run FILE --out OUT_DIR` (an argument vector, no shell), after the
/// words of `as` (a command that runs it as another user), stdout discarded.
Outcome run_railcar(const fs::path& file, const fs::path& out_dir, const std::vector<std::string>& as = {}) {
  const fs::path err = out_dir.string() + ".stderr";
  std::vector<std::string> argv = as;
  argv.insert(argv.end(), {RAILCAR_EXE, "run", file.string(), "--out", out_dir.string(), "--kernel", "generic"});
  Outcome o;
  o.status = run_child(argv, {}, "/dev/null", err);  // 128 + N for signal N
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  o.err = s.str();
  fs::remove(err);
  return o;
}

class RailcarRun : public ::testing::TestWithParam<Entry> {};

TEST_P(RailcarRun, ExitsWith2PrintsTheErrorAndWritesNothing) {
  const Entry& e = GetParam();
  std::vector<std::string> as;
  if (skip_for_root(e)) {
    if (!have_setpriv()) GTEST_SKIP() << "running as root without setpriv: a chmod-000 file stays readable";
    as = {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"};
  }
  const fs::path out = corpus_copy() / ("out_" + name_of({e, 0}));
  const Outcome o = run_railcar(corpus_copy() / e.file, out, as);
  EXPECT_EQ(o.status, 2) << e.file << "\n" << o.err;
  EXPECT_TRUE(has_error_line(o.err, e.pattern)) << e.file << ": no error line matching '" << e.pattern << "' in\n"
                                                << o.err;
  EXPECT_FALSE(fs::exists(out)) << e.file << ": created " << out;
}

INSTANTIATE_TEST_SUITE_P(Corpus, RailcarRun, ::testing::ValuesIn(corpus()), name_of);

// The corpus is what it claims: at least 40 entries, and the harness accepts a
// good file (a variant of the entries without their fault), so that the
// failures above are the faults and not the harness.
TEST(BadInputCorpus, HasFortyEntriesAndTheControlRuns) {
  EXPECT_GE(corpus().size(), 40u);
  const fs::path out = corpus_copy() / "out_control";
  const Outcome o = run_railcar(corpus_copy() / "control.good.toml", out);
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(fs::exists(out / "ymax.csv"));
  EXPECT_TRUE(load_assembly(corpus_copy() / "control.good.toml").ok());
}

}  // namespace
}  // namespace railcar
