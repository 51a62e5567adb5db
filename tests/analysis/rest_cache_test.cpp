// The cache of rests across processes (core/analysis/static_equilibrium.cpp,
// docs/robustness.md "Results kept across processes"): a rest read back from the cache
// folder has the bits of the solve, and a file that is not this user's alone,
// a link, or one holding another key is never used. "Another process" is
// played by emptying the cache in memory (forget_equilibria_in_memory).
#include <gtest/gtest.h>

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "core/analysis/equilibrium_key.hpp"
#include "core/analysis/static_equilibrium.hpp"
#include "core/util/file_text.hpp"
#include "core/util/private_cache.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;

/// A private cache folder of the test's own (RAILCAR_CACHE_DIR), removed after it.
class RestCache : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "railcar_rest_cache_XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
    const char* old = std::getenv("RAILCAR_CACHE_DIR");
    if (old) old_ = old;
    ::setenv("RAILCAR_CACHE_DIR", dir_.c_str(), 1);
    ::unsetenv("RAILCAR_RESULT_CACHE");
    forget_equilibria_in_memory();
  }
  void TearDown() override {
    if (old_) ::setenv("RAILCAR_CACHE_DIR", old_->c_str(), 1);
    else ::unsetenv("RAILCAR_CACHE_DIR");
    ::unsetenv("RAILCAR_RESULT_CACHE");
    forget_equilibria_in_memory();
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  /// The one rest file in the folder ("" if there is none or more than one).
  fs::path rest_file() const {
    fs::path found;
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename().string().rfind("rest-", 0) == 0) found = e.path(), ++n;
    return n == 1 ? found : fs::path();
  }
  /// The rest of `m` as another process finds it (nothing kept in memory).
  EquilibriumResult fresh_process(const Model& m) {
    forget_equilibria_in_memory();
    return static_equilibrium(m);
  }
  fs::path dir_;
  std::optional<std::string> old_;
};

/// A rest file as static_equilibrium writes it, with its result replaced by `r`.
std::string with_result(const std::string& file_text, const EquilibriumResult& r) {
  size_t n = 0;
  std::memcpy(&n, file_text.data(), sizeof n);
  return file_text.substr(0, sizeof n + n) + equilibrium_result_bytes(r);
}

void plant(const fs::path& file, const std::string& text, fs::perms mode) {
  fs::remove(file);
  write_new_file(file, text);
  fs::permissions(file, mode, fs::perm_options::replace);
}

TEST_F(RestCache, AResultsBytesReadBackAsTheSameBytesAndNothingElseReadsBack) {
  for (const char* car : {"listing_car.toml", "hopper_3d.toml"}) {
    const EquilibriumResult r = static_equilibrium(test::shipped(car));
    ASSERT_FALSE(r.connectors.empty()) << car;
    const std::string bytes = equilibrium_result_bytes(r);
    EquilibriumResult back;
    ASSERT_TRUE(equilibrium_result_from_bytes(bytes, 0, back)) << car;
    EXPECT_EQ(equilibrium_result_bytes(back), bytes) << car;
    EXPECT_EQ(back.status, r.status) << car;
    EXPECT_EQ(back.q.size(), r.q.size()) << car;
    for (size_t cut : {size_t{1}, size_t{8}, bytes.size() / 2, bytes.size() - 1}) {
      EquilibriumResult part;
      EXPECT_FALSE(equilibrium_result_from_bytes(bytes.substr(0, cut), 0, part)) << car << " cut at " << cut;
    }
    EquilibriumResult longer;
    EXPECT_FALSE(equilibrium_result_from_bytes(bytes + '\0', 0, longer)) << car;
  }
}

TEST_F(RestCache, ARestFromTheCacheFolderHasTheSolvesBits) {
  ASSERT_FALSE(code_identity().empty()) << "no build-id: the cache of rests is off, so this test would test nothing";
  const Model car = test::shipped("listing_car.toml");
  ::setenv("RAILCAR_RESULT_CACHE", "0", 1);
  const std::string solved = equilibrium_result_bytes(fresh_process(car));
  EXPECT_EQ(rest_file(), fs::path()) << "RAILCAR_RESULT_CACHE=0 wrote a rest";
  ::unsetenv("RAILCAR_RESULT_CACHE");
  const long hits = equilibrium_file_hits();
  EXPECT_EQ(equilibrium_result_bytes(fresh_process(car)), solved);  // solved and written
  EXPECT_EQ(equilibrium_file_hits(), hits);
  const fs::path file = rest_file();
  ASSERT_NE(file, fs::path());
  struct stat st {};
  ASSERT_EQ(::lstat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u) << "a rest file is this user's alone";
  EXPECT_EQ(equilibrium_result_bytes(fresh_process(car)), solved);  // read back
  EXPECT_EQ(equilibrium_file_hits(), hits + 1);
  Model stiffer = car;  // another key: solved, and kept beside the first
  stiffer.batches[0].params[0] = std::nextafter(stiffer.batches[0].params[0], 1e300);
  fresh_process(stiffer);
  EXPECT_EQ(equilibrium_file_hits(), hits + 1);
}

TEST_F(RestCache, AFileOthersCanWriteALinkOrAnotherKeyIsNeverUsed) {
  ASSERT_FALSE(code_identity().empty());
  const Model car = test::shipped("listing_car.toml");
  const EquilibriumResult truth = fresh_process(car);
  const std::string solved = equilibrium_result_bytes(truth);
  const fs::path file = rest_file();
  ASSERT_NE(file, fs::path());
  const std::string text = read_file_text(file);
  EquilibriumResult wrong = truth;
  wrong.q[0] += 1.0;
  wrong.status = "planted";
  const std::string planted = with_result(text, wrong);
  const fs::perms mine = fs::perms::owner_read | fs::perms::owner_write;

  plant(file, planted, mine);  // the control: a private file with this key is used as it is
  EXPECT_EQ(fresh_process(car).status, "planted");

  plant(file, planted, mine | fs::perms::group_write);
  EXPECT_EQ(equilibrium_result_bytes(fresh_process(car)), solved) << "a file its group can write was used";
  plant(file, planted, mine | fs::perms::others_write);
  EXPECT_EQ(equilibrium_result_bytes(fresh_process(car)), solved) << "a file others can write was used";

  const fs::path target = dir_ / "elsewhere.bin";
  plant(target, planted, mine);
  fs::remove(file);
  fs::create_symlink(target, file);
  EXPECT_EQ(equilibrium_result_bytes(fresh_process(car)), solved) << "a link was followed";

  std::string other_key = planted;
  other_key[sizeof(size_t) + 2] ^= 1;  // one bit of the key (its first line)
  plant(file, other_key, mine);
  EXPECT_EQ(equilibrium_result_bytes(fresh_process(car)), solved) << "a file holding another key was used";

  plant(file, planted.substr(0, planted.size() - 3), mine);  // a result cut short
  EXPECT_EQ(equilibrium_result_bytes(fresh_process(car)), solved);
}

}  // namespace
}  // namespace railcar
