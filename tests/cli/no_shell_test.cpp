// No railcar command ever runs a shell (docs/robustness.md; issue #12: plot
// ran gnuplot through std::system). Two checks that each fail on the old code:
// the executable and the plugins import none of the libc calls that start a
// shell (nm -D), and every command, run with a PATH whose sh/bash/dash record
// being started and whose gnuplot records its arguments, starts no shell and
// gives gnuplot argument vectors only.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include "command.hpp"
#include "core/util/child_process.hpp"

namespace railcar::cli_test {
namespace {

using railcar::run_child;

TEST(CliNoShell, NoBinaryImportsACallThatStartsAShell) {
  const fs::path d = scratch("no_shell_nm");
  std::vector<fs::path> binaries = {RAILCAR_EXE};
  for (const auto& e : fs::directory_iterator(RAILCAR_PLUGIN_BUILD_DIR))
    if (e.path().extension() == ".so") binaries.push_back(e.path());
  ASSERT_GT(binaries.size(), 1u);
  for (const auto& b : binaries) {
    ASSERT_EQ(run_child({"nm", "-D", "--undefined-only", b.string()}, {}, d / "nm.txt", "/dev/null"), 0) << b;
    const std::string symbols = slurp(d / "nm.txt");
    ASSERT_NE(symbols.find("GLIBC"), std::string::npos) << b << ": nm listed nothing";
    for (const auto& l : lines(symbols)) {
      const std::string sym = l.substr(l.find_last_of(' ') + 1);
      const std::string base = sym.substr(0, sym.find('@'));
      for (const char* shell_call : {"system", "popen", "execl", "execlp", "execle", "wordexp"})
        EXPECT_NE(base, shell_call) << b << " imports " << sym;
    }
  }
}

void write_script(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  fs::permissions(p, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
}

TEST(CliNoShell, NoCommandStartsAShellAndGnuplotGetsArgumentVectors) {
  const fs::path d = scratch("no_shell_path");
  const fs::path bin = d / "bin", log = d / "calls.log";
  fs::create_directories(bin);
  // A recording stand-in for each shell (started through PATH, as system() and
  // popen() would be if they used it) and for gnuplot.
  for (const char* sh : {"sh", "bash", "dash"})
    write_script(bin / sh, "#!/bin/sh\necho \"SHELL " + std::string(sh) + " $*\" >> '" + log.string() + "'\nexit 1\n");
  write_script(bin / "gnuplot", "#!/bin/sh\nfor a in \"$@\"; do printf '[%s]' \"$a\" >> '" + log.string() +
                                    "'; done\necho >> '" + log.string() + "'\nexec /usr/bin/gnuplot \"$@\"\n");
  const std::string path = bin.string() + ":/usr/local/bin:/usr/bin:/bin";
  const std::string run = (d / "run").string(), sweep = (d / "sweep").string();
  // The compiled kernel in a fresh cache: its compiler is started too.
  Launch l;
  l.path = path;
  l.env.push_back("RAILCAR_CACHE_DIR=" + (d / "cache").string());
  const std::vector<std::vector<std::string>> commands = {
      {"run", kCar, "--duration", "0.05", "--quiet", "--out", run},
      // --settle-time 0: a 0.05 s run has no metrics past the default 0.5 s, and nothing to plot.
      {"sweep", kCar, "--speeds", "6,7", "--duration", "0.05", "--settle-time", "0", "--kernel", "generic", "--quiet",
       "--out", sweep},
      {"describe", kCar},
      {"equilibrium", kCar},
      {"modes", kCar},
      {"frequency-response", kCar, "--points", "3"},
      {"plot", run, "--channels", "carbody.roll"},
      {"plot", sweep, "--channels", "metrics.roll_p2p_*"},
  };
  for (const auto& c : commands) {
    const Result r = railcar_with(c, d, l);
    EXPECT_EQ(r.status, 0) << c[0] << ": " << r.err;
  }
  const std::string calls = slurp(log);
  EXPECT_EQ(calls.find("SHELL"), std::string::npos) << calls;
  if (fs::exists("/usr/bin/gnuplot")) {
    // Exactly these argument vectors: the version probe, the terminal probe, one script per plot.
    EXPECT_NE(calls.find("[--version]\n"), std::string::npos) << calls;
    EXPECT_NE(calls.find("[-e][set terminal pngcairo]\n"), std::string::npos) << calls;
    EXPECT_NE(calls.find("[plot.gp]\n"), std::string::npos) << calls;
    for (const auto& line : lines(calls))
      EXPECT_TRUE(line == "[--version]" || line == "[-e][set terminal pngcairo]" || line == "[plot.gp]") << line;
  }
}

}  // namespace
}  // namespace railcar::cli_test
