// The sweep library (core/studies/sweep_runner.hpp) in process: a row's bytes
// come back bit for bit; a case run alone, in any order, gives the row the
// threaded sweep gives; the files depend only on the rows in case order; a
// case's files (--case-outputs) come back from their bytes and are written by
// one function, whoever ran the case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <limits>
#include <map>
#include <mutex>
#include <algorithm>

#include "core/case/run_record.hpp"  // file_fnv1a64
#include "core/kernel/compiled_kernel.hpp"
#include "core/studies/sweep_inputs.hpp"
#include "core/studies/sweep_runner.hpp"

namespace railcar {
namespace {

double nan_with_payload(uint64_t payload) {
  uint64_t bits = 0x7ff8000000000000ull | payload;
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

TEST(SweepRowBytes, RoundTripBitForBit) {
  SweepRow a;
  a.index = 41;
  a.status = RunStatus::failed;
  a.speed = 7.25;
  a.values = {1.0 / 3.0, -0.0, nan_with_payload(0x1234), std::numeric_limits<double>::infinity(), 5e-324};
  a.reason = "the state became non-finite, \"quoted\"\nand a newline";
  SweepRow b;  // no values, no reason
  b.index = 0;
  b.status = RunStatus::completed;
  std::string bytes;
  append_row_bytes(bytes, a);
  append_row_bytes(bytes, b);
  EXPECT_EQ(bytes.size(), 2 * 32 + 5 * 8 + a.reason.size());  // the header's 32 bytes; the doubles; the text
  const std::vector<SweepRow> back = rows_from_bytes(bytes);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0], a);
  EXPECT_EQ(back[1], b);
  uint64_t bits = 0;  // the NaN's payload too: the bytes are the double's own
  std::memcpy(&bits, &back[0].values[2], sizeof bits);
  EXPECT_EQ(bits, 0x7ff8000000001234ull);
  EXPECT_TRUE(std::signbit(back[0].values[1]));
}

TEST(SweepRowBytes, TruncatedOrForeignBytesThrow) {
  SweepRow a;
  a.values = {1, 2, 3};
  a.reason = "why";
  const std::string bytes = row_bytes(a);
  for (size_t n : {size_t{1}, size_t{20}, bytes.size() - 4, bytes.size() - 1})
    EXPECT_THROW(rows_from_bytes(std::string_view(bytes).substr(0, n)), std::runtime_error) << n;
  std::string other = bytes;
  other[0] ^= 1;
  EXPECT_THROW(rows_from_bytes(other), std::runtime_error);
  EXPECT_TRUE(rows_from_bytes("").empty());
}

SweepOptions listing_sweep() {
  SweepOptions o;
  o.c.file = RAILCAR_ASSEMBLIES_DIR "/listing_car.toml";
  o.c.duration = 0.1;
  o.c.kernel = "generic";  // no compiler in this test; the kernel's bits are the CLI tests' concern
  o.speeds = "6,7,8";
  o.grid.vary = {"truck.lead.parameters.FRICTV=20e3,40e3"};
  return o;
}

std::string all_bytes(const std::vector<SweepRow>& rows) {
  std::string b;
  for (const auto& r : rows) append_row_bytes(b, r);
  return b;
}

TEST(SweepInputs, TheTrackGeometryFileIsAmongTheFilesTheRanksCompare) {
  // An MPI sweep's ranks check that they read the same files (sweep_inputs_read,
  // core/studies/mpi_sweep.cpp): the geometry file (--geometry) is one, by its
  // hash, as in rerun's reproduce record. Before, it was not: a rank with
  // another copy of it ran another sweep under rank 0's record.
  SweepOptions o;
  o.c.file = RAILCAR_ASSEMBLIES_DIR "/wheelset_aar1b.toml";
  o.c.geometry = RAILCAR_ASSEMBLIES_DIR "/chapter11/curve_10deg.toml";
  o.c.duration = 0.01;
  o.c.kernel = "generic";
  o.speeds = "10";
  const SweepPlan plan(o);
  const std::vector<SweepInput> inputs = sweep_inputs_read(plan);
  const std::string hash = file_fnv1a64(o.c.geometry);
  ASSERT_FALSE(hash.empty());
  size_t n = 0;
  for (const SweepInput& i : inputs)
    if (i.what == "the file " + o.c.geometry) {
      EXPECT_EQ(i.bytes, hash);
      ++n;
    }
  EXPECT_EQ(n, 1u);
  o.c.geometry.clear();  // without it, no such input
  for (const SweepInput& i : sweep_inputs_read(SweepPlan(o)))
    EXPECT_EQ(i.what.find("curve_10deg"), std::string::npos) << i.what;
}

TEST(SweepPlan, CasesAloneInAnyOrderGiveTheThreadedSweepsRows) {
  const SweepPlan plan(listing_sweep());
  ASSERT_EQ(plan.size(), 6u);  // 2 grid points x 3 speeds, the point outermost
  EXPECT_EQ(plan.cases()[4].speed, 7);
  EXPECT_EQ(plan.cases()[4].variant, 1u);
  const auto header = plan.csv_columns();
  EXPECT_EQ(header.front(), "speed [m/s]");
  EXPECT_EQ(header[1], "truck.lead.parameters.FRICTV");
  EXPECT_EQ(header[2], "status");
  EXPECT_EQ(header.size(), plan.value_columns().size() + 4);
  std::vector<size_t> all{0, 1, 2, 3, 4, 5};
  const std::vector<SweepRow> threaded = run_sweep_cases(plan, all, 2, nullptr, nullptr);
  std::vector<SweepRow> alone;  // backwards, one at a time, as a rank or a Dask worker would
  for (size_t i = plan.size(); i-- > 0;) alone.push_back(rows_from_bytes(row_bytes(plan.run(i))).front());
  const std::vector<SweepRow> ordered = rows_in_case_order(plan, alone);
  EXPECT_EQ(all_bytes(ordered), all_bytes(threaded));
  for (const auto& r : ordered) EXPECT_EQ(r.status, RunStatus::completed) << r.index << r.reason;
  EXPECT_EQ(sweep_csv(plan, ordered), sweep_csv(plan, threaded));
  EXPECT_NE(sweep_csv(plan, ordered).find("\n7,40e3,completed,"), std::string::npos) << sweep_csv(plan, ordered);
  // The two grid points differ (the friction reaches the result).
  EXPECT_NE(all_bytes({threaded[0]}).substr(32), all_bytes({threaded[3]}).substr(32));
}

TEST(SweepPlan, MissingRowsAreNotStartedAndStrangersRefused) {
  const SweepPlan plan(listing_sweep());
  std::vector<SweepRow> some{plan.run(1)};
  const std::vector<SweepRow> all = rows_in_case_order(plan, some);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all[1], some[0]);
  EXPECT_EQ(all[0].status, RunStatus::interrupted);
  EXPECT_EQ(all[0].reason, "not started (the sweep was interrupted)");
  EXPECT_TRUE(std::isnan(all[0].values[2]));
  EXPECT_THROW(rows_in_case_order(plan, {some[0], some[0]}), std::runtime_error);  // a case twice
  SweepRow stranger = some[0];
  stranger.index = 6;
  EXPECT_THROW(rows_in_case_order(plan, {stranger}), std::runtime_error);
  stranger.index = 2;  // case 2 is 8 m/s, this row 7 m/s
  EXPECT_THROW(rows_in_case_order(plan, {stranger}), std::runtime_error);
  const std::string summary = sweep_summary_json(plan, all, false, {2, 0});
  EXPECT_NE(summary.find("\"completed\": 1,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"interrupted\": 5,"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("\"ranks\""), std::string::npos) << summary;  // not an MPI job
  EXPECT_NE(sweep_summary_json(plan, all, false, {1, 2}).find("\"ranks\": 2,"), std::string::npos);
}

TEST(SweepPlan, AShareLoadsOnlyItsGridPointsAndRunsAsTheWholePlan) {
  const SweepPlan whole(listing_sweep());
  SweepPlan share(listing_sweep(), false);  // as an MPI rank: the first point only
  EXPECT_TRUE(share.loaded(0));
  EXPECT_FALSE(share.loaded(4));
  EXPECT_THROW(share.run(4), std::logic_error);
  EXPECT_EQ(share.unrun_row(4, RunStatus::interrupted, "x").values.size(), share.value_columns().size());
  share.load_cases({4, 5});
  EXPECT_TRUE(share.loaded(3));  // the same grid point
  EXPECT_EQ(row_bytes(share.run(4)), row_bytes(whole.run(4)));
  EXPECT_EQ(share.csv_columns(), whole.csv_columns());
  // A bad point is bad input when its share loads it, not before.
  SweepOptions o = listing_sweep();
  o.grid.vary = {"truck.lead.parameters.FRICTV=20000,-5"};
  EXPECT_THROW(SweepPlan{o}, BadInput);
  SweepPlan bad(o, false);
  bad.load_cases({0, 1, 2});
  try {
    bad.load_cases({3});
    ADD_FAILURE() << "no BadInput";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("(in the sweep's grid point truck.lead.parameters.FRICTV=-5)"), std::string::npos)
        << e.what();
  }
}

TEST(SweepPlan, CasesSharingATrackRunOneAfterAnother) {
  // With seeds innermost in the case order, the cases of one seed (one track)
  // are a stride apart; the run order takes them together (a generator's
  // track cache then makes each track once), by speed within the point.
  ::setenv("RAILCAR_PLUGIN_PATH", RAILCAR_PLUGIN_BUILD_DIR, 1);  // fra_psd
  SweepOptions o = listing_sweep();
  o.grid.vary.clear();
  o.c.load.track = "fra_psd";
  o.grid.seeds = "1:2";
  const SweepPlan plan(o);
  ASSERT_EQ(plan.size(), 6u);  // 3 speeds x 2 seeds
  ASSERT_EQ(plan.cases()[1].variant, 1u);  // the seed innermost
  std::vector<size_t> all{0, 1, 2, 3, 4, 5};
  EXPECT_EQ(plan.track_major(all), (std::vector<size_t>{0, 2, 4, 1, 3, 5}));
  EXPECT_EQ(plan.run_order(), plan.track_major(all));
  // Positions of a share, not case numbers: the share {5, 0, 3} runs 0 (seed 1), then 5, 3 (seed 2).
  EXPECT_EQ(plan.track_major({5, 0, 3}), (std::vector<size_t>{1, 0, 2}));
}

TEST(SweepPlan, BadInputFailsThePlan) {
  SweepOptions o = listing_sweep();
  o.speeds = "8:4:1";
  EXPECT_THROW(SweepPlan{o}, BadInput);
  o = listing_sweep();
  o.grid.vary = {"truck.lead.parameters.NOSUCH=1,2"};
  EXPECT_THROW(SweepPlan{o}, BadInput);
}

TEST(CaseFilesBytes, RoundTripAndTruncationThrows) {
  const char history[] = "t [s]\n0\0x\n";  // with a NUL inside: the bytes, not a C string
  const std::string content(history, sizeof history - 1);
  CaseFiles a{3, "cases/004-speed-7.5", {{"history.csv", content}, {"ymax.csv", ""}}};
  const CaseFiles none{9, "cases/010-speed-6", {}};  // a case whose rail could not be made
  std::string bytes;
  append_case_files_bytes(bytes, a);
  // 20 bytes and the folder, then 12 bytes and the name per file, and the contents.
  ASSERT_EQ(content.size(), 10u);
  EXPECT_EQ(bytes.size(), 20 + a.folder.size() + 2 * 12 + 11 + 8 + content.size());
  append_case_files_bytes(bytes, none);
  const std::vector<CaseFiles> back = case_files_from_bytes(bytes);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0], a);
  EXPECT_EQ(back[1], none);
  for (size_t n : {size_t{1}, size_t{19}, size_t{40}, bytes.size() - 1})
    EXPECT_THROW(case_files_from_bytes(std::string_view(bytes).substr(0, n)), std::runtime_error) << n;
  std::string rows = row_bytes(SweepRow{});  // a row is not case files
  EXPECT_THROW(case_files_from_bytes(rows), std::runtime_error);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(CaseFiles, ACaseMakesItsFilesAndOneFunctionWritesThemOrFailsTheCase) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("railcar_case_files_" + std::to_string(getpid()));
  fs::remove_all(d);
  const SweepPlan plan(listing_sweep());
  CaseFiles files;
  SweepRow row = plan.run(4, nullptr, &files);
  ASSERT_EQ(row.status, RunStatus::completed) << row.reason;
  EXPECT_EQ(row_bytes(row), row_bytes(plan.run(4)));  // the files do not change the row
  EXPECT_EQ(files.index, 4u);
  EXPECT_EQ(files.folder, "cases/005-speed-7");
  ASSERT_EQ(files.files.size(), 3u);
  EXPECT_EQ(files.files[0].first, "history.csv");
  EXPECT_EQ(files.files[1].first, "ymax.csv");
  EXPECT_EQ(files.files[2].first, "summary.json");
  EXPECT_EQ(files.files[0].second.rfind("t [s],", 0), 0u) << files.files[0].second.substr(0, 80);
  {
    StagedOutput out(d / "out");
    const SweepRow before = row;
    write_case_files(plan, row, case_files_from_bytes([&] {
                       std::string b;  // through the bytes, as from another MPI rank
                       append_case_files_bytes(b, files);
                       return b;
                     }()).front(),
                     out);
    EXPECT_EQ(row, before);
    for (const auto& [name, content] : files.files) EXPECT_EQ(slurp(out.path("cases/005-speed-7/" + name)), content) << name;
    // A case folder that cannot be made (a file in the way): the case fails, naming it.
    std::ofstream(out.path("cases/006-speed-8")) << "in the way";
    CaseFiles blocked = files;
    blocked.index = 5;
    blocked.folder = "cases/006-speed-8";
    SweepRow other = plan.run(5);
    write_case_files(plan, other, blocked, out);
    EXPECT_EQ(other.status, RunStatus::failed);
    EXPECT_NE(other.reason.find("006-speed-8"), std::string::npos) << other.reason;
    EXPECT_TRUE(std::isnan(other.values[2]));
  }
  fs::remove_all(d);
}

/// How many times `what` occurs in `text`.
size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

/// Every row's bytes and every case file of a sweep run with `lanes`, the
/// summaries' wall times taken out (the one thing that may differ).
std::string sweep_bytes(SweepOptions o, int lanes) {
  o.lanes = lanes;
  const SweepPlan plan(o);
  std::vector<size_t> all(plan.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::map<size_t, std::string> files;
  std::mutex mutex;
  const std::vector<SweepRow> rows = run_sweep_cases(plan, all, 2, nullptr, nullptr, [&](SweepRow& row, CaseFiles&& f) {
    std::string text;
    for (const auto& [name, content] : f.files) {
      std::istringstream in(content);
      text += "== " + f.folder + "/" + name + "\n";
      for (std::string line; std::getline(in, line);)
        if (line.find("\"wall_seconds\"") == std::string::npos) text += line + "\n";
    }
    std::lock_guard<std::mutex> lock(mutex);
    files[row.index] = text;
  });
  std::string b = all_bytes(rows_in_case_order(plan, rows)) + sweep_csv(plan, rows_in_case_order(plan, rows));
  for (const auto& [i, text] : files) b += text;
  return b;
}

TEST(SweepLanes, EveryRowAndCaseFileIsTheSameWhateverTheLanes) {
  SweepOptions o = listing_sweep();
  o.c.kernel = "compiled";  // the lanes need the compiled kernel
  o.c.duration = 0.05;
  o.speeds = "6,7,8";       // 2 grid points x 3 speeds: batches of 3 on each of the 2 workers
  o.quiet = true;
  const std::string scalar = sweep_bytes(o, 1);
  EXPECT_NE(scalar.find("completed"), std::string::npos);
  EXPECT_NE(scalar.find("history.csv"), std::string::npos);
  EXPECT_EQ(sweep_bytes(o, 4), scalar);
  EXPECT_EQ(sweep_bytes(o, 8), scalar);
}

// The lane run reads the metrics from the batch's arrays and fills a case's
// y and Data only where a recorder samples them (RunSettings::on_values): with
// a settling time inside the run the ride records sample too.
TEST(SweepLanes, TheRideRecordsAndTheMetricsAreTheSameWhateverTheLanes) {
  SweepOptions o = listing_sweep();
  o.c.kernel = "compiled";
  o.c.duration = 0.06;
  o.c.settle_time_s = 0.01;
  o.speeds = "6,7,8";
  o.quiet = true;
  const std::string scalar = sweep_bytes(o, 1);
  EXPECT_NE(scalar.find("\"samples\": 18"), std::string::npos);  // the ride records sampled (t in (0.01, 0.06])
  EXPECT_EQ(sweep_bytes(o, 4), scalar);
  EXPECT_EQ(sweep_bytes(o, 8), scalar);
}

// A car with the profile law (not lane ready: lanes only when asked) whose
// recorder asks the wheel-climb flag at every step (docs/metrics.md "Wheel
// climb"): its lane run copies each case's state out of the batch at every
// step, and says so once; the rows and case files are the scalar run's. The
// sprung AAR-1B wheelset started 12.2 mm off centre climbs past its 12 mm
// table within 2 ms (CliDerailment.AClimbShorterThanASampleIntervalIsCaught),
// so the flag is set in every case, not only asked.
TEST(SweepLanes, AProfileCarsWheelClimbIsTheSameWhateverTheLanesAndTheSweepSaysItCopiesEveryStep) {
  SweepOptions o;
  o.c.file = RAILCAR_ASSEMBLIES_DIR "/wheelset_aar1b.toml";
  o.c.kernel = "compiled";
  o.c.duration = 0.01;
  o.c.settle_time_s = 0.005;
  o.c.load.sets = {"initial_state.\"wheelset.lateral\"=0.0122"};
  o.speeds = "20,25,30";
  const std::string scalar = sweep_bytes(o, 1);
  EXPECT_NE(scalar.find("completed"), std::string::npos);
  EXPECT_EQ(count_of(scalar, "\"wheel_climb_at\": \"contact.left\""), 3) << "no climb: the set-up does not reach it";
  for (int lanes : {4, 8}) {
    ::testing::internal::CaptureStderr();
    const std::string in_lanes = sweep_bytes(o, lanes);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(in_lanes, scalar) << lanes << " lanes";
    if (err.find("run one at a time, not in") != std::string::npos)  // no lane kernel here: nothing copied
      GTEST_SKIP() << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("railcar: note: sweep: the cases in " + std::to_string(lanes) +
                       " lanes copy their state out of the batch at every step: the wheel-climb flag of law 'contact' "
                       "(wheel_rail_profile) is read at every step"),
              std::string::npos)
        << err;
  }
}

TEST(SweepLanes, CasesThatCannotJoinRunOnTheirOwnAndTheSweepSaysSoOnce) {
  SweepOptions o = listing_sweep();  // the generic kernel: no lane kernel
  o.c.duration = 0.02;
  const std::string scalar = sweep_bytes(o, 1);
  ::testing::internal::CaptureStderr();
  const std::string lanes = sweep_bytes(o, 4);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(lanes, scalar);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("railcar: note: sweep: the cases run one at a time, not in 4 lanes: the compiled kernel is "
                     "unavailable"), std::string::npos) << err;
}

TEST(SweepLanes, AutoTakesTheCpusLanesOnlyWhereEveryLawIsLaneReady) {
  SweepOptions o = listing_sweep();  // lanes 0: auto
  o.c.kernel = "compiled";
  o.c.duration = 0.02;
  const SweepPlan listing(o);
  ::testing::internal::CaptureStderr();
  const int w = listing.lanes();
  std::string err = ::testing::internal::GetCapturedStderr();
  if (native_lanes() == 0) {
    EXPECT_EQ(w, 1);
    EXPECT_NE(err.find("no AVX2"), std::string::npos) << err;
  } else {  // every law of the TERM car is lane ready: the register's width, nothing said
    EXPECT_EQ(w, native_lanes());
    EXPECT_EQ(err, "");
  }
  // A lateral car's creep law runs once per lane, where lanes do not pay: one at a time, said once.
  o.c.file = RAILCAR_ASSEMBLIES_DIR "/wheelset_sprung.toml";
  o.grid.vary.clear();
  const SweepPlan lateral(o);
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(lateral.lanes(), 1);
  EXPECT_EQ(lateral.lanes(), 1);
  err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("railcar: note: sweep: the cases run one at a time (--lanes auto): "), std::string::npos) << err;
  if (native_lanes() != 0) {
    EXPECT_NE(err.find("wheel_rail_creep law"), std::string::npos) << err;
  }
  // Lanes given are taken as given.
  o.lanes = 4;
  EXPECT_EQ(SweepPlan(o).lanes(), 4);
}

}  // namespace
}  // namespace railcar
