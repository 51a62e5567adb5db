// The compiled kernel (core/kernel/compiled_kernel.hpp, docs/model.md): for the
// listing, Table 4 and Table 3 cars, a car with a plugin connector, the
// corrected-physics car (continuous laws, gravity stiffness, weight on bending,
// integrated friction memory) and the constant-contact sidebearer car, under
// both numerics, on 1000 random states spanning contact open and closed and
// slider stick and slip, the generated straight-line kernel gives the generic
// kernel's results bit for bit (accelerations, slider memories, lagged
// accelerations, every force output), commit_step too, and whole runs agree
// exactly. If the compiler cannot be run, attach reports why and the generic
// kernel carries on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "core/assembler/assembler.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "car_copy.hpp"
#include "listing_map.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;

/// The same bits (so -0.0 differs from 0.0, and a NaN equals itself).
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The first index where two arrays differ in their bits, or -1.
int first_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return static_cast<int>(i);
  return -1;
}

double at(const std::vector<double>& a, int i) { return i >= 0 && i < static_cast<int>(a.size()) ? a[i] : 0.0; }

#define EXPECT_SAME_ARRAY(a, b, what)                                                                    \
  do {                                                                                                   \
    const int at_ = first_difference(a, b);                                                              \
    ASSERT_EQ(at_, -1) << what << " differs at " << at_ << ": " << at(a, at_) << " vs " << at(b, at_); \
  } while (0)

/// The listing car with one more connector, a plugin's (the hydraulic_damper
/// plugin, blowing off within the random states' velocities). A copy of the
/// file rather than an overlay: an overlay's [[connector]] would replace the
/// car's own connectors.
/// A folder of this process's own (ctest runs the tests in parallel processes).
fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("railcar_compiled_kernel_test_" + std::to_string(::getpid())) / name;
}

/// Removes this process's scratch folder at the end.
struct RemoveScratch : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratch("").parent_path(), ec);
  }
};
::testing::Environment* const kRemoveScratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

fs::path write_plugin_car() {
  const auto dir = scratch("cars");
  fs::create_directories(dir);
  const auto file = dir / "hydraulic.toml";
  testing::write_car_copy_with("listing_car.toml", file,
                               "[[connector]]\nname = \"extra_damper\"\ntype = \"hydraulic_damper\"\n"
                               "a = \"carbody\"\nb = \"bolster_lead\"\npoint = [5.945, 0.3, 0.72]\ndirection = \"vertical\"\n"
                               "c1_rebound = 50000.0\nc2_rebound = 1000.0\nblowoff_rebound = 1500.0\n"
                               "c1_compression = 40000.0\nc2_compression = 2000.0\nblowoff_compression = 2500.0\n");
  return file;
}

struct Car {
  std::string file;  // in assemblies/, or kPluginCar
  std::string numerics;
};
const char* const kPluginCar = "hydraulic";  // the listing car with a plugin connector (write_plugin_car)

void PrintTo(const Car& c, std::ostream* os) { *os << c.file << " " << c.numerics; }

std::string path_of(const std::string& file) {
  if (file != kPluginCar) return testing::assembly_path(file);
  static const fs::path written = write_plugin_car();
  return written.string();
}

LoadResult load(const Car& c) {
  LoadResult r = load_assembly(path_of(c.file));
  r.spec.solver.numerics = c.numerics;
  return r;
}

Model assemble_car(const Car& c) {
  LoadResult r = load(c);
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m) << diag.text();
  return m ? std::move(*m) : Model{};
}

class CompiledKernelBits : public ::testing::TestWithParam<Car> {};

TEST_P(CompiledKernelBits, DerivativeIsBitIdenticalOnRandomStates) {
  const Car& car = GetParam();
  const Model generic = assemble_car(car);
  ASSERT_EQ(generic.nq, 28);
  Model compiled = generic;
  std::string why;
  ASSERT_TRUE(attach_compiled_kernel(compiled, &why)) << why;
  ASSERT_TRUE(compiled.compiled_kernel);
  ASSERT_FALSE(generic.compiled_kernel);
  // The constant-contact car has pads instead of gapped sidebearers: its pads take the sidebearer checks.
  const ConnectorType side = generic.batch(ConnectorType::sidebearer).count > 0
                                 ? ConnectorType::sidebearer
                                 : ConnectorType::constant_contact_sidebearer;
  for (ConnectorType t : {ConnectorType::centreplate, side, ConnectorType::wheel_rail_contact,
                          ConnectorType::slider_friction})
    ASSERT_GT(generic.batch(t).count, 0);
  if (car.file == kPluginCar) {
    ASSERT_EQ(generic.plugin_connectors.count, 1);
  }

  Data dg(generic), dc(compiled), probe(generic);
  const int nq = generic.nq;
  int dof[28];
  for (int k = 0; k < 28; ++k) dof[k] = generic.dof(testing::listing_dofs()[k].dof);
  // As tests/framework/listing_derivative_test.cpp: spreads that open and close every gate.
  const double spread_q[28] = {5e-3, 5e-3, 1e-3, 3e-3, 5e-3, 3e-3, 5e-3, 5e-3, 5e-3, 5e-3, 3e-3, 3e-3, 5e-3, 5e-3,
                               5e-3, 5e-3, 3e-3, 3e-3, 3e-3, 3e-3, 6e-3, 6e-3, 6e-3, 6e-3, 3e-3, 3e-3, 3e-3, 3e-3};
  std::mt19937_64 rng(20260601);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const ConnectorBatch& sliders = generic.batch(ConnectorType::slider_friction);
  const int kWheel = static_cast<int>(ConnectorType::wheel_rail_contact);
  const int kSide = static_cast<int>(side);
  const int kSlider = static_cast<int>(ConnectorType::slider_friction);
  const int kCentre = static_cast<int>(ConnectorType::centreplate);
  const int kStucki = static_cast<int>(ConnectorType::stucki_damper);
  int regimes[10] = {};

  std::vector<double> y(2 * nq), yg(2 * nq), yc(2 * nq);
  for (int trial = 0; trial < 1000; ++trial) {
    for (int k = 0; k < 28; ++k) {
      y[dof[k]] = generic.q0(dof[k]) + spread_q[k] * N(rng);
      y[nq + dof[k]] = 0.05 * N(rng) * (k == 2 ? 0.3 : 1.0);
    }
    std::vector<double> rz(generic.rail_channels), rzd(generic.rail_channels);
    for (int ch = 0; ch < generic.rail_channels; ++ch) rz[ch] = 4e-3 * N(rng), rzd[ch] = 0.1 * N(rng);
    // Slider memories: about two thirds stuck, one third slipping (from each slider's coordinate).
    probe.rail_z = rz;
    probe.rail_zd = rzd;
    derivative(generic, probe, y.data(), yg.data());
    std::vector<double> slip(generic.slider_count);
    for (int i = 0; i < sliders.count; ++i)
      slip[sliders.memory[i]] = -probe.coord_x[sliders.coord[i]] + 1.5 * U(rng) * sliders.param[1][i] / sliders.param[0][i];
    std::vector<double> lag(nq);
    for (double& a : lag) a = 5.0 * N(rng);
    std::vector<double> pmem(dg.plugin_memory.size());
    for (double& a : pmem) a = N(rng);
    for (Data* d : {&dg, &dc}) {
      d->rail_z = rz;
      d->rail_zd = rzd;
      d->slip = slip;
      d->slip_trial.assign(d->slip_trial.size(), 0.0);
      d->qdd_prev = lag;
      d->plugin_memory = pmem;
    }
    std::fill(yg.begin(), yg.end(), 0.0);
    std::fill(yc.begin(), yc.end(), 1.0);
    derivative(generic, dg, y.data(), yg.data());
    derivative(compiled, dc, y.data(), yc.data());
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_SAME_ARRAY(yg, yc, "ydot");
    EXPECT_SAME_ARRAY(dg.slip, dc.slip, "slip");
    EXPECT_SAME_ARRAY(dg.slip_trial, dc.slip_trial, "slip_trial");
    EXPECT_SAME_ARRAY(dg.slip_rate, dc.slip_rate, "slip_rate");
    EXPECT_SAME_ARRAY(dg.qdd_prev, dc.qdd_prev, "qdd_prev");
    EXPECT_SAME_ARRAY(dg.plugin_memory, dc.plugin_memory, "plugin memory");
    EXPECT_SAME_ARRAY(dg.plugin_force, dc.plugin_force, "plugin force");
    for (size_t t = 0; t < dg.force.size(); ++t) EXPECT_SAME_ARRAY(dg.force[t], dc.force[t], "force of type " << t);

    // commit_step at the same state (exact numerics commits the sliders; listing: nothing).
    commit_step(generic, dg, y.data());
    commit_step(compiled, dc, y.data());
    EXPECT_SAME_ARRAY(dg.slip, dc.slip, "committed slip");
    EXPECT_SAME_ARRAY(dg.force[kSlider], dc.force[kSlider], "slider forces after commit");

    regimes[0] += dg.force[kCentre][0] > 0;
    regimes[1] += dg.force[kCentre][0] == 0;
    regimes[2] += dg.force[kSide][0] > 0;
    regimes[3] += dg.force[kSide][0] == 0;
    regimes[4] += dg.force[kWheel][0] == 0;
    regimes[5] += dg.force[kWheel][0] != 0;
    regimes[6] += std::abs(std::abs(dg.force[kSlider][0]) - sliders.param[1][0]) < 1e-6 * sliders.param[1][0];
    regimes[7] += std::abs(dg.force[kSlider][0]) < sliders.param[1][0] * (1 - 1e-6);
    if (!dg.force[kStucki].empty()) {
      regimes[8] += dg.force[kStucki][0] > 0;
      regimes[9] += dg.force[kStucki][0] == 0;
    } else {
      regimes[8] = regimes[9] = 1000;
    }
  }
  const char* what[10] = {"centreplate closed", "centreplate open", "sidebearer closed", "sidebearer open",
                          "wheel lifted",       "wheel in contact", "slider slip",       "slider stick",
                          "Stucki pushing",     "Stucki idle"};
  for (int i = 0; i < 10; ++i) EXPECT_GE(regimes[i], 20) << "too few random states with " << what[i];
}

TEST_P(CompiledKernelBits, RunGivesIdenticalYmax) {
  const Car& car = GetParam();
  const Model generic = assemble_car(car);
  Model compiled = generic;
  std::string why;
  ASSERT_TRUE(attach_compiled_kernel(compiled, &why)) << why;
  LoadResult r = load(car);
  RunSettings s;
  s.step = r.spec.solver.step;
  s.duration = 0.5;
  auto rail_g = make_rail_input(r.spec, generic);
  auto rail_c = make_rail_input(r.spec, compiled);
  const RunOutput a = run(generic, *rail_g, s);
  const RunOutput b = run(compiled, *rail_c, s);
  ASSERT_EQ(a.steps, b.steps);
  ASSERT_GT(a.steps, 1000);
  EXPECT_SAME_ARRAY(a.ymax, b.ymax, "YMAX");
  EXPECT_SAME_ARRAY(a.tmax, b.tmax, "TMAX");
  EXPECT_SAME_ARRAY(a.y, b.y, "final state");
  EXPECT_SAME_ARRAY(a.wheel_force_max, b.wheel_force_max, "wheel force maxima");
  EXPECT_SAME_ARRAY(a.wheel_force_min, b.wheel_force_min, "wheel force minima");
}

INSTANTIATE_TEST_SUITE_P(Cars, CompiledKernelBits,
                         ::testing::Values(Car{"listing_car.toml", "listing"}, Car{"listing_car.toml", "exact"},
                                           Car{"table4_car.toml", "listing"}, Car{"table4_car.toml", "exact"},
                                           Car{"table3_car.toml", "listing"}, Car{"table3_car.toml", "exact"},
                                           Car{kPluginCar, "listing"}, Car{kPluginCar, "exact"},
                                           Car{"listing_car_corrected.toml", "listing"},
                                           Car{"listing_car_corrected.toml", "exact"},
                                           Car{"listing_car_ccsb.toml", "listing"}, Car{"listing_car_ccsb.toml", "exact"}),
                         [](const auto& info) {
                           std::string n = fs::path(info.param.file).stem().string() + "_" + info.param.numerics;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

/// Sets an environment variable for the life of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

fs::path empty_cache(const std::string& name) {
  const fs::path dir = scratch("cache_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(CompiledKernelFallback, AMissingCompilerLeavesTheGenericKernelAndSaysWhy) {
  const ScopedEnv cache("RAILCAR_CACHE_DIR", empty_cache("missing").string());  // nothing cached
  const ScopedEnv cxx("RAILCAR_CXX", "/nonexistent/bin/c++");
  Model m = assemble_car({"listing_car.toml", "exact"});
  std::string why;
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(attach_compiled_kernel(m, &why));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(m.compiled_kernel);
  EXPECT_NE(why.find("/nonexistent/bin/c++"), std::string::npos) << why;
  EXPECT_NE(err.find("warning: compiled kernel unavailable, using the generic kernel"), std::string::npos) << err;
  EXPECT_NE(err.find("/nonexistent/bin/c++"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  // And the run works, on the generic kernel.
  LoadResult r = load({"listing_car.toml", "exact"});
  auto rail = make_rail_input(r.spec, m);
  RunSettings s;
  s.duration = 0.05;
  const RunOutput out = run(m, *rail, s);
  EXPECT_EQ(out.steps, 499);
  for (double v : out.y) EXPECT_TRUE(std::isfinite(v));
}

TEST(CompiledKernelFallback, AFailingCompilerIsReportedWithItsExitStatus) {
  const ScopedEnv cache("RAILCAR_CACHE_DIR", empty_cache("failing").string());
  const ScopedEnv cxx("RAILCAR_CXX", "false");
  Model m = assemble_car({"listing_car.toml", "listing"});
  std::string why;
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(attach_compiled_kernel(m, &why));
  ::testing::internal::GetCapturedStderr();
  EXPECT_NE(why.find("the compiler 'false' failed (exit status 1)"), std::string::npos) << why;
  EXPECT_FALSE(m.compiled_kernel);
  // Nothing half-written is left in the cache.
  for (const auto& e : fs::directory_iterator(scratch("cache_failing")))
    ADD_FAILURE() << "left behind: " << e.path();
}

TEST(CompiledKernelFallback, DisabledByTheEnvironment) {
  const ScopedEnv off("RAILCAR_COMPILED_KERNEL", "0");
  Model m = assemble_car({"listing_car.toml", "exact"});
  std::string why;
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(attach_compiled_kernel(m, &why));
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(why, "disabled by RAILCAR_COMPILED_KERNEL=0");
  EXPECT_FALSE(m.compiled_kernel);
}

TEST(CompiledKernelCache, TheSecondAttachLoadsTheCachedLibrary) {
  const fs::path dir = empty_cache("reuse");
  const ScopedEnv cache("RAILCAR_CACHE_DIR", dir.string());
  Model a = assemble_car({"table4_car.toml", "exact"});
  ASSERT_TRUE(attach_compiled_kernel(a));
  const std::string file = a.compiled_kernel->file;
  EXPECT_EQ(fs::path(file).parent_path(), dir);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_TRUE(e.path().extension() == ".so" || e.path().extension() == ".cpp") << e.path();
  }
  EXPECT_EQ(entries, 2);  // kernel-HASH.cpp and kernel-HASH.so, no temporaries
  // The same model again: the cached library, not compiled again.
  const auto written = fs::last_write_time(file);
  Model b = assemble_car({"table4_car.toml", "exact"});
  std::string why;
  ASSERT_TRUE(attach_compiled_kernel(b, &why)) << why;
  EXPECT_EQ(b.compiled_kernel->file, file);
  EXPECT_EQ(fs::last_write_time(file), written);
  // The generated source is deterministic and differs between numerics.
  const Model c = assemble_car({"table4_car.toml", "exact"}), l = assemble_car({"table4_car.toml", "listing"});
  EXPECT_EQ(generate_kernel_source(a), generate_kernel_source(c));
  EXPECT_NE(generate_kernel_source(c), generate_kernel_source(l));
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CompiledKernelCache, TheKernelIsBuiltForX8664V3WhereTheCpuHasItAndThePortableOneIsNot) {
  // The level is in the compile command, so in the cache key: a v3 kernel
  // and a baseline kernel are two files, and they give the same bits (no
  // contraction into FMA in either). RAILCAR_KERNEL_PORTABLE asks for the baseline.
  const fs::path dir = empty_cache("level");
  const ScopedEnv cache("RAILCAR_CACHE_DIR", dir.string());
  Model fast = assemble_car({"listing_car.toml", "exact"});
  ASSERT_TRUE(attach_compiled_kernel(fast));
  const std::string src = read_all(fs::path(fast.compiled_kernel->file).replace_extension(".cpp"));
  const std::string command = src.substr(0, src.find('\n'));
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
  __builtin_cpu_init();
  const bool v3 = __builtin_cpu_supports("x86-64-v3");
#else
  const bool v3 = false;
#endif
  EXPECT_EQ(command.find("-march=x86-64-v3") != std::string::npos, v3) << command;
  const ScopedEnv portable("RAILCAR_KERNEL_PORTABLE", "1");
  Model baseline = assemble_car({"listing_car.toml", "exact"});
  ASSERT_TRUE(attach_compiled_kernel(baseline));
  const std::string base_src = read_all(fs::path(baseline.compiled_kernel->file).replace_extension(".cpp"));
  EXPECT_EQ(base_src.substr(0, base_src.find('\n')).find("-march="), std::string::npos);
  if (v3) {
    EXPECT_NE(baseline.compiled_kernel->file, fast.compiled_kernel->file);
  }
  // Same bits on random states around Y0 (the bit-identity tests above compare
  // the default kernel with the generic one on 1000 states per car).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  Data df(fast), db(baseline);
  for (int k = 0; k < 100; ++k) {
    std::vector<double> y = initial_state(fast);
    for (double& v : y) v += jitter(rng);
    std::vector<double> ff(y.size()), fb(y.size());
    derivative(fast, df, y.data(), ff.data());
    derivative(baseline, db, y.data(), fb.data());
    ASSERT_EQ(ff, fb) << "state " << k;
  }
}

}  // namespace
}  // namespace railcar
