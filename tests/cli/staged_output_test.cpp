// StagedOutput in process (core/output/staged_output.hpp): the swap's failures
// that the command line cannot arrange (as root, permissions do not stop a
// rename), each leaving the previous output whole and naming what is left.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

#include "core/util/exit_codes.hpp"
#include "core/output/staged_output.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& test) {
  const fs::path d = fs::path(RAILCAR_TEST_TMP) / test;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void previous_output(const fs::path& dir) {
  StagedOutput o(dir);
  o.write("summary.json", "old");
  ASSERT_TRUE(o.commit());
}

TEST(StagedOutput, WritesTheMarkerAndReplacesItsOwnOutput) {
  const fs::path d = scratch("staged_marker");
  previous_output(d / "out");
  EXPECT_TRUE(is_railcar_output(d / "out"));
  EXPECT_EQ(slurp(d / "out" / kOutputMarker), kOutputMarkerText);
  StagedOutput o(d / "out/");  // a trailing slash names the same folder
  o.write("summary.json", "new");
  EXPECT_TRUE(o.commit());
  EXPECT_EQ(slurp(d / "out/summary.json"), "new");
}

TEST(StagedOutput, ARenameThatFailsIsBadInputAndKeepsThePreviousOutput) {
  const fs::path d = scratch("staged_rename");
  previous_output(d / "out");
  // DIR.old-<pid> taken by a folder that is not railcar's (and so is not removed): the first rename fails.
  const fs::path blocker = d / ("out.old-" + std::to_string(getpid()));
  fs::create_directories(blocker / "user");
  std::ofstream(blocker / "user/file") << "keep";
  {
    StagedOutput o(d / "out");
    o.write("summary.json", "new");
    try {
      o.commit();
      ADD_FAILURE() << "commit succeeded";
    } catch (const BadInput& e) {
      EXPECT_NE(std::string(e.what()).find("cannot replace output directory"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("the new output is left in '" + o.staging().string() + "'"), std::string::npos)
          << e.what();
    }
    EXPECT_TRUE(fs::exists(o.staging() / "summary.json"));  // named as left: not removed
  }
  EXPECT_EQ(slurp(d / "out/summary.json"), "old");
  EXPECT_EQ(slurp(blocker / "user/file"), "keep");
}

TEST(StagedOutput, AVanishedStagingFolderPutsThePreviousOutputBack) {
  const fs::path d = scratch("staged_vanished");
  previous_output(d / "out");
  StagedOutput o(d / "out");
  fs::remove_all(o.staging());
  EXPECT_THROW(o.commit(), BadInput);
  EXPECT_EQ(slurp(d / "out/summary.json"), "old");
  EXPECT_FALSE(fs::exists(d / ("out.old-" + std::to_string(getpid()))));
}

TEST(StagedOutput, FoldersThatAreNotRailcarsAreRefused) {
  const fs::path d = scratch("staged_refuse");
  fs::create_directories(d / "mine");
  std::ofstream(d / "mine/notes") << "x";
  EXPECT_THROW(StagedOutput o(d / "mine"), BadInput);
  EXPECT_NO_THROW(check_replaceable(d / "mine", true));
  EXPECT_NO_THROW(check_replaceable(d / "absent", false));
  std::ofstream(d / "file") << "x";
  EXPECT_THROW(check_replaceable(d / "file", true), BadInput);
  // A marker that is a symlink (to something railcar did write) does not count.
  previous_output(d / "real");
  fs::create_directories(d / "fake");
  std::ofstream(d / "fake/notes") << "x";
  fs::create_symlink(d / "real" / kOutputMarker, d / "fake" / kOutputMarker);
  EXPECT_FALSE(is_railcar_output(d / "fake"));
  // The folder appeared, not railcar's, while the command computed: refused at commit, new output kept.
  StagedOutput late(d / "late");
  late.write("summary.json", "new");
  fs::create_directories(d / "late");
  std::ofstream(d / "late/notes") << "user";
  EXPECT_THROW(late.commit(), BadInput);
  EXPECT_EQ(slurp(d / "late/notes"), "user");
  EXPECT_TRUE(fs::exists(late.staging() / "summary.json"));
}

}  // namespace
}  // namespace railcar
