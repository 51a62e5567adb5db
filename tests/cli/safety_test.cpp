// Issue #12's command-line items end to end (docs/cli.md, docs/robustness.md):
// --out never destroys what railcar did not write (the .railcar-output marker,
// --force), stale staging folders, a full disk, stdout write errors, every
// numeric option held to its bounds, and plot's inputs, codes and injection.
#include <gtest/gtest.h>

#include <thread>

#include "command.hpp"

namespace railcar::cli_test {
namespace {

const std::string kMarkerText = "railcar output folder: railcar may replace it (docs/cli.md)\n";

std::vector<std::string> short_run(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {"run", kCar, "--duration", "0.05", "--kernel", "generic", "--quiet", "--out", out.string()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CliOut, AFolderThatIsNotARailcarOutputIsRefusedUnlessForce) {
  const fs::path d = scratch("out_refused");
  // The case: the user's project folder named as --out.
  fs::create_directories(d / "proj");
  fs::copy_file(kCar, d / "proj/car.toml");
  std::ofstream(d / "proj/notes.txt") << "my notes";
  for (const std::string cmd : {"run", "sweep"}) {
    std::vector<std::string> a = cmd == "run" ? short_run(d / "proj")
                                              : std::vector<std::string>{"sweep", kCar, "--speeds", "6,7", "--duration",
                                                                         "0.05", "--kernel", "generic", "--quiet",
                                                                         "--out", (d / "proj").string()};
    const Result r = railcar(a, d);
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "is not a railcar output")) << r.err;
    EXPECT_TRUE(contains(r.err, "--force")) << r.err;
    EXPECT_EQ(slurp(d / "proj/notes.txt"), "my notes") << cmd;
    EXPECT_TRUE(fs::exists(d / "proj/car.toml")) << cmd;
  }
  // The car file inside the folder it would replace: refused before anything is computed.
  EXPECT_EQ(railcar({"run", (d / "proj/car.toml").string(), "--duration", "0.05", "--kernel", "generic", "--quiet",
                     "--out", (d / "proj").string()},
                    d)
                .status,
            2);
  EXPECT_EQ(slurp(d / "proj/notes.txt"), "my notes");
  // A file named as --out is never replaced, --force or not.
  std::ofstream(d / "file.txt") << "a file";
  EXPECT_EQ(railcar(short_run(d / "file.txt", {"--force"}), d).status, 2);
  EXPECT_EQ(slurp(d / "file.txt"), "a file");
  // --force: the user asked for it.
  const Result forced = railcar(short_run(d / "proj", {"--force"}), d);
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_FALSE(fs::exists(d / "proj/notes.txt"));
  EXPECT_TRUE(fs::exists(d / "proj/summary.json"));
}

TEST(CliOut, EveryOutputHoldsTheMarkerAndIsReplacedAgain) {
  const fs::path d = scratch("out_marker");
  fs::create_directories(d / "empty");  // an empty folder has nothing to lose
  ASSERT_EQ(railcar(short_run(d / "empty"), d).status, 0);
  ASSERT_EQ(railcar(short_run(d / "out"), d).status, 0);
  EXPECT_EQ(slurp(d / "out/.railcar-output"), kMarkerText);
  std::ofstream(d / "out/extra.txt") << "added later";  // still railcar's folder: replaced whole
  const Result again = railcar(short_run(d / "out"), d);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_FALSE(fs::exists(d / "out/extra.txt"));
  const Result sweep = railcar({"sweep", kCar, "--speeds", "6,7", "--duration", "0.05", "--kernel", "generic", "--quiet",
                                "--case-outputs", "--out", (d / "sweep").string()},
                               d);
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  EXPECT_EQ(slurp(d / "sweep/.railcar-output"), kMarkerText);
  // A marker with other content is not railcar's.
  std::ofstream(d / "out/.railcar-output", std::ios::trunc) << "something else\n";
  EXPECT_EQ(railcar(short_run(d / "out"), d).status, 2);
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_FALSE(contains(e.path().filename().string(), ".tmp-") || contains(e.path().filename().string(), ".old-"))
        << e.path();
}

TEST(CliOut, StaleStagingFoldersOfDeadProcessesAreCleanedAndReported) {
  const fs::path d = scratch("out_stale");
  ASSERT_EQ(railcar(short_run(d / "out"), d).status, 0);
  const std::string dead1 = std::to_string(dead_pid()), dead2 = std::to_string(dead_pid()),
                    dead3 = std::to_string(dead_pid());
  auto folder = [&](const std::string& name, bool marker) {
    fs::create_directories(d / name);
    std::ofstream(d / name / "history.csv") << "t\n";
    if (marker) std::ofstream(d / name / ".railcar-output") << kMarkerText;
  };
  folder("out.tmp-" + dead1, true);
  folder("out.old-" + dead2, true);
  folder("out.tmp-" + dead3, false);                             // no marker: not provably railcar's
  folder("out.tmp-" + std::to_string(getpid()), true);           // a live process's (this test's)
  folder("other.tmp-" + dead1, true);                            // another output's
  const Result r = railcar(short_run(d / "out"), d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "removed stale staging folder '" + (d / ("out.tmp-" + dead1)).string() + "'")) << r.err;
  EXPECT_TRUE(contains(r.err, "removed stale '" + (d / ("out.old-" + dead2)).string() + "'")) << r.err;
  EXPECT_FALSE(fs::exists(d / ("out.tmp-" + dead1)));
  EXPECT_FALSE(fs::exists(d / ("out.old-" + dead2)));
  EXPECT_TRUE(fs::exists(d / ("out.tmp-" + dead3)));
  EXPECT_TRUE(contains(r.err, "left '" + (d / ("out.tmp-" + dead3)).string() + "' alone")) << r.err;
  EXPECT_TRUE(fs::exists(d / ("out.tmp-" + std::to_string(getpid()))));
  EXPECT_TRUE(fs::exists(d / ("other.tmp-" + dead1)));
  // A process that died between its two renames: DIR missing, its previous output in DIR.old-PID, put back.
  fs::rename(d / "out", d / ("out.old-" + dead3));
  const Result restore = railcar(short_run(d / "out"), d);
  EXPECT_EQ(restore.status, 0) << restore.err;
  EXPECT_TRUE(contains(restore.err, "restored '" + (d / "out").string() + "' from '" +
                                        (d / ("out.old-" + dead3)).string() + "'"))
      << restore.err;
  EXPECT_TRUE(fs::exists(d / "out/summary.json"));
  EXPECT_FALSE(fs::exists(d / ("out.old-" + dead3)));
}

TEST(CliOut, ASwapThatCannotFinishIsExitTwoNamingWhatIsLeft) {
  // A folder of the user's appears at DIR between the two renames (held open by
  // the test seam): the new output cannot take its place, nor the old one go back.
  const fs::path d = scratch("out_swap_fails");
  ASSERT_EQ(railcar(short_run(d / "out"), d).status, 0);
  const std::string before = slurp(d / "out/summary.json");
  Launch l;
  l.out = d / "run.out";
  l.err = d / "run.err";
  l.env.push_back("RAILCAR_TEST_SWAP_PAUSE_MS=400");
  const pid_t pid = spawn(short_run(d / "out"), l);
  const fs::path old = d / ("out.old-" + std::to_string(pid)), staged = d / ("out.tmp-" + std::to_string(pid));
  for (int i = 0; i < 400 && !fs::exists(old); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_TRUE(fs::exists(old));
  fs::create_directories(d / "out");
  std::ofstream(d / "out/user.txt") << "user";
  EXPECT_EQ(wait_status(pid), 2);
  const std::string err = slurp(l.err);
  EXPECT_FALSE(contains(err, "internal error")) << err;
  EXPECT_TRUE(contains(err, "cannot create output directory '" + (d / "out").string() + "'")) << err;
  EXPECT_TRUE(contains(err, "the previous output could not be put back and is in '" + old.string() + "'")) << err;
  EXPECT_TRUE(contains(err, "the new output is left in '" + staged.string() + "'")) << err;
  EXPECT_EQ(slurp(old / "summary.json"), before);
  EXPECT_TRUE(fs::exists(staged / "summary.json"));
  EXPECT_EQ(slurp(d / "out/user.txt"), "user");
}

TEST(CliOut, AFullDiskIsBadOutputAndKeepsThePreviousOutput) {
  const fs::path d = scratch("out_full_disk");
  ASSERT_EQ(railcar(short_run(d / "out"), d).status, 0);
  const std::string before = slurp(d / "out/summary.json");
  Launch l;
  l.file_size_limit = 4096;  // history.csv of 0.3 s is ~100 kB
  const Result r = railcar_with({"run", kCar, "--duration", "0.3", "--kernel", "generic", "--quiet", "--out",
                                 (d / "out").string()},
                                d, l);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "cannot write")) << r.err;
  EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
  EXPECT_EQ(slurp(d / "out/summary.json"), before);
  for (const auto& e : fs::directory_iterator(d)) EXPECT_FALSE(contains(e.path().string(), ".tmp-")) << e.path();
}

TEST(CliOut, StdoutWriteErrorsAreReported) {
  const fs::path d = scratch("stdout_full");
  Launch l;
  l.out_fd = open("/dev/full", O_WRONLY);
  l.err = d / "stderr.txt";
  ASSERT_GE(l.out_fd, 0);
  const int status = wait_status(spawn({"describe", kCar, "--no-equilibrium"}, l));
  close(l.out_fd);
  EXPECT_EQ(status, 2);
  EXPECT_TRUE(contains(slurp(d / "stderr.txt"), "cannot write to standard output")) << slurp(d / "stderr.txt");
}

TEST(CliOut, StdoutIsLineBufferedIntoAPipe) {
  // plot lists each PNG as it is written: the first line must arrive while
  // gnuplot still has three plots to draw (block buffering held it to the end).
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path d = scratch("stdout_lines");
  ASSERT_EQ(railcar(short_run(d / "run"), d).status, 0);
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  Launch l;
  l.out_fd = fds[1];
  l.err = d / "plot.err";
  const pid_t pid = spawn({"plot", (d / "run").string()}, l);
  close(fds[1]);
  std::string first;
  for (char ch; read(fds[0], &ch, 1) == 1 && ch != '\n';) first += ch;
  int raw = 0;
  const bool running = waitpid(pid, &raw, WNOHANG) == 0;
  EXPECT_TRUE(running) << "the first line came only at exit: " << first;
  EXPECT_TRUE(contains(first, "history-carbody.roll.png")) << first;
  char rest[4096];
  while (read(fds[0], rest, sizeof rest) > 0) {
  }
  close(fds[0]);
  if (running) {
    EXPECT_EQ(wait_status(pid), 0) << slurp(d / "plot.err");
  }
}

void expect_refused(const std::vector<std::string>& args, const std::string& message) {
  const fs::path d = scratch("bounds");
  const Result r = railcar(args, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, message)) << "stderr: " << r.err;
  EXPECT_FALSE(contains(r.err, "Could not convert")) << r.err;
}

TEST(CliBounds, CommandLineValuesAreHeldToTheFileBounds) {
  const std::vector<std::string> run = {"run", kCar, "--kernel", "generic", "--quiet"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = run;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  // The same bounds as --set solver.speed=1e6 (components/schema/solver_schema.cpp).
  expect_refused(with({"--speed", "1e6"}), "--speed: expected a number in [1e-06, 200] m/s (the bounds of [solver] speed), got '1e6'");
  expect_refused(with({"--dt", "1e-12"}), "--dt: expected a number in [1e-09, 1] s (the bounds of [solver] step)");
  expect_refused(with({"--duration", "1e12"}), "--duration: expected a number in [1e-09, 86400] s");
  expect_refused(with({"--dt", "0"}), "--dt: expected a number in [1e-09, 1] s");
  expect_refused(with({"--duration", "nan"}), "got 'nan'");
  expect_refused(with({"--settle-time", "nan"}), "--settle-time: expected a number in [0, 86400] s");
  expect_refused(with({"--settle-time", "-1"}), "--settle-time: expected a number in [0, 86400] s");
  expect_refused(with({"--every", "99999999999"}), "--every: expected a whole number in [1, 2147483647], got '99999999999'");
  // Within every bound but 1e9 steps: refused unless --allow-long.
  expect_refused(with({"--dt", "1e-6", "--duration", "1000", "--allow-unstable-step"}),
                 "is 1e+09 steps, more than the limit of 1e+08");
  expect_refused({"sweep", kCar, "--speeds", "5,1e6", "--quiet"}, "--speeds: expected numbers in [1e-06, 200] m/s");
  expect_refused({"sweep", kCar, "--speeds", "5,6", "--jobs", "99999999999", "--quiet"},
                 "--jobs: expected a whole number in [1, 1024]");
  expect_refused({"frequency-response", kCar, "--to", "1e300"}, "--to: expected a number in [0.001, 1000] Hz");
  expect_refused({"frequency-response", kCar, "--from", "nan"}, "--from: expected a number in [0.001, 1000] Hz");
  expect_refused({"frequency-response", kCar, "--points", "99999999999"}, "--points: expected a whole number in [2, 100000]");
}

TEST(CliBounds, ProgressShowsSimulatedTime) {
  const fs::path d = scratch("progress_time");
  const Result r = railcar({"run", kCar, "--duration", "0.1", "--kernel", "generic"}, d);
  ASSERT_EQ(r.status, 0) << r.err;
  // The lines come at the 10 % steps the 256-step polling reaches: 0.0512 s is 512 steps.
  EXPECT_TRUE(contains(r.err, "railcar run:  50% done (t = 0.0512 of 0.1 s), ")) << r.err;
  EXPECT_TRUE(contains(r.err, "railcar run: 100% done (t = 0.1 of 0.1 s), ")) << r.err;
}

TEST(CliPlot, EmptyHistoryAndUnmatchedPatternsAreBadInputWithNoPng) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path d = scratch("plot_bad");
  ASSERT_EQ(railcar(short_run(d / "run"), d).status, 0);
  const Result none = railcar({"plot", (d / "run").string(), "--channels", "zzz*"}, d);
  EXPECT_EQ(none.status, 2) << none.err;
  EXPECT_TRUE(contains(none.err, "--channels: 'zzz*' matches no column of history.csv")) << none.err;
  const std::string header = lines(slurp(d / "run/history.csv"))[0] + "\n";
  std::ofstream(d / "run/history.csv", std::ios::trunc) << header;
  const Result empty = railcar({"plot", (d / "run").string()}, d);
  EXPECT_EQ(empty.status, 2) << empty.err;
  EXPECT_TRUE(contains(empty.err, "history.csv of 'run' has no data rows")) << empty.err;
  for (const auto& e : fs::directory_iterator(d / "run")) EXPECT_NE(e.path().extension(), ".png") << e.path();
}

TEST(CliPlot, FolderNamesNeverRunCommands) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path d = scratch("plot_injection");
  const fs::path run = d / "dir$(touch INJECTED1)`touch INJECTED2`'\"quote";
  ASSERT_EQ(railcar(short_run(run, {"--channels", "carbody.roll"}), d).status, 0);
  const Result p = railcar({"plot", run.string()}, d);
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_TRUE(fs::exists(run / "history-carbody.roll.png")) << p.out << p.err;
  for (const auto& e : fs::recursive_directory_iterator(d))
    EXPECT_FALSE(contains(e.path().filename().string(), "INJECTED") && e.path().parent_path() != d) << e.path();
  for (const fs::path& where : {d, fs::current_path(), run})
    for (const char* f : {"INJECTED1", "INJECTED2"}) EXPECT_FALSE(fs::exists(where / f)) << where / f;
}

TEST(CliPlot, OnlyIntoARailcarOutputUnlessForce) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path d = scratch("plot_marker");
  ASSERT_EQ(railcar(short_run(d / "run"), d).status, 0);
  fs::remove(d / "run/.railcar-output");
  const Result refused = railcar({"plot", (d / "run").string()}, d);
  EXPECT_EQ(refused.status, 2);
  EXPECT_TRUE(contains(refused.err, "is not a railcar output")) << refused.err;
  const Result forced = railcar({"plot", (d / "run").string(), "--force"}, d);
  EXPECT_EQ(forced.status, 0) << forced.err;
}

TEST(CliPlot, AFullDiskListsNoTruncatedPng) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path d = scratch("plot_full_disk");
  ASSERT_EQ(railcar({"run", kCar, "--duration", "0.3", "--kernel", "generic", "--quiet", "--out", (d / "run").string()}, d)
                .status,
            0);
  Launch l;
  l.file_size_limit = 6000;  // a 1000x600 PNG is ~20-40 kB; the data file of 0.3 s fits
  const Result r = railcar_with({"plot", (d / "run").string()}, d, l);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_EQ(r.out, "") << r.out;
  for (const auto& e : fs::directory_iterator(d / "run")) {
    EXPECT_NE(e.path().extension(), ".png") << e.path();
    EXPECT_FALSE(contains(e.path().filename().string(), ".plot-tmp-")) << e.path();
  }
}

/// The listing car with tests/cli/cli_faults_plugin.cpp loaded and `extra` TOML appended.
fs::path faulty_car(const fs::path& d, const std::string& extra) {
  const fs::path f = d / "faulty.toml";
  std::ofstream(f) << "extends = \"" << kCar << "\"\n[plugins]\nload = [\"" << RAILCAR_FAULTS_PLUGIN << "\"]\n" << extra;
  return f;
}

std::string law_connector(const std::string& type, const std::string& rate) {
  return "[[connector]]\nname = \"exploder\"\ntype = \"" + type +
         "\"\na = \"carbody\"\nb = \"bolster_lead\"\npoint = [5.945, 0.0, 0.72]\ndirection = \"vertical\"\nrate = " + rate + "\n";
}

TEST(CliPluginFaults, AThrowingLawFailsTheRunWithThreeNamingTheConnectorAndPlugin) {
  const fs::path d = scratch("fault_throwing_law");
  const fs::path car = faulty_car(d, law_connector("throwing_law", "1e-3"));
  for (const std::string kernel : {"generic", "compiled"}) {
    const Result r = railcar({"run", car.string(), "--duration", "0.05", "--kernel", kernel, "--quiet", "--out",
                              (d / "out").string()},
                             d);
    EXPECT_EQ(r.status, 3) << kernel << ": " << r.err;
    EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
    const std::string summary = slurp(d / "out/summary.json");
    EXPECT_TRUE(contains(summary, "connector 'exploder' (connector law 'throwing_law' (plugin 'cli_faults' 0.1,")) << summary;
    EXPECT_TRUE(contains(summary, "law exploded on purpose")) << summary;
  }
  // Thrown already by the load-time probe of the stable step (at 1e-6 m/s): bad input, named.
  const Result early = railcar({"run", faulty_car(d, law_connector("throwing_law", "1e-7")).string(), "--duration",
                                "0.05", "--kernel", "generic", "--quiet"},
                               d);
  EXPECT_EQ(early.status, 2) << early.err;
  EXPECT_TRUE(contains(early.err, "the stable-step estimate (before the run): connector 'exploder' (connector law "
                                  "'throwing_law'"))
      << early.err;
}

TEST(CliPluginFaults, NanForcesAndImpossibleRailsAreBlamedOnTheirInput) {
  const fs::path d = scratch("fault_inputs");
  const Result law = railcar({"run", faulty_car(d, law_connector("nan_law", "1e-3")).string(), "--duration", "0.05",
                              "--kernel", "generic", "--quiet"},
                             d);
  EXPECT_EQ(law.status, 3);
  EXPECT_TRUE(contains(law.out, "cause: connector 'exploder' (connector law 'nan_law' (plugin 'cli_faults'")) << law.out;
  EXPECT_TRUE(contains(law.out, "returned the force nan N")) << law.out;
  EXPECT_FALSE(contains(law.out, "missing support")) << law.out;
  const fs::path car = faulty_car(d, "");
  for (const auto& [height, text] : std::vector<std::pair<std::string, std::string>>{
           {"1e6", "cause: the rail input 'rail.1.right' is 1e+06 m (beyond 1 m)"},
           {"-1", "cause: the rail input 'rail.1.right' is nan m (not a number)"}}) {
    const Result r = railcar({"run", car.string(), "--track", "bad_rail", "--track-param", "from=1", "--track-param",
                              "height=" + height, "--duration", "0.5", "--kernel", "generic", "--quiet"},
                             d);
    EXPECT_EQ(r.status, 3) << height;
    EXPECT_TRUE(contains(r.out, text)) << r.out;
    EXPECT_FALSE(contains(r.out, "missing support")) << r.out;
  }
  // A profile whose at() throws mid-run: the run failed (3, docs/cli.md), naming the generator and its plugin.
  const Result thrown = railcar({"run", car.string(), "--track", "bad_rail", "--track-param", "from=1", "--track-param",
                                 "throws=1", "--duration", "0.5", "--kernel", "generic", "--quiet"},
                                d);
  EXPECT_EQ(thrown.status, 3);
  EXPECT_TRUE(contains(thrown.out, "track generator 'bad_rail' (plugin 'cli_faults' 0.1,")) << thrown.out;
  EXPECT_TRUE(contains(thrown.out, "rail profile exploded on purpose")) << thrown.out;
}

TEST(CliAssemblies, ListingCarCcsbRuns) {
  // Regression for the segfault in issue #12 (fixed by the one-law rewrite on main, not on this branch).
  const fs::path d = scratch("ccsb");
  const Result r = railcar({"run", RAILCAR_ASSEMBLIES_DIR "/listing_car_ccsb.toml", "--duration", "0.05", "--kernel",
                            "generic", "--quiet"},
                           d);
  EXPECT_EQ(r.status, 0) << r.err;
}

}  // namespace
}  // namespace railcar::cli_test
