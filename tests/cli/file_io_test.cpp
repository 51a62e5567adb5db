// Issue 23's file-system items end to end (docs/robustness.md): every file
// railcar reads goes through one bounded reader (core/util/file_text.hpp), so a
// FIFO or a link to /dev/zero is exit 2 with a message naming it, at once, in
// every command (never a hang, never std::bad_alloc); no writer follows a link
// planted where it writes; `--out` names that cannot be swapped whole are
// refused before anything is computed; a file size limit is a write error,
// not a death that leaves the staging folder behind. Every child runs under a
// SIGALRM timeout: a hang fails the test instead of blocking the suite.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "command.hpp"

namespace railcar::cli_test {
namespace {

constexpr unsigned kTimeout_s = 30;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Result bounded(const std::vector<std::string>& args, const fs::path& dir, Launch l = {}) {
  l.timeout_s = kTimeout_s;
  return railcar_with(args, dir, l);
}

/// A short run with history rows enough for psd.
std::vector<std::string> short_run(const fs::path& out) {
  return {"run", kCar, "--duration", "0.05", "--kernel", "generic", "--every", "10", "--quiet", "--out", out.string()};
}

/// A FIFO, or a symbolic link to /dev/zero, at `p`.
void plant(const fs::path& p, bool fifo) {
  fs::remove_all(p);
  if (fifo) ASSERT_EQ(mkfifo(p.c_str(), 0644), 0) << p;
  else fs::create_symlink("/dev/zero", p);
}

std::string reason(bool fifo) {
  return fifo ? "not a regular file (it is a FIFO, a named pipe)" : "not a regular file (it is a character device)";
}

void expect_refused(const Result& r, const std::string& file, const std::string& why) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, file)) << r.err;
  EXPECT_TRUE(contains(r.err, why)) << r.err;
  for (const char* raw : {"internal error", "basic_filebuf", "bad_alloc", "no such file"})
    EXPECT_FALSE(contains(r.err, raw)) << r.err;
}

/// Names under `dir` (not recursive) that look like staging debris.
std::vector<std::string> debris(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (contains(name, ".tmp-") || contains(name, ".old-") || contains(name, ".part")) found.push_back(name);
  }
  return found;
}

TEST(CliFileReads, EveryCommandRefusesAFifoAndDevZeroAtOnce) {
  const fs::path d = scratch("reads_fifo_zero");
  const fs::path src = d / "src";
  ASSERT_EQ(bounded(short_run(src), d).status, 0);
  for (const bool fifo : {true, false}) {
    SCOPED_TRACE(fifo ? "a FIFO" : "a link to /dev/zero");
    // The assembly itself: run, sweep, describe, modes.
    const fs::path car = d / "car.toml";
    plant(car, fifo);
    const std::vector<std::vector<std::string>> on_car = {
        {"run", car.string(), "--quiet"},
        {"sweep", car.string(), "--speeds", "6", "--quiet"},
        {"describe", car.string()},
        {"modes", car.string()}};
    for (const auto& args : on_car) expect_refused(bounded(args, d), car.string(), reason(fifo));

    // [plugins] load naming one.
    const fs::path lib = d / "lib.so";
    plant(lib, fifo);
    const fs::path with_plugin = d / "with_plugin.toml";
    std::ofstream(with_plugin) << "extends = \"" RAILCAR_ASSEMBLIES_DIR "/listing_car.toml\"\n[plugins]\nload = [\""
                               << lib.string() << "\"]\n";
    expect_refused(bounded({"run", with_plugin.string(), "--quiet"}, d), lib.string(), reason(fifo));

    // rerun: summary.json itself, and a file of reproduce.files.
    const fs::path rec = d / "rec";
    fs::remove_all(rec);
    fs::create_directories(rec);
    plant(rec / "summary.json", fifo);
    expect_refused(bounded({"rerun", rec.string(), "--out", (d / "again").string()}, d), (rec / "summary.json").string(),
                   reason(fifo));
    const fs::path listed = d / "listed.toml";
    plant(listed, fifo);
    Json j = json_file(src / "summary.json");
    j["reproduce"]["files"].push_back(Json{{"path", listed.string()}, {"fnv1a64", "0000000000000000"}});
    fs::remove(rec / "summary.json");
    std::ofstream(rec / "summary.json") << j.dump(1);
    expect_refused(bounded({"rerun", rec.string(), "--out", (d / "again").string()}, d), listed.string(), reason(fifo));
    EXPECT_FALSE(fs::exists(d / "again"));

    // psd and plot on a history.csv, plot on a sweep.csv.
    const fs::path hist = d / "hist";
    fs::remove_all(hist);
    fs::create_directories(hist);
    plant(hist / "history.csv", fifo);
    expect_refused(bounded({"psd", hist.string(), "--channel", "carbody.roll"}, d), (hist / "history.csv").string(),
                   reason(fifo));
    expect_refused(bounded({"plot", hist.string(), "--force"}, d), (hist / "history.csv").string(), reason(fifo));
    const fs::path sweep = d / "sweep";
    fs::remove_all(sweep);
    fs::create_directories(sweep);
    plant(sweep / "sweep.csv", fifo);
    expect_refused(bounded({"plot", sweep.string(), "--force"}, d), (sweep / "sweep.csv").string(), reason(fifo));
  }
}

/// Runs `args` with links planted (by `plant_links`, given railcar's pid) before it starts.
Result with_planted(const std::vector<std::string>& args, const fs::path& d, std::function<void(pid_t)> plant_links) {
  Launch l;
  l.while_stopped = std::move(plant_links);
  return bounded(args, d, l);
}

TEST(CliFileWrites, NoWriterFollowsAPlantedLink) {
  const fs::path d = scratch("writes_planted_links");
  const fs::path victim = d / "victim.txt", victim_dir = d / "victim";
  std::ofstream(victim) << "mine\n";
  fs::create_directories(victim_dir);
  std::ofstream(victim_dir / "mine.txt") << "mine\n";
  auto untouched = [&] {
    EXPECT_EQ(slurp(victim), "mine\n");
    EXPECT_EQ(slurp(victim_dir / "mine.txt"), "mine\n");
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(victim_dir)) ++n;
    EXPECT_EQ(n, 1u);
  };
  const fs::path src = d / "src";
  ASSERT_EQ(bounded(short_run(src), d).status, 0);

  // psd: its temporary file and psd.csv itself as links to a file outside DIR.
  Result r = with_planted({"psd", src.string(), "--channel", "carbody.roll"}, d, [&](pid_t pid) {
    fs::create_symlink("../victim.txt", src / (".psd.csv.part-" + std::to_string(pid)));
    fs::create_symlink("../victim.txt", src / ".psd.csv.part");  // the name of earlier versions
  });
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "railcar writes only files it creates")) << r.err;
  untouched();
  for (const auto& e : fs::directory_iterator(src))
    if (fs::is_symlink(fs::symlink_status(e.path()))) fs::remove(e.path());
  fs::create_symlink("../victim.txt", src / "psd.csv");
  r = bounded({"psd", src.string(), "--channel", "carbody.roll"}, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "psd.csv exists and is not a regular file")) << r.err;
  untouched();
  fs::remove(src / "psd.csv");
  ASSERT_EQ(bounded({"psd", src.string(), "--channel", "carbody.roll"}, d).status, 0);  // the good case
  EXPECT_TRUE(debris(src).empty());

  // run, sweep (with case outputs) and rerun: their staging folder DIR.tmp-PID as a link to a folder.
  const std::vector<std::pair<std::string, std::vector<std::string>>> writers = {
      {"run", short_run(d / "out")},
      {"sweep", {"sweep", kCar, "--speeds", "6", "--duration", "0.05", "--kernel", "generic", "--quiet",
                 "--case-outputs", "--out", (d / "out").string()}},
      {"rerun", {"rerun", src.string(), "--quiet", "--out", (d / "out").string()}}};
  for (const auto& [name, args] : writers) {
    SCOPED_TRACE(name);
    fs::remove_all(d / "out");
    r = with_planted(args, d, [&](pid_t pid) {
      fs::create_symlink("victim", d / ("out.tmp-" + std::to_string(pid)));
    });
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "is not railcar's staging folder")) << r.err;
    untouched();
    for (const auto& e : fs::directory_iterator(d))
      if (fs::is_symlink(fs::symlink_status(e.path()))) fs::remove(e.path());
  }

  // plot: its work folder OUT/.plot-tmp-PID as a link to a folder (removed as a link, made anew).
  if (have_gnuplot()) {
    r = with_planted({"plot", src.string(), "--what", "history"}, d, [&](pid_t pid) {
      fs::create_symlink("../victim", src / (".plot-tmp-" + std::to_string(pid)));
    });
    EXPECT_EQ(r.status, 0) << r.err;
    untouched();
    EXPECT_TRUE(debris(src).empty());
  }
}

TEST(CliOutFolder, NamesThatCannotBeSwappedWholeAreRefusedBeforeRunning) {
  const fs::path d = scratch("out_unswappable");
  const fs::path cwd = d / "a" / "b";
  fs::create_directories(cwd);
  std::ofstream(cwd / "keep.txt") << "keep\n";
  Launch in_b;
  in_b.cwd = cwd.string();
  for (const std::string& out : std::vector<std::string>{".", "..", "./", "../", "/", "c/..", (cwd / ".").string()}) {
    SCOPED_TRACE(out);
    for (const std::string cmd : {"run", "sweep"}) {
      std::vector<std::string> args = {cmd, kCar, "--duration", "0.05", "--kernel", "generic", "--quiet",
                                       "--force", "--out", out};
      if (cmd == "sweep") args.insert(args.begin() + 2, {"--speeds", "6"});
      const Result r = bounded(args, d, in_b);
      EXPECT_EQ(r.status, 2) << r.err;
      EXPECT_TRUE(contains(r.err, "--out")) << r.err;
      EXPECT_TRUE(contains(r.err, "railcar writes its output as a folder of its own")) << r.err;
      EXPECT_FALSE(contains(r.out, "max carbody")) << r.out;  // nothing was computed
    }
  }
  EXPECT_EQ(slurp(cwd / "keep.txt"), "keep\n");
  for (const fs::path& dir : {d, d / "a", cwd, fs::path("/")})
    for (const std::string& name : debris(dir)) EXPECT_EQ(name.rfind(".tmp-", 0), std::string::npos) << dir / name;
  EXPECT_TRUE(debris(d / "a").empty());
  EXPECT_TRUE(debris(cwd).empty());

  // An empty --out: run, sweep (also with --case-outputs, a crash before) and rerun.
  ASSERT_EQ(bounded(short_run(d / "src"), d).status, 0);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"run", kCar, "--duration", "0.05", "--quiet", "--out", ""},
           {"sweep", kCar, "--speeds", "6", "--duration", "0.05", "--quiet", "--out", ""},
           {"sweep", kCar, "--speeds", "6", "--duration", "0.05", "--quiet", "--case-outputs", "--out", ""},
           {"rerun", (d / "src").string(), "--out", ""}}) {
    SCOPED_TRACE(args.front());
    const Result r = bounded(args, d);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--out")) << r.err;
    EXPECT_TRUE(contains(r.err, "expected a folder name, got an empty one")) << r.err;
  }
}

TEST(CliOutFolder, AFileSizeLimitIsAWriteErrorNotADeath) {
  const fs::path d = scratch("out_sigxfsz");
  ASSERT_EQ(bounded(short_run(d / "out"), d).status, 0);
  const std::string before = slurp(d / "out/summary.json");
  Launch l;
  l.file_size_limit = 4096;  // history.csv of 0.3 s is ~100 kB
  l.sigxfsz_default = true;  // as under `ulimit -f`: railcar itself must ignore SIGXFSZ
  for (const std::string cmd : {"run", "sweep"}) {
    SCOPED_TRACE(cmd);
    std::vector<std::string> args = {cmd, kCar, "--duration", "0.3", "--kernel", "generic", "--quiet", "--out",
                                     (d / "out").string()};
    if (cmd == "sweep") args.insert(args.end(), {"--speeds", "6,7", "--case-outputs"});
    const Result r = bounded(args, d, l);
    EXPECT_EQ(r.status, 2) << r.err;  // an output that cannot be written
    EXPECT_TRUE(contains(r.err, "cannot write")) << r.err;
    EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
    EXPECT_TRUE(debris(d).empty()) << debris(d).front();
  }
  EXPECT_EQ(slurp(d / "out/summary.json"), before);
}

TEST(CliPsd, AFolderForPsdCsvAndATimeThatDoesNotAdvanceAreBadInput) {
  const fs::path d = scratch("psd_bad_places");
  ASSERT_EQ(bounded(short_run(d / "src"), d).status, 0);
  fs::create_directories(d / "src/psd.csv");
  Result r = bounded({"psd", (d / "src").string(), "--channel", "carbody.roll"}, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "psd.csv exists and is not a regular file")) << r.err;
  EXPECT_TRUE(debris(d / "src").empty());

  fs::create_directories(d / "still");
  std::ofstream csv(d / "still/history.csv");
  csv << "t [s],carbody.roll [rad]\n";
  for (int i = 0; i < 16; ++i) csv << "0.5," << i << "\n";
  csv.close();
  r = bounded({"psd", (d / "still").string(), "--channel", "carbody.roll"}, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "the t column does not advance")) << r.err;
  EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
}

TEST(CliPsd, AKilledPsdsPartFileIsRemovedOnlyIfItsProcessIsDeadAndItIsAFile) {
  const fs::path d = scratch("psd_stale_parts");
  const fs::path src = d / "src";
  ASSERT_EQ(bounded(short_run(src), d).status, 0);
  const std::string dead = std::to_string(dead_pid());
  std::ofstream(src / (".psd.csv.part-" + dead)) << "half a psd\n";       // a killed psd's: removed
  std::ofstream(src / (".psd.csv.part-" + std::to_string(getpid()))) << "live\n";  // a running process's: kept
  std::ofstream(src / ".psd.csv.part-x1") << "not a pid\n";                       // not railcar's name: kept
  std::ofstream(src / ("mine.part-" + dead)) << "the user's\n";                    // another name: kept
  fs::create_directories(src / (".psd.csv.part-" + std::to_string(dead_pid())));  // a folder: kept
  const Result r = bounded({"psd", src.string(), "--channel", "carbody.roll"}, d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "removed stale '" + (src / (".psd.csv.part-" + dead)).string() + "' (left by process " + dead + ")"))
      << r.err;
  EXPECT_FALSE(fs::exists(src / (".psd.csv.part-" + dead)));
  EXPECT_EQ(slurp(src / (".psd.csv.part-" + std::to_string(getpid()))), "live\n");
  EXPECT_EQ(slurp(src / ".psd.csv.part-x1"), "not a pid\n");
  EXPECT_EQ(slurp(src / ("mine.part-" + dead)), "the user's\n");
  EXPECT_EQ(debris(src).size(), 4u);  // the three files kept and the folder
}

}  // namespace
}  // namespace railcar::cli_test
