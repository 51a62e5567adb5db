// The compiled kernel's cache (core/kernel/compiled_kernel.cpp, docs/robustness.md):
// railcar loads a library from it only if the folder is this user's and
// writable by no one else, and the library is a regular file of this user's
// that no one else can write. Otherwise another local user could plant a
// kernel-HASH.so that railcar runs. A refused cache is said on stderr and the
// run goes on with the generic kernel (exit 0, same results). The planted
// library (planted_kernel.cpp) leaves a marker file when it is loaded.
#include <gtest/gtest.h>

#include <pwd.h>
#include <unistd.h>

#include "command.hpp"

namespace railcar::cli_test {
namespace {

/// One wheelset on the rails: a kernel that compiles in a fraction of a second.
fs::path small_car(const fs::path& d) {
  const fs::path f = d / "car.toml";
  std::ofstream(f) << "[solver]\nduration = 0.01\nstart = \"initial_state\"\n[parameters]\nKR = 1.75e7\n"
                      "[[body]]\nname = \"ws\"\ntype = \"wheelset\"\nposition = [0.0, 0.0, 0.46]\n"
                      "mass = 1427.0\nroll_inertia = 850.0\n"
                      "[[connector]]\nname = \"w\"\ntype = \"wheel_rail_contact\"\na = \"ws\"\nrail = \"right\"\n"
                      "point = [0.0, -0.715, 0.0]\nstiffness = \"$KR\"\ndamping = 22500.0\n";
  return f;
}

struct Planted {
  fs::path dir, car, cache, marker, no_compiler;
  /// Runs the car with this cache; the compiler ("c++", RAILCAR_CXX) found only if `compiler`, so
  /// that a refused library is not compiled over (seconds) but falls back to the generic kernel.
  Result run(bool compiler = false) const {
    return railcar({"run", car.string(), "--quiet", "--out", (dir / "out").string(), "--force"}, dir,
                   compiler ? "/usr/bin:/bin" : no_compiler.string(),
                   {"RAILCAR_CACHE_DIR=" + cache.string(), "RAILCAR_TEST_PLANTED_MARKER=" + marker.string(),
                    "RAILCAR_CXX=c++"});
  }
  /// The cache's kernel libraries (kernel-HASH.so).
  std::vector<fs::path> libraries() const {
    std::vector<fs::path> v;
    for (const auto& e : fs::directory_iterator(cache))
      if (e.path().extension() == ".so" && e.path().filename().string().rfind("kernel-", 0) == 0) v.push_back(e.path());
    return v;
  }
};

/// A cache folder with the small car's kernel compiled by railcar, then each
/// library replaced by the planted one (its source, which railcar compares, kept).
Planted planted_cache(const std::string& test) {
  Planted p;
  p.dir = scratch(test);
  p.car = small_car(p.dir);
  p.cache = p.dir / "cache";
  p.marker = p.dir / "planted-code-ran";
  p.no_compiler = p.dir / "no-compiler";
  fs::create_directories(p.no_compiler);
  const Result first = p.run(true);
  EXPECT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(first.err, "");  // compiled and loaded: no fallback
  EXPECT_FALSE(p.libraries().empty());
  for (const fs::path& so : p.libraries()) {
    fs::remove(so);
    fs::copy_file(RAILCAR_PLANTED_KERNEL, so);
    fs::permissions(so, fs::perms::owner_all, fs::perm_options::replace);
  }
  return p;
}

void expect_not_loaded(const Planted& p, const std::string& why) {
  const Result r = p.run();
  EXPECT_EQ(r.status, 0) << r.err;  // the generic kernel ran it
  EXPECT_FALSE(fs::exists(p.marker)) << "the planted library was loaded";
  EXPECT_NE(r.err.find("railcar: warning: compiled kernel unavailable, using the generic kernel: " + why),
            std::string::npos)
      << r.err;
}

/// The test's own check, once the cache is private again: railcar loads what it holds (so the
/// planted library would have run, had the checks not stopped it).
void expect_loaded(const Planted& p) {
  const Result r = p.run();
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(p.marker)) << r.err;
}

TEST(CliKernelCache, NoLibraryIsLoadedFromAFolderOthersCanWriteOrAnotherUserOwns) {
  const Planted p = planted_cache("kernel_cache_folder");
  for (const fs::perms mode : {fs::perms::all, fs::perms::owner_all | fs::perms::group_all,
                               fs::perms::owner_all | fs::perms::others_write | fs::perms::others_exec}) {
    fs::permissions(p.cache, mode, fs::perm_options::replace);
    expect_not_loaded(p, "the cache folder '" + p.cache.string() + "' is writable by its group or by others");
  }
  fs::permissions(p.cache, fs::perms::owner_all, fs::perm_options::replace);
  if (::geteuid() == 0) {  // root can give the folder to another user
    const passwd* nobody = ::getpwnam("nobody");
    ASSERT_NE(nobody, nullptr);
    ASSERT_EQ(::chown(p.cache.c_str(), nobody->pw_uid, nobody->pw_gid), 0);
    expect_not_loaded(p, "the cache folder '" + p.cache.string() + "' is owned by uid " + std::to_string(nobody->pw_uid) +
                             ", not by this user (uid 0)");
    ASSERT_EQ(::chown(p.cache.c_str(), 0, 0), 0);
  }
  expect_loaded(p);
}

TEST(CliKernelCache, NoLibraryIsLoadedThatIsALinkOrThatOthersCanWriteOrAnotherUserOwns) {
  const Planted p = planted_cache("kernel_cache_library");
  const fs::path so = p.libraries().at(0);
  const std::string compile_again = "cannot run the compiler 'c++'";  // refused, so compiled again (no compiler here)
  fs::permissions(so, fs::perms::all, fs::perm_options::replace);
  expect_not_loaded(p, compile_again);
  fs::permissions(so, fs::perms::owner_all, fs::perm_options::replace);

  fs::rename(so, p.dir / "elsewhere.so");
  fs::create_symlink(p.dir / "elsewhere.so", so);
  expect_not_loaded(p, compile_again);
  fs::remove(so);
  fs::rename(p.dir / "elsewhere.so", so);

  if (::geteuid() == 0) {
    const passwd* nobody = ::getpwnam("nobody");
    ASSERT_NE(nobody, nullptr);
    ASSERT_EQ(::chown(so.c_str(), nobody->pw_uid, nobody->pw_gid), 0);
    expect_not_loaded(p, compile_again);
    ASSERT_EQ(::chown(so.c_str(), 0, 0), 0);
  }
  expect_loaded(p);
}

TEST(CliKernelCache, WithoutHomeThereIsNoGuessableFolderButAMessageNamingRailcarCacheDir) {
  const fs::path d = scratch("kernel_cache_no_home");
  const fs::path car = small_car(d);
  const Result r = railcar({"run", car.string(), "--quiet", "--out", (d / "out").string()}, d, "",
                           {"RAILCAR_CACHE_DIR=", "XDG_CACHE_HOME=", "HOME=", "TMPDIR=" + d.string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("railcar: warning: compiled kernel unavailable, using the generic kernel: no cache folder: "
                       "RAILCAR_CACHE_DIR, XDG_CACHE_HOME and HOME are all unset (set RAILCAR_CACHE_DIR"),
            std::string::npos)
      << r.err;
  // Nothing in the temporary folder (TMPDIR, here d) but what the test made.
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_TRUE(e.path().filename() == "car.toml" || e.path().filename() == "out" ||
                e.path().filename().string().rfind("std", 0) == 0)
        << e.path();
}

}  // namespace
}  // namespace railcar::cli_test
