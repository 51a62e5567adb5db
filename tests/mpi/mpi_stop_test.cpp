// Stopping an MPI sweep (core/studies/mpi_sweep.cpp, docs/cli.md "Over MPI
// ranks"): a stop signal to one rank stops every rank within a fraction of a
// second (the ranks' vote), not after rank 0's whole share; mpirun itself
// signalled (SIGTERM, or Ctrl-C's SIGINT to the foreground group) forwards a
// SIGTERM to the ranks, which stop, write what was computed, say so and exit
// 143, while mpirun returns its own status (1); a rank killed outright ends
// the job, no rank waiting for it; the Chapter XI regimen over ranks stops
// alike. Each case here would run for minutes: a test that does not stop
// them promptly fails on its time limit.
#include <gtest/gtest.h>

#include <dirent.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include "command.hpp"

namespace railcar::cli_test {
namespace {

using Clock = std::chrono::steady_clock;

/// mpirun -n 2 with the single-node flags of tests/mpi (docs/scaling.md), then railcar and `args`.
/// `flags`: more of mpirun's own.
std::vector<std::string> mpirun(const std::vector<std::string>& args, const std::vector<std::string>& flags = {}) {
  std::vector<std::string> a = {MPIEXEC, "-n", "2", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "--mca", "btl",
                                "self,vader", "--mca", "btl_vader_single_copy_mechanism", "none", "--mca", "pml", "ob1"};
  a.insert(a.end(), flags.begin(), flags.end());
  a.push_back(RAILCAR_EXE);
  a.insert(a.end(), args.begin(), args.end());
  return a;
}

/// Starts `argv` (no shell) in a process group of its own, as a shell starts a
/// foreground job, stdout and stderr to the files.
pid_t start_job(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err) {
  std::vector<std::string> words = argv;
  std::vector<char*> v;
  for (auto& w : words) v.push_back(w.data());
  v.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  setpgid(0, 0);
  const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  dup2(o, 1);
  dup2(e, 2);
  execv(v[0], v.data());
  _exit(126);
}

/// Whether `pid` has its stop handlers (core/util/stop_signals: INT, TERM and HUP)
/// installed, read from the SigCgt mask of /proc/PID/status: the test's handshake,
/// so that a signal is sent only once the rank can catch it (a fixed wait lost the
/// race on a loaded machine, where the rank died of the default action).
bool catches_stop_signals(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("SigCgt:", 0) != 0) continue;
    const unsigned long long caught = std::stoull(line.substr(7), nullptr, 16);
    const auto bit = [](int sig) { return 1ULL << (sig - 1); };
    const unsigned long long wanted = bit(SIGINT) | bit(SIGTERM) | bit(SIGHUP);
    return (caught & wanted) == wanted;
  }
  return false;
}

/// Waits up to 30 s for catches_stop_signals(pid).
bool wait_for_stop_handlers(pid_t pid) {
  for (int i = 0; i < 3000; ++i) {
    if (catches_stop_signals(pid)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// The pid of a child of `parent` for which `wanted(pid)` holds, or 0.
template <class Wanted>
pid_t child_of(pid_t parent, Wanted wanted) {
  DIR* proc = opendir("/proc");
  pid_t found = 0;
  for (dirent* e; proc && (e = readdir(proc)) && !found;) {
    const pid_t pid = std::atoi(e->d_name);
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    std::getline(stat, line);
    const size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && wanted(pid)) found = pid;
  }
  if (proc) closedir(proc);
  return found;
}

/// The pid of `parent`'s child that is MPI rank `rank` (OMPI_COMM_WORLD_RANK in its environment), or 0.
pid_t rank_pid(pid_t parent, int rank) {
  return child_of(parent, [rank](pid_t pid) {
    const std::string env = slurp("/proc/" + std::to_string(pid) + "/environ");
    return env.find(std::string("OMPI_COMM_WORLD_RANK=") + std::to_string(rank) + '\0') != std::string::npos;
  });
}

/// /proc/PID/stat's fields after the command's name: [0] the state (field 3),
/// [49] the exit code as waitpid reports it (field 52), readable while a zombie.
std::vector<std::string> proc_stat(pid_t pid) {
  const std::string line = slurp("/proc/" + std::to_string(pid) + "/stat");
  const size_t close = line.rfind(')');
  std::vector<std::string> v;
  if (close == std::string::npos) return v;
  std::istringstream rest(line.substr(close + 2));
  for (std::string f; rest >> f;) v.push_back(f);
  return v;
}

/// Waits (at most `limit`) for `pid` to end; its exit status, -1 if killed, -2 if still running (then killed).
int wait_within(pid_t pid, std::chrono::milliseconds limit) {
  const auto until = Clock::now() + limit;
  for (int raw = 0;;) {
    const pid_t r = waitpid(pid, &raw, WNOHANG);
    if (r == pid) return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    if (Clock::now() > until) {
      kill(-pid, SIGKILL);  // the whole job, so that no rank outlives the test
      waitpid(pid, &raw, 0);
      return -2;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

/// Whether `pid` has a compiled kernel (core/kernel/compiled_kernel.cpp's
/// kernel-HASH.so) mapped: a rank that plans after rank 0 (mpi_sweep.cpp, step
/// 1) loads its first grid point's kernel in its plan, so once it is mapped the
/// rank is past the part of its plan that takes long on a loaded machine.
bool has_kernel_mapped(pid_t pid) {
  const std::string maps = slurp("/proc/" + std::to_string(pid) + "/maps");
  for (size_t at = maps.find("/kernel-"); at != std::string::npos; at = maps.find("/kernel-", at + 1)) {
    const size_t end = maps.find('\n', at);
    const std::string name = maps.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (name.size() > 3 && name.compare(name.size() - 3, 3, ".so") == 0) return true;
  }
  return false;
}

struct Job {
  pid_t mpirun = -1, rank0 = 0, rank1 = 0;
  fs::path dir, out;
};

/// A sweep of four cases of 5000 s each (5e7 steps, minutes of work per rank:
/// 200 s cases, about 1.5 s of work each once runs got faster, could complete
/// before the signal on a quiet machine), started
/// and waited for until both ranks run their cases (rank 0's staging folder
/// exists once its plan is made; then the other rank's plan, a few tens of ms).
/// `args` (a study's command, less --out): started as start_long_sweep starts its sweep.
Job start_long_job(const std::string& test, std::vector<std::string> args, const std::vector<std::string>& flags) {
  Job j;
  j.dir = scratch(test);
  j.out = j.dir / "out";
  args.insert(args.end(), {"--out", j.out.string()});
  j.mpirun = start_job(mpirun(args, flags), j.dir / "stdout.txt", j.dir / "stderr.txt");
  for (int i = 0; i < 1000 && !(j.rank0 && j.rank1 && fs::exists(j.dir / ("out.tmp-" + std::to_string(j.rank0)))); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!j.rank0) j.rank0 = rank_pid(j.mpirun, 0);
    if (!j.rank1) j.rank1 = rank_pid(j.mpirun, 1);
  }
  // Rank 1 plans after rank 0 has made its staging folder: a stop meanwhile ends the job in its
  // planning, with nothing written, which is not what these tests check. So wait (30 s at most) until
  // rank 1 has its kernel, the slow part of its plan under load (a fixed 300 ms alone lost that race
  // at load 10), then give both ranks 300 ms into their first case.
  for (int i = 0; i < 3000 && j.rank1 && !has_kernel_mapped(j.rank1); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // both ranks into their first case
  return j;
}

Job start_long_sweep(const std::string& test, const std::vector<std::string>& flags = {}) {
  return start_long_job(test,
                        {"sweep", RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", "--speeds", "6,7,8,9", "--duration", "5000",
                         "--jobs", "1", "--quiet"},
                        flags);
}

/// The sweep's files, written whole, say interrupted: four rows, none completed.
void expect_interrupted_output(const Job& j) {
  const std::string summary = slurp(j.out / "summary.json"), csv = slurp(j.out / "sweep.csv");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"completed\": 0,"), std::string::npos) << summary;
  EXPECT_EQ(lines(csv).size(), 5u) << csv;
  const std::string err = slurp(j.dir / "stderr.txt");
  EXPECT_NE(err.find("railcar: sweep: interrupted by signal 15 on an MPI rank; the rows so far are written to " +
                     j.out.string() + "/sweep.csv (exit 143)"),
            std::string::npos)
      << err;
}

TEST(MpiStop, ATermToOneRankStopsEveryRankAtOnce) {
  const Job j = start_long_sweep("mpi_stop_one_rank");
  ASSERT_GT(j.rank1, 0) << slurp(j.dir / "stderr.txt");
  const auto sent = Clock::now();
  kill(j.rank1, SIGTERM);
  const int status = wait_within(j.mpirun, std::chrono::seconds(20));
  const double took = std::chrono::duration<double>(Clock::now() - sent).count();
  // Every rank exits 143 of its own accord; mpirun passes a rank's non-zero status on.
  EXPECT_EQ(status, 143) << slurp(j.dir / "stderr.txt");
  // Rank 0's share is two cases of 200 s (over 10 s of a core); the stop, the gather, the files and
  // mpirun's end take a fraction of a second (4 s: a machine loaded with other builds).
  EXPECT_LT(took, 4.0) << "rank 0 went on with its share after rank 1 was stopped";
  expect_interrupted_output(j);
}

TEST(MpiStop, ATermToOneRankStopsAChapter11RegimenAtOnce) {
  // The Chapter XI regimen over ranks runs through the sweep's engine (mpi_study_main) on a
  // Chapter11Study: tests/mpi/chapter11_long.toml, four cases of 2000 s of the lone wheelset, two per
  // rank on one thread each. A TERM to rank 1 stops both ranks' running cases within a step, rank 0
  // writes the report with every row interrupted, and every rank exits 143.
  const Job j = start_long_job("mpi_stop_chapter11",
                               {"chapter11", RAILCAR_ASSEMBLIES_DIR "/wheelset_aar1b.toml", "--loads", "loaded",
                                "--regimen", RAILCAR_TEST_SOURCE_DIR "/chapter11_long.toml", "--jobs", "1", "--quiet"},
                               {});
  ASSERT_GT(j.rank1, 0) << slurp(j.dir / "stderr.txt");
  const auto sent = Clock::now();
  kill(j.rank1, SIGTERM);
  const int status = wait_within(j.mpirun, std::chrono::seconds(20));
  const double took = std::chrono::duration<double>(Clock::now() - sent).count();
  const std::string err = slurp(j.dir / "stderr.txt");
  EXPECT_EQ(status, 143) << err;
  // Rank 0's share is two cases of minutes each; the stop, the gather, the report and mpirun's end
  // take a fraction of a second (4 s, as above: a machine loaded with other builds).
  EXPECT_LT(took, 4.0) << "rank 0 went on with its share after rank 1 was stopped\n" << err;
  EXPECT_NE(err.find("railcar: chapter11: interrupted by signal 15 on an MPI rank; the rows so far are written to " +
                     j.out.string() + " (exit 143)"),
            std::string::npos)
      << err;
  // The report, written whole: two lines per speed (its one criterion and the wheel climb's, the lone
  // wheelset's profile law having a flange: docs/chapter11.md "Wheel climb"), every row failed as
  // interrupted (never a silent pass); the regime and load's sweep record says interrupted, none completed.
  const std::vector<std::string> csv = lines(slurp(j.out / "chapter11.csv"));
  ASSERT_EQ(csv.size(), 9u) << slurp(j.out / "chapter11.csv");
  for (size_t k = 1; k < csv.size(); ++k) EXPECT_NE(csv[k].find("interrupted"), std::string::npos) << csv[k];
  const std::string summary = slurp(j.out / "long-loaded" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"completed\": 0,"), std::string::npos) << summary;
  EXPECT_FALSE(fs::exists(j.dir / ("out.tmp-" + std::to_string(j.rank0)))) << "staging left behind";
}

TEST(MpiStop, MpirunSignalledStopsTheRanksWhichWriteAndSaySo) {
  // mpirun's own SIGTERM, and Ctrl-C (SIGINT to the terminal's foreground group: mpirun alone, each rank
  // having a group of its own). Open MPI's mpirun sends the ranks SIGCONT, a second later SIGTERM, a
  // second after that SIGKILL to what is left, and returns 1 (its own status, not a rank's).
  for (const bool ctrl_c : {false, true}) {
    // With TERM, mpirun's steps 2 s apart (odls_base_sigkill_timeout), so that the ranks' own exit
    // is seen, not raced: each a zombie with status 143 before mpirun's SIGKILL (which mpirun reaps
    // only at its end), not one that Open MPI's MPI_Finalize holds until it is killed.
    const Job j = ctrl_c ? start_long_sweep("mpi_stop_ctrl_c")
                         : start_long_sweep("mpi_stop_mpirun_term", {"--mca", "odls_base_sigkill_timeout", "2"});
    ASSERT_GT(j.rank1, 0) << slurp(j.dir / "stderr.txt");
    if (ctrl_c) kill(-j.mpirun, SIGINT);
    else kill(j.mpirun, SIGTERM);
    std::string rank_exit[2];
    for (const auto until = Clock::now() + std::chrono::seconds(20); !ctrl_c && Clock::now() < until;) {
      for (int r = 0; r < 2; ++r)
        if (const auto f = proc_stat(r ? j.rank1 : j.rank0); f.size() > 49 && f[0] == "Z" && rank_exit[r].empty())
          rank_exit[r] = f[49];
      if (!rank_exit[0].empty() && !rank_exit[1].empty()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!ctrl_c) {
      for (int r = 0; r < 2; ++r) EXPECT_EQ(rank_exit[r], std::to_string(143 << 8)) << "rank " << r << "'s exit";
    }
    const int status = wait_within(j.mpirun, std::chrono::seconds(20));
    EXPECT_EQ(status, 1) << (ctrl_c ? "Ctrl-C" : "TERM") << ": " << slurp(j.dir / "stderr.txt");
    expect_interrupted_output(j);
    EXPECT_FALSE(fs::exists(j.dir / ("out.tmp-" + std::to_string(j.rank0)))) << "staging left behind";
  }
}

TEST(MpiStop, ATermWhileRankZeroPlansStopsEveryRankAtOnce) {
  // A kernel cache of its own (mpirun -x): rank 0's plan compiles the kernel
  // (a fifth of a second idle, seconds under load) while rank 1 waits for it; a TERM to rank 1 then ends every rank
  // within a fraction of a second (the ranks vote while rank 0 plans), exit
  // 143, nothing written. Before, rank 1 waited for rank 0's plan.
  const fs::path dir = scratch("mpi_stop_planning"), cache = dir / "cache", out = dir / "out";
  fs::create_directories(cache);
  fs::permissions(cache, fs::perms::owner_all, fs::perm_options::replace);
  const pid_t job = start_job(mpirun({"sweep", RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", "--speeds", "6,7", "--duration",
                                      "5000", "--jobs", "1", "--quiet", "--out", out.string()},
                                     {"-x", "RAILCAR_CACHE_DIR=" + cache.string()}),
                              dir / "stdout.txt", dir / "stderr.txt");
  pid_t rank0 = 0, rank1 = 0;
  for (int i = 0; i < 1000 && !(rank0 && rank1); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!rank0) rank0 = rank_pid(job, 0);
    if (!rank1) rank1 = rank_pid(job, 1);
  }
  ASSERT_GT(rank0, 0) << slurp(dir / "stderr.txt");
  ASSERT_GT(rank1, 0) << slurp(dir / "stderr.txt");
  // Rank 1 is signalled once it catches TERM and rank 0 is compiling its
  // plan's kernel (a child process of rank 0's: the compiler). On an idle
  // machine that compilation takes a fifth of a second, so a fixed delay
  // could miss it (it did: the signal came after the plan).
  ASSERT_TRUE(wait_for_stop_handlers(rank1)) << slurp(dir / "stderr.txt");
  bool compiling = false;
  for (int i = 0; i < 30000 && !compiling; ++i) {
    compiling = child_of(rank0, [](pid_t) { return true; }) != 0;
    if (!compiling) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(compiling) << "rank 0 started no compiler\n" << slurp(dir / "stderr.txt");
  const auto sent = Clock::now();
  kill(rank1, SIGTERM);
  const int status = wait_within(job, std::chrono::seconds(30));
  const double took = std::chrono::duration<double>(Clock::now() - sent).count();
  const std::string err = slurp(dir / "stderr.txt");
  EXPECT_EQ(status, 143) << err;
  EXPECT_LT(took, 2.5) << "the stop waited for rank 0's plan\n" << err;
  EXPECT_NE(err.find("railcar: sweep: planning: interrupted by signal 15 on an MPI rank; nothing written (exit 143)"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(out)) << "a sweep stopped while planning wrote an output";
  EXPECT_FALSE(fs::exists(dir / ("out.tmp-" + std::to_string(rank0)))) << "staging left behind";
}

TEST(MpiStop, AKilledRankEndsTheJobAtOnce) {
  const Job j = start_long_sweep("mpi_stop_killed_rank");
  ASSERT_GT(j.rank1, 0) << slurp(j.dir / "stderr.txt");
  kill(j.rank1, SIGKILL);
  const int status = wait_within(j.mpirun, std::chrono::seconds(10));
  EXPECT_NE(status, 0);
  EXPECT_NE(status, -2) << "the job hung after a rank was killed";
  EXPECT_FALSE(fs::exists(j.out)) << "a sweep with a killed rank wrote an output";
}

}  // namespace
}  // namespace railcar::cli_test
