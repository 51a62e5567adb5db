// The C++ port against term.f, an independent FORTRAN transcription of the
// listing compiled with gfortran: YMAX/TMAX and every printed history value must
// agree bit for bit (both files print 18 significant digits, which round-trips
// a double exactly).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "term_run.hpp"

namespace fs = std::filesystem;

extern char** environ;

namespace {

/// Runs term_fortran in `dir` (its YMAX.txt and HIST.txt land there) with
/// stdin from `input` and stdout and stderr to `log`: posix_spawn with an
/// argument vector, no shell. Returns a message, empty if it exited with 0.
std::string run_fortran(const fs::path& dir, const fs::path& input, const fs::path& log) {
  char* argv[] = {const_cast<char*>(TERM_FORTRAN_EXE), nullptr};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  posix_spawn_file_actions_addopen(&fa, 0, input.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return std::string("cannot start " TERM_FORTRAN_EXE ": ") + std::strerror(rc);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return "waitpid failed";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  return TERM_FORTRAN_EXE " " + (WIFEXITED(status) ? "exited with " + std::to_string(WEXITSTATUS(status))
                                                   : "killed by signal " + std::to_string(WTERMSIG(status)));
}

struct Case {
  const char* name;
  double VEL, H, XT;
  int NFACT;
  bool stucki;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<std::vector<double>> read_numbers(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<double> row;
    std::string tok;
    while (ls >> tok) row.push_back(std::strtod(tok.c_str(), nullptr));
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

class FortranCrossCheck : public ::testing::TestWithParam<Case> {};

TEST_P(FortranCrossCheck, PortReproducesTheFortranTranscriptionBitForBit) {
  const Case c = GetParam();
  const fs::path dir = fs::path(TERM_FORTRAN_WORKDIR) / c.name;
  fs::create_directories(dir);
  fs::remove(dir / "YMAX.txt");
  fs::remove(dir / "HIST.txt");
  char input[200];
  std::snprintf(input, sizeof input, "%.17g %.17g %.17g %d %d", c.VEL, c.H, c.XT, c.NFACT, c.stucki ? 1 : 0);
  std::ofstream(dir / "input.txt") << input << "\n";
  const std::string failed = run_fortran(dir, dir / "input.txt", dir / "fortran.log");
  ASSERT_EQ(failed, "") << "input \"" << input << "\", see " << (dir / "fortran.log").string();

  term::Parameters p = term::listing_parameters();
  if (!c.stucki) term::remove_stucki_dampers(p);
  term::RunOptions o{c.VEL, c.H, c.XT, c.NFACT};
  term::ListingRandomTrack track(p, o.VEL, o.H);
  std::vector<std::vector<double>> hist;
  const auto r = term::run(p, track, o, term::listing_Y0(), [&](const term::StepView& v) {
    std::vector<double> row{v.t};
    row.insert(row.end(), v.Y.begin(), v.Y.end());
    const auto& z = v.rail;
    for (double x : {z.ZRFR1, z.ZRFL1, z.ZRRR1, z.ZRRL1, z.ZRFR2, z.ZRFL2, z.ZRRR2, z.ZRRL2}) row.push_back(x);
    for (double f : v.forces.wheel_rail()) row.push_back(f);
    for (double f : v.forces.sidebearer()) row.push_back(f);
    hist.push_back(row);
  });

  const auto ymax = read_numbers(dir / "YMAX.txt");
  ASSERT_EQ(ymax.size(), static_cast<size_t>(term::NSTATE));
  for (int i = 0; i < term::NSTATE; ++i) {
    ASSERT_EQ(ymax[i].size(), 3u);
    EXPECT_EQ(ymax[i][1], r.YMAX[i]) << "YMAX(" << i + 1 << ") " << term::state_names()[i];
    EXPECT_EQ(ymax[i][2], r.TMAX[i]) << "TMAX(" << i + 1 << ") " << term::state_names()[i];
  }
  const auto fhist = read_numbers(dir / "HIST.txt");
  ASSERT_EQ(fhist.size(), hist.size());
  long mismatches = 0;
  for (size_t k = 0; k < hist.size(); ++k) {
    ASSERT_EQ(fhist[k].size(), hist[k].size()) << "history line " << k + 1;
    for (size_t j = 0; j < hist[k].size(); ++j)
      if (fhist[k][j] != hist[k][j] && mismatches++ < 10)
        ADD_FAILURE() << "history line " << k + 1 << " column " << j + 1 << ": fortran " << fhist[k][j]
                      << " c++ " << hist[k][j];
  }
  EXPECT_EQ(mismatches, 0);
}

INSTANTIATE_TEST_SUITE_P(
    ListingCar, FortranCrossCheck,
    ::testing::Values(Case{"run_a_7ms_stucki", 7.0, 1e-4, 5.0, 100, true},
                      Case{"7ms_no_stucki", 7.0, 1e-4, 5.0, 100, false},
                      Case{"4ms_prerun_long", 4.0, 1e-4, 3.0, 50, true},
                      Case{"9ms_half_step", 9.0, 5e-5, 2.0, 200, true}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
