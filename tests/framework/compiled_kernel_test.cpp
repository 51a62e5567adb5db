// The compiled kernel (core/kernel/compiled_kernel.hpp, docs/model.md): for
// every shipped assembly (every .toml in assemblies/, found at run time), a car
// with a plugin connector and a car with one instance of every connector type
// in the type list (components/connectors/connector_list.hpp, iterated, so a new
// type is covered without touching this file), under both numerics, on random
// states spanning contact open and closed and friction stick and slip, the
// generated straight-line kernel gives the generic kernel's results bit for bit
// (accelerations, friction memories, lagged accelerations, every force output),
// commit_step too, and whole runs agree exactly. If the compiler cannot be run,
// attach reports why and the generic kernel carries on.
#include <gtest/gtest.h>
#include <sys/wait.h>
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
#include <span>
#include <sstream>

#include "core/assembler/assembler.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/kernel/lane_batch.hpp"
#include "core/run/lane_run.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "core/run/run_metrics.hpp"
#include "car_copy.hpp"
#include "listing_map.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;

/// The same bits (so -0.0 differs from 0.0, and a NaN equals itself).
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The first index where two arrays differ in their bits, or -1.
int first_difference(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) return 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return static_cast<int>(i);
  return -1;
}

double at(std::span<const double> a, int i) { return i >= 0 && i < static_cast<int>(a.size()) ? a[i] : 0.0; }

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

/// A value for a schema parameter that exercises the law on the random states
/// below (|d| ~ 7 mm, |v| ~ 0.07 m/s): stiffnesses whose forces reach the
/// friction capacities, gaps inside the spread, a friction ratio that slips.
double exercising_value(const ParameterSpec& p) {
  double v = 1.0;
  if (p.unit == "N/m") v = 2e6;
  else if (p.unit == "N s/m") v = 2e4;
  else if (p.unit == "N") v = 5e3;
  else if (p.unit == "m") v = 2e-3;
  else if (p.unit == "m/s") v = 0.03;
  else if (p.unit == "1") v = 0.3;
  else if (p.unit == "N/m^2") v = 1e9;
  else if (p.unit == "rad" && p.max <= 0.5) v = 2e-4;  // an angular clearance (warp_stop) inside the states' yaw spread
  v = std::min(std::max(v, p.min), p.max);
  return v;
}

/// The listing car with one more connector of every type in the type list that
/// has one axis or a vertical-and-lateral pair (carbody on the lead bolster,
/// between the centreplate and the sidebearer), its parameters from
/// exercising_value: every law the list has, whatever the shipped cars use.
fs::path write_every_type_car() {
  const auto dir = scratch("cars");
  fs::create_directories(dir);
  const auto file = dir / "every_type.toml";
  std::ostringstream extra;
  for (const ConnectorTypeInfo& t : connector_types()) {
    const ComponentSchema& s = t.schema();
    if (s.axes == ConnectorAxes::vertical_to_rail) continue;  // the car's wheels are on its rails already
    // A law with a yaw row acts 1 m above the carbody's axis, where its torsion
    // yaws the point (neither end has a rigid yaw freedom).
    const bool yaw = std::find(t.row_axes.begin(), t.row_axes.end(), RowAxis::yaw) != t.row_axes.end();
    extra << "[[connector]]\nname = \"every_" << t.name << "\"\ntype = \"" << t.name
          << "\"\na = \"carbody\"\nb = \"bolster_lead\"\npoint = [5.945, 0.4, " << (yaw ? "1.72" : "0.72") << "]\n";
    if (s.axes == ConnectorAxes::vertical_or_lateral) extra << "direction = \"vertical\"\n";
    for (const ParameterSpec& p : s.parameters) extra << p.key << " = " << exercising_value(p) << "\n";
    // Files a law tabulates (the profile contact law): the analytical pair, fast to tabulate.
    for (const TextSpec& x : s.texts)
      extra << x.key << " = \"" << testing::assembly_path(x.key.find("rail") != std::string::npos
                                                               ? "profiles/knife_edge_rail.csv"
                                                               : "profiles/conical_wheel.csv")
            << "\"\n";
  }
  testing::write_car_copy_with("listing_car.toml", file, extra.str());
  return file;
}

struct Car {
  std::string file;  // in assemblies/, or kPluginCar, kEveryTypeCar
  std::string numerics;
};
const char* const kPluginCar = "hydraulic";     // the listing car with a plugin connector (write_plugin_car)
const char* const kEveryTypeCar = "every_type";  // ... with every connector type (write_every_type_car)

void PrintTo(const Car& c, std::ostream* os) { *os << c.file << " " << c.numerics; }

std::string path_of(const std::string& file) {
  if (file == kPluginCar) {
    static const fs::path written = write_plugin_car();
    return written.string();
  }
  if (file == kEveryTypeCar) {
    static const fs::path written = write_every_type_car();
    return written.string();
  }
  return testing::assembly_path(file);
}

/// Every shipped car file, both numerics, and the two written cars.
std::vector<Car> every_car() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(RAILCAR_ASSEMBLIES_DIR))
    if (e.path().extension() == ".toml") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  files.push_back(kPluginCar);
  files.push_back(kEveryTypeCar);
  std::vector<Car> cars;
  for (const auto& f : files)
    for (const char* n : {"listing", "exact"}) cars.push_back({f, n});
  return cars;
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
  ASSERT_GT(generic.nq, 0);
  Model compiled = generic;
  std::string why;
  ASSERT_TRUE(attach_compiled_kernel(compiled, &why)) << why;
  ASSERT_TRUE(compiled.compiled_kernel);
  ASSERT_FALSE(generic.compiled_kernel);
  if (car.file == kPluginCar) {
    ASSERT_EQ(generic.plugin_connectors.count, 1);
  }
  if (car.file == kEveryTypeCar) {
    // A law that carries its wheel whole (wheel_rail_elastic) cannot sit beside the listing car's wheel
    // contacts (the assembler refuses it); its bits are the every-assembly cars' (wheelset_elastic_cone,
    // hopper_3d_elastic).
    for (const ConnectorBatch& b : generic.batches) {
      if (!connector_info(b.type).whole_wheel) {
        EXPECT_GT(b.count, 0) << connector_info(b.type).name;
      }
    }
  }

  Data dg(generic), dc(compiled), probe(generic);
  const int nq = generic.nq;
  std::mt19937_64 rng(20260601);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const std::vector<FrictionElement> friction = friction_elements(generic);
  // Per type, instance 0: how often its row 0 pushes and how often it is idle
  // (a gated law: open and closed; a friction law: slipping and sticking).
  const int ntypes = static_cast<int>(generic.batches.size());
  std::vector<int> active(ntypes, 0), idle(ntypes, 0);

  // The lateral rail channels (a car with lateral laws on its axles): their
  // own stream, so the other draws are those of the cars without them.
  std::mt19937_64 lateral_rng(20261224);
  std::normal_distribution<double> NL(0.0, 1.0);
  std::vector<double> y(2 * nq), yg(2 * nq), yc(2 * nq);
  const int trials = 500;
  for (int trial = 0; trial < trials; ++trial) {
    // Positions about the initial state by ~5 mm or ~5 mrad, rates ~0.05 m/s
    // (as tests/framework/listing_derivative_test.cpp: enough to open and close every gate).
    for (int k = 0; k < nq; ++k) {
      y[k] = generic.q0(k) + 5e-3 * N(rng);
      y[nq + k] = 0.05 * N(rng);
    }
    std::vector<double> rz(generic.rail_channels), rzd(generic.rail_channels);
    for (int ch = 0; ch < generic.rail_channels; ++ch) rz[ch] = 4e-3 * N(rng), rzd[ch] = 0.1 * N(rng);
    // Friction memories: about two thirds stuck, one third slipping (from each element's coordinate).
    std::vector<double> ry(probe.rail_y.size()), ryd(probe.rail_y.size());
    for (size_t ch = 0; ch < ry.size(); ++ch) ry[ch] = 4e-3 * NL(lateral_rng), ryd[ch] = 0.1 * NL(lateral_rng);
    probe.rail_z = rz;
    probe.rail_zd = rzd;
    probe.rail_y = ry;
    probe.rail_yd = ryd;
    derivative(generic, probe, y.data(), yg.data());
    std::vector<double> slip(generic.slider_count);
    for (const FrictionElement& f : friction) {
      const double* p = generic.batch(f.type).p(f.index);
      const double d = probe.coord_x[f.coord];
      slip[f.slot] = -d + 1.5 * U(rng) * connector_info(f.type).capacity(p, d) / p[0];
    }
    std::vector<double> lag(nq);
    for (double& a : lag) a = 5.0 * N(rng);
    std::vector<double> pmem(dg.plugin_memory.size());
    for (double& a : pmem) a = N(rng);
    for (Data* d : {&dg, &dc}) {
      d->rail_z = rz;
      d->rail_zd = rzd;
      d->rail_y = ry;
      d->rail_yd = ryd;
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
    for (size_t t = 0; t < dg.force.size(); ++t)
      EXPECT_SAME_ARRAY(dg.force[t], dc.force[t], "force of " << connector_types()[t].name);

    // commit_step at the same state (exact numerics commits the friction memories; listing: nothing).
    commit_step(generic, dg, y.data());
    commit_step(compiled, dc, y.data());
    EXPECT_SAME_ARRAY(dg.slip, dc.slip, "committed slip");
    for (size_t t = 0; t < dg.force.size(); ++t)
      EXPECT_SAME_ARRAY(dg.force[t], dc.force[t], "force of " << connector_types()[t].name << " after commit");

    for (int t = 0; t < ntypes; ++t) {
      const ConnectorBatch& b = generic.batches[t];
      if (b.count == 0) continue;
      const double F = dg.force[t][0];
      if (connector_info(b.type).memory_slots > 0) {
        const double cap = connector_info(b.type).capacity(b.p(0), dg.coord_x[b.coord[0]]);
        (std::abs(std::abs(F) - cap) <= 1e-6 * cap ? active : idle)[t] += 1;  // slipping at capacity / sticking
      } else {
        (F != 0.0 ? active : idle)[t] += 1;
      }
    }
  }
  // Both regimes of every law are reached in the car that has them all (the
  // shipped cars' own parameters leave some gaps shut on these states).
  if (car.file == kEveryTypeCar) {
    for (int t = 0; t < ntypes; ++t) {
      const ConnectorTypeInfo& info = connector_types()[t];
      if (!info.gated && info.memory_slots == 0) continue;  // no regimes to reach
      EXPECT_GE(active[t], 20) << info.name << ": too few random states where it acts";
      EXPECT_GE(idle[t], 20) << info.name << ": too few random states where it is open or sticks";
    }
  }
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

INSTANTIATE_TEST_SUITE_P(Cars, CompiledKernelBits, ::testing::ValuesIn(every_car()),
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
  // Nothing half-written is left in the cache (the law headers' folder is complete: written before the compiler runs).
  for (const auto& e : fs::directory_iterator(scratch("cache_failing")))
    if (e.path().filename().string().rfind("laws-", 0) != 0) ADD_FAILURE() << "left behind: " << e.path();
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
    const bool laws = e.path().filename().string().rfind("laws-", 0) == 0 && fs::is_directory(e.path());
    EXPECT_TRUE(e.path().extension() == ".so" || e.path().extension() == ".cpp" || laws) << e.path();
  }
  EXPECT_EQ(entries, 3);  // kernel-HASH.cpp, kernel-HASH.so and the law headers' folder, no temporaries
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

namespace railcar {
namespace {

TEST(CompiledKernelCache, AFiftyValueSweepOfAStiffnessCompilesOnceAndReadsEachValue) {
  // The kernel is keyed by the layout: parameter values are read from the
  // Model at run time, so 50 values of KCENV (the four centreplate edges'
  // vertical stiffness, through the file's [parameters] and --set, as
  // `railcar sweep` applies them) share one
  // kernel, compiled once, and each model's kernel still gives that model's
  // generic results bit for bit.
  const ScopedEnv cache("RAILCAR_CACHE_DIR", empty_cache("sweep50").string());
  const int before = compiled_kernel_compilations();
  std::vector<double> y;
  for (int k = 0; k < 50; ++k) {
    LoadOptions o;
    o.sets = {"parameters.KCENV=" + std::to_string(3.0e7 + 2.0e5 * k)};
    LoadResult r = load_assembly(testing::assembly_path("listing_car.toml"), o);
    ASSERT_TRUE(r.ok()) << r.diagnostics.text();
    Diagnostics diag;
    auto m = assemble(r.spec, diag);
    ASSERT_TRUE(m) << diag.text();
    Model compiled = *m;
    std::string why;
    ASSERT_TRUE(attach_compiled_kernel(compiled, &why)) << why;
    if (y.empty()) {
      y = initial_state(*m);
      for (size_t i = 0; i < y.size(); ++i) y[i] += 1e-3 * std::sin(1.0 + static_cast<double>(i));
    }
    Data dg(*m), dc(compiled);
    std::vector<double> fg(y.size()), fc(y.size());
    derivative(*m, dg, y.data(), fg.data());
    derivative(compiled, dc, y.data(), fc.data());
    ASSERT_EQ(fg, fc) << "value " << k;
  }
  EXPECT_EQ(compiled_kernel_compilations() - before, 1);
  int kernels = 0;
  for (const auto& e : fs::directory_iterator(scratch("cache_sweep50"))) kernels += e.path().extension() == ".so";
  EXPECT_EQ(kernels, 1);
}

TEST(CompiledKernelCache, TwoProcessesAtOnceCompileOnce) {
  // Two processes (the MPI ranks of a node, core/studies/mpi_sweep.hpp) wanting
  // the same kernel from an empty cache at the same moment: one compiles (a
  // few seconds), the other waits on the cache's lock and loads its library.
  const fs::path dir = empty_cache("two_processes");
  const ScopedEnv cache("RAILCAR_CACHE_DIR", dir.string());
  Model parent = assemble_car({"listing_car.toml", "exact"});
  Model child_model = assemble_car({"listing_car.toml", "exact"});
  const int before = compiled_kernel_compilations();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // the child: its compilations as its exit status (99: none attached)
    const bool ok = attach_compiled_kernel(child_model);
    _exit(ok ? compiled_kernel_compilations() - before : 99);
  }
  ASSERT_TRUE(attach_compiled_kernel(parent));
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const int child = WEXITSTATUS(status);
  ASSERT_NE(child, 99);
  EXPECT_EQ(compiled_kernel_compilations() - before + child, 1);  // both attached, one compiled
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    EXPECT_NE(e.path().extension(), ".lock") << e.path();
  }
  EXPECT_EQ(entries, 3);  // kernel-HASH.cpp, kernel-HASH.so, the law headers' folder
}

TEST(CompiledKernelCache, TheCacheKeepsAtMostItsBoundOfKernels) {
  // Four layouts (two cars x two numerics) into a cache bounded at 2: the two
  // least recently used are removed, the newest two stay.
  const fs::path dir = empty_cache("bound");
  const ScopedEnv cache("RAILCAR_CACHE_DIR", dir.string());
  const ScopedEnv bound("RAILCAR_CACHE_MAX_KERNELS", "2");
  for (const Car& c : {Car{"listing_car.toml", "listing"}, Car{"listing_car.toml", "exact"},
                       Car{"table4_car.toml", "listing"}, Car{"table4_car.toml", "exact"}}) {
    Model m = assemble_car(c);
    ASSERT_TRUE(attach_compiled_kernel(m));
  }
  int libraries = 0, sources = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    libraries += e.path().extension() == ".so";
    sources += e.path().extension() == ".cpp";
  }
  EXPECT_EQ(libraries, 2);
  EXPECT_EQ(sources, 2);
}

// ---- The lane kernel (compile_lane_kernel, core/kernel/lane_batch.hpp): W
// cases of one layout in one call, each lane with its own parameter values
// (each lane's copy of the car, its values scaled by up to 20 %), state, rail
// inputs, memories and lag, so that lanes take different branches in one
// call; every lane's results are its scalar compiled kernel's bits.

/// The car with every value the kernel reads scaled by 1 + 0.2 u (u in [-1, 1)):
/// another case of the same layout.
Model scaled_case(const Model& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Model c = m;
  for (ConnectorBatch& b : c.batches)
    for (double& p : b.params) p *= 1.0 + 0.2 * U(rng);
  KernelLayout& L = c.kernel;
  for (std::vector<double>* a : {&L.gravity, &L.body_coef, &L.lag_coef, &L.diag_inv, &L.dense_inv})
    for (double& v : *a) v *= 1.0 + 0.2 * U(rng);
  for (double& p : c.plugin_connectors.params) p *= 1.0 + 0.2 * U(rng);
  return c;
}

/// Random inputs for one case (as DerivativeIsBitIdenticalOnRandomStates): a
/// state about q0, rail inputs, friction memories two thirds stuck, a lag and
/// plugin memories, in y and d.
void random_case(const Model& m, Data& d, std::vector<double>& y, std::mt19937_64& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const int nq = m.nq;
  y.resize(2 * nq);
  for (int k = 0; k < nq; ++k) {
    y[k] = m.q0(k) + 5e-3 * N(rng);
    y[nq + k] = 0.05 * N(rng);
  }
  for (int ch = 0; ch < m.rail_channels; ++ch) d.rail_z[ch] = 4e-3 * N(rng), d.rail_zd[ch] = 0.1 * N(rng);
  Data probe(m);
  probe.rail_z = d.rail_z;
  probe.rail_zd = d.rail_zd;
  std::vector<double> ydot(2 * nq);
  derivative(m, probe, y.data(), ydot.data());
  for (const FrictionElement& f : friction_elements(m)) {
    const double* p = m.batch(f.type).p(f.index);
    const double x = probe.coord_x[f.coord];
    d.slip[f.slot] = -x + 1.5 * U(rng) * connector_info(f.type).capacity(p, x) / p[0];
  }
  std::fill(d.slip_trial.begin(), d.slip_trial.end(), 0.0);
  for (double& a : d.qdd_prev) a = 5.0 * N(rng);
  for (double& a : d.plugin_memory) a = N(rng);
}

/// Lane l's arrays after a lane call against the scalar Data of its case.
void expect_lane_is_scalar(const LaneBatch& batch, int l, const Data& scalar, const std::vector<double>& yd_lanes,
                           const std::vector<double>& yd_scalar, const char* when) {
  Data lane(batch.model(l));
  batch.scatter(l, lane);
  std::vector<double> yd(yd_scalar.size());
  for (size_t i = 0; i < yd.size(); ++i) yd[i] = yd_lanes[i * batch.lanes() + l];
  SCOPED_TRACE(std::string(when) + ", lane " + std::to_string(l));
  if (!yd.empty()) EXPECT_SAME_ARRAY(yd, yd_scalar, "ydot");
  EXPECT_SAME_ARRAY(lane.slip, scalar.slip, "slip");
  EXPECT_SAME_ARRAY(lane.slip_trial, scalar.slip_trial, "slip_trial");
  EXPECT_SAME_ARRAY(lane.slip_rate, scalar.slip_rate, "slip_rate");
  EXPECT_SAME_ARRAY(lane.qdd_prev, scalar.qdd_prev, "qdd_prev");
  EXPECT_SAME_ARRAY(lane.plugin_memory, scalar.plugin_memory, "plugin memory");
  EXPECT_SAME_ARRAY(lane.plugin_force, scalar.plugin_force, "plugin force");
  EXPECT_SAME_ARRAY(lane.force.all(), scalar.force.all(), "connector forces");
}

/// `trials` lane calls of a W-lane kernel of `car`, each lane against its scalar compiled kernel.
/// Returns, per type, how many calls had lanes on both sides of its row 0's branch.
/// interleaved: each lane its own values (scaled_case); shared: one constant
/// pack for every lane (the lanes are copies of the car; they differ in their
/// states, rails, memories and lags).
std::vector<int> check_lanes(const Car& car, int W, int trials,
                             LaneConstants constants = LaneConstants::interleaved) {
  Model base = assemble_car(car);
  std::string why;
  EXPECT_TRUE(attach_compiled_kernel(base, &why)) << why;
  const std::shared_ptr<const LaneKernel> kernel = compile_lane_kernel(base, W, &why, constants);
  EXPECT_TRUE(kernel) << why;
  std::vector<int> mixed(base.batches.size(), 0);
  if (!kernel) return mixed;
  EXPECT_EQ(kernel->lanes, W);
  EXPECT_EQ(kernel->constants, constants);
  std::mt19937_64 rng(20261224 + W);
  std::vector<Model> cases;
  cases.push_back(base);
  for (int l = 1; l < W; ++l) cases.push_back(constants == LaneConstants::shared ? base : scaled_case(base, rng));
  std::vector<const Model*> models;
  for (const Model& c : cases) {
    EXPECT_EQ(lane_mismatch(base, c), "");
    models.push_back(&c);
  }
  EXPECT_EQ(lane_constants_of(models), constants);
  LaneBatch batch(kernel, models);
  const int n = 2 * base.nq;
  std::vector<Data> scalar;
  for (const Model& c : cases) scalar.emplace_back(c);
  std::vector<std::vector<double>> y(W), yd(W, std::vector<double>(n));
  std::vector<double> y_lanes(static_cast<size_t>(n) * W), yd_lanes(y_lanes.size());
  for (int trial = 0; trial < trials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    for (int l = 0; l < W; ++l) {
      random_case(cases[l], scalar[l], y[l], rng);
      batch.gather(l, scalar[l]);
      for (int i = 0; i < n; ++i) y_lanes[static_cast<size_t>(i) * W + l] = y[l][i];
    }
    std::fill(yd_lanes.begin(), yd_lanes.end(), 1.0);
    batch.derivative(y_lanes.data(), yd_lanes.data());
    std::vector<std::vector<double>> memory_in(W);
    for (int l = 0; l < W; ++l) {
      EXPECT_EQ(batch.failed_connector(l), -1);
      memory_in[l] = scalar[l].slip;
      derivative(cases[l], scalar[l], y[l].data(), yd[l].data());
      expect_lane_is_scalar(batch, l, scalar[l], yd_lanes, yd[l], "derivative");
    }
    // Per type, instance 0's branch in each lane: a gate pushing or open, a
    // friction memory slipping (this evaluation moved it) or stuck.
    for (size_t t = 0; t < base.batches.size(); ++t) {
      const ConnectorBatch& b = base.batches[t];
      if (b.count == 0) continue;
      const ConnectorTypeInfo& info = connector_info(b.type);
      int acting = 0;
      for (int l = 0; l < W; ++l) {
        if (info.memory_slots > 0 && !info.integrated(b.law[0])) {
          const std::vector<double>& out = base.numerics == Numerics::listing ? scalar[l].slip : scalar[l].slip_trial;
          acting += !same(out[b.memory[0]], memory_in[l][b.memory[0]]);
        } else {
          acting += scalar[l].force[t][0] != 0.0;
        }
      }
      mixed[t] += acting > 0 && acting < W;
    }
    batch.commit(y_lanes.data());
    for (int l = 0; l < W; ++l) {
      commit_step(cases[l], scalar[l], y[l].data());
      expect_lane_is_scalar(batch, l, scalar[l], {}, {}, "commit");
    }
    if (::testing::Test::HasFatalFailure()) return mixed;
  }
  return mixed;
}

class LaneKernelBits : public ::testing::TestWithParam<Car> {};

TEST_P(LaneKernelBits, EachLaneIsItsScalarCaseBitForBit) {
  const Car& car = GetParam();
  // The every-type car's count is a coverage requirement (below): its 60 random
  // states gave some gated laws only 2 mixed calls once the lateral truck's and
  // the profile law's types joined the car (they draw from the same stream), so
  // it is given more states; the requirement itself is unchanged.
  const std::vector<int> mixed = check_lanes(car, 4, car.file == kEveryTypeCar ? 240 : 60);
  if (car.file == kEveryTypeCar) {
    // In one call, lanes on both sides of every law's branch (contact open
    // and closed, stick and slip).
    for (size_t t = 0; t < mixed.size(); ++t) {
      const ConnectorTypeInfo& info = connector_types()[t];
      if (!info.gated && info.memory_slots == 0) continue;
      EXPECT_GE(mixed[t], 3) << info.name << ": too few calls whose lanes took different branches";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cars, LaneKernelBits, ::testing::ValuesIn(every_car()), [](const auto& info) {
  std::string n = fs::path(info.param.file).stem().string() + "_" + info.param.numerics;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

// Three more compilations only (each a few seconds): both numerics and both
// written cars at 8 lanes between them, and the portable kernel once.
TEST(LaneKernelWidths, EightLanesAndThePortableKernelToo) {
  check_lanes({kEveryTypeCar, "exact"}, 8, 20);
  check_lanes({kPluginCar, "listing"}, 8, 20);
  const ScopedEnv portable("RAILCAR_KERNEL_PORTABLE", "1");
  check_lanes({kEveryTypeCar, "exact"}, 4, 20);
}

// One constant pack for every lane (LaneConstants::shared, the Monte Carlo's
// batches): two more compilations, every connector type in both numerics and
// both widths between them, each lane against its scalar kernel as above, with
// lanes on both sides of every gated and friction law's branch.
TEST(LaneKernelWidths, OneSharedConstantPackGivesEachLaneItsScalarBits) {
  for (const auto& [car, W] : {std::pair<Car, int>{{kEveryTypeCar, "exact"}, 8}, {{kEveryTypeCar, "listing"}, 4}}) {
    SCOPED_TRACE(car.numerics + ", " + std::to_string(W) + " lanes");
    const std::vector<int> mixed = check_lanes(car, W, 240, LaneConstants::shared);
    for (size_t t = 0; t < mixed.size(); ++t) {
      const ConnectorTypeInfo& info = connector_types()[t];
      if (!info.gated && info.memory_slots == 0) continue;
      EXPECT_GE(mixed[t], 3) << info.name << ": too few calls whose lanes took different branches";
    }
  }
}

// Shared constants only where every lane's pack is the same bits: a value
// scaled, or a zero's sign flipped, makes the lanes interleaved, and a batch
// of a shared kernel refuses lanes whose packs differ.
TEST(LaneKernelWidths, SharedConstantsOnlyWhereEveryLanesPackIsTheSameBits) {
  Model base = assemble_car({kEveryTypeCar, "exact"});
  Model other = base, signed_zero = base;
  other.batches[0].params.at(0) *= 1.01;
  std::vector<double>& g = signed_zero.kernel.gravity;
  const auto zero = std::find(g.begin(), g.end(), 0.0);
  ASSERT_NE(zero, g.end()) << "the car has no zero gravity term to flip";
  *zero = -*zero;
  EXPECT_EQ(lane_constants_of({&base, &base, &base}), LaneConstants::shared);
  EXPECT_EQ(lane_constants_of({&base}), LaneConstants::shared);
  EXPECT_EQ(lane_constants_of({&base, &other}), LaneConstants::interleaved);
  EXPECT_EQ(lane_constants_of({&base, &base, &signed_zero}), LaneConstants::interleaved);
  std::string why;
  ASSERT_TRUE(attach_compiled_kernel(base, &why)) << why;
  const auto kernel = compile_lane_kernel(base, 8, &why, LaneConstants::shared);  // OneSharedConstantPack's
  ASSERT_TRUE(kernel) << why;
  EXPECT_THROW(LaneBatch(kernel, {&base, &other}), std::logic_error);
}

TEST(LaneKernelWidths, ADifferentLayoutCannotJoin) {
  const Model a = assemble_car({"listing_car.toml", "exact"});
  const Model b = assemble_car({"listing_car.toml", "listing"});
  const Model c = assemble_car({"table4_car.toml", "exact"});
  EXPECT_EQ(lane_mismatch(a, a), "");
  EXPECT_EQ(lane_mismatch(b, c), "its layout is not the batch's");
  EXPECT_EQ(lane_mismatch(a, c), "its layout is not the batch's");
}

// ---- Lane runs (core/run/lane_run.hpp): each case's whole run, in a batch,
// is its scalar run bit for bit, whatever the other lanes do: one with other
// values, one shorter, one that fails on its bounds, one whose plugin law throws.

/// What a run shows its observer, every 7 steps: t, y, every force, the
/// memories, the lag and the rail inputs (all that the lane run's one-pass
/// scatter and the rail sampling put into each case's Data).
struct Trace {
  std::vector<double> seen;
  StepObserver observer() {
    return [this](double t, const std::vector<double>& y, const Data& d) {
      seen.push_back(t);
      seen.insert(seen.end(), y.begin(), y.end());
      seen.insert(seen.end(), d.force.all().begin(), d.force.all().end());
      for (const std::vector<double>* a : {&d.slip, &d.slip_trial, &d.slip_rate, &d.qdd_prev, &d.plugin_force,
                                           &d.plugin_memory, &d.rail_z, &d.rail_zd, &d.rail_y, &d.rail_yd})
        seen.insert(seen.end(), a->begin(), a->end());
    };
  }
};

void expect_same_output(const RunOutput& a, const RunOutput& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_TRUE(same(a.t_end, b.t_end));
  EXPECT_EQ(a.failed_state, b.failed_state);
  EXPECT_SAME_ARRAY(a.ymax, b.ymax, "YMAX");
  EXPECT_SAME_ARRAY(a.tmax, b.tmax, "TMAX");
  EXPECT_SAME_ARRAY(a.y, b.y, "final state");
  EXPECT_SAME_ARRAY(a.wheel_force_max, b.wheel_force_max, "wheel force maxima");
  EXPECT_SAME_ARRAY(a.wheel_force_min, b.wheel_force_min, "wheel force minima");
}

/// Every summary metric and named text the same (the numbers bit for bit).
void expect_same_metrics(const MetricsSummary& a, const MetricsSummary& b) {
  const auto fa = flat_metrics(a), fb = flat_metrics(b);
  ASSERT_EQ(fa.size(), fb.size());
  for (size_t i = 0; i < fa.size(); ++i) {
    EXPECT_EQ(fa[i].first, fb[i].first);
    EXPECT_TRUE(same(fa[i].second, fb[i].second)) << fa[i].first << ": " << fa[i].second << " against " << fb[i].second;
  }
  EXPECT_EQ(metrics_texts(a), metrics_texts(b));
}

/// A plugin law standing in for the damper: F = -1000 v, throwing once
/// |v| 1e5 exceeds its first parameter (so a lane with a small one throws).
double throwing_damper(const double* p, double, double v, double*) {
  if (std::abs(v) * 1e5 > p[0]) throw std::runtime_error("too fast for this damper");
  return -1000.0 * v;
}

/// W lanes of `car` against their scalar runs; with `throwing`, lane 1's plugin law throws.
/// shared: the lanes are copies of the car, on one constant pack.
/// tracks: lane l's rail from the car loaded with tracks[l] (empty: the car's own).
void check_lane_runs(const Car& car, int W, bool throwing, LaneConstants constants = LaneConstants::interleaved,
                     const std::vector<LoadOptions>& tracks = {}) {
  Model base = assemble_car(car);
  if (throwing) {
    ASSERT_EQ(base.plugin_connectors.count, 1);
    base.plugin_connectors.force[0] = &throwing_damper;
  }
  std::string why;
  ASSERT_TRUE(attach_compiled_kernel(base, &why)) << why;
  const auto kernel = compile_lane_kernel(base, W, &why, constants);
  ASSERT_TRUE(kernel) << why;
  LoadResult r = load(car);
  std::mt19937_64 rng(7);
  std::vector<Model> models;
  models.push_back(base);
  for (int l = 1; l < W; ++l) {
    models.push_back(base);
    if (constants == LaneConstants::interleaved)
      for (ConnectorBatch& b : models.back().batches)
        for (double& p : b.params) p *= 1.0 + 0.02 * std::uniform_real_distribution<double>(-1, 1)(rng);
  }
  if (throwing) models[1].plugin_connectors.params[0] = 1.0;
  std::vector<RunSettings> settings(W);
  // Each lane's summary metrics (RunSettings::metrics: in a lane run one
  // LaneMetrics for the batch), each lane with its own settling time.
  std::vector<RunMetrics> metrics_scalar, metrics_lane;
  for (int l = 0; l < W; ++l) {
    settings[l].step = r.spec.solver.step;
    settings[l].duration = 0.3;
    settings[l].every = 7;
    MetricsOptions mo;
    mo.carbodies = carbody_names(r.spec);
    mo.settle_time_s = 0.01 * l;
    metrics_scalar.emplace_back(models[l], mo);
    metrics_lane.emplace_back(models[l], mo);
  }
  settings[2 % W].duration = 0.1;           // finishes first
  settings[3 % W].max_displacement = 1e-4;  // fails on its bound
  std::vector<std::unique_ptr<RailInput>> rails_scalar, rails_lane;
  std::vector<Trace> trace_scalar(W), trace_lane(W);
  std::vector<LaneCase> cases;
  for (int l = 0; l < W; ++l) {
    LoadResult rl = tracks.empty() ? load(car) : load_assembly(path_of(car.file), tracks[l]);
    ASSERT_TRUE(rl.ok()) << rl.diagnostics.text();
    rl.spec.solver.numerics = car.numerics;
    rails_scalar.push_back(make_rail_input(rl.spec, models[l]));
    rails_lane.push_back(make_rail_input(rl.spec, models[l]));
    cases.push_back({&models[l], rails_lane[l].get(), settings[l], trace_lane[l].observer()});
    cases.back().settings.metrics = &metrics_lane[l];
  }
  const std::vector<LaneCaseEnd> ends = run_lanes(kernel, cases);
  ASSERT_EQ(ends.size(), static_cast<size_t>(W));
  for (int l = 0; l < W; ++l) {
    SCOPED_TRACE("lane " + std::to_string(l));
    std::string thrown;
    RunOutput scalar;
    RunSettings scalar_settings = settings[l];
    scalar_settings.metrics = &metrics_scalar[l];
    try {
      scalar = run(models[l], *rails_scalar[l], scalar_settings, trace_scalar[l].observer());
    } catch (const std::exception& e) {
      thrown = e.what();
    }
    expect_same_metrics(metrics_lane[l].summary(), metrics_scalar[l].summary());
    if (l == 0) {
      EXPECT_GT(metrics_lane[l].summary().steps, 0);
    }
    if (!thrown.empty()) {
      ASSERT_TRUE(ends[l].error);
      try {
        std::rethrow_exception(ends[l].error);
      } catch (const std::exception& e) {
        EXPECT_EQ(std::string(e.what()), thrown);
      }
    } else {
      ASSERT_FALSE(ends[l].error);
      expect_same_output(ends[l].output, scalar);
    }
    EXPECT_SAME_ARRAY(trace_lane[l].seen, trace_scalar[l].seen, "what the observer saw");
    if (l == 1 && throwing) {
      EXPECT_NE(thrown.find("too fast for this damper"), std::string::npos) << thrown;
    }
    if (l == 3) {
      EXPECT_EQ(ends[l].output.status, RunStatus::failed);
    }
    if (l == 0) {
      EXPECT_EQ(ends[l].output.status, RunStatus::completed);
    }
  }
}

TEST(LaneRuns, EachCaseIsItsScalarRunListingNumerics) { check_lane_runs({"listing_car.toml", "listing"}, 4, false); }
TEST(LaneRuns, EachCaseIsItsScalarRunExactEveryType) { check_lane_runs({kEveryTypeCar, "exact"}, 8, false); }
TEST(LaneRuns, EachCaseIsItsScalarRunIntegratedSliderMemories) {
  check_lane_runs({"listing_car_corrected.toml", "exact"}, 4, false);
}
// On one constant pack the lanes are one car: they differ in how long they
// run and in their bounds (lane 3 fails on its own), each its scalar run.
TEST(LaneRuns, EachCaseIsItsScalarRunOnSharedConstants) {
  check_lane_runs({kEveryTypeCar, "exact"}, 8, false, LaneConstants::shared);
}
TEST(LaneRuns, APluginLawThatThrowsEndsOnlyItsCase) { check_lane_runs({kPluginCar, "exact"}, 4, true); }

/// fra_psd, seeds 1 .. W, a 1 km period (a cheap table; the lanes' rails all differ).
std::vector<LoadOptions> fra_psd_seeds(int W) {
  std::vector<LoadOptions> o(W);
  for (int l = 0; l < W; ++l) {
    o[l].track = "fra_psd";
    o[l].track_params = {"seed=" + std::to_string(l + 1), "repeat_length=1000"};
  }
  return o;
}

/// fra_psd, one seed at W speeds 6, 6.5, ... m/s (a Monte Carlo's batch: the
/// lanes share the track, not its distances, and their windows differ).
std::vector<LoadOptions> fra_psd_speeds(int W) {
  std::vector<LoadOptions> o(W);
  for (int l = 0; l < W; ++l) {
    o[l].track = "fra_psd";
    o[l].track_params = {"seed=3", "repeat_length=1000"};
    o[l].sets = {"solver.speed=" + std::to_string(6.0 + 0.5 * l)};
  }
  return o;
}

// On a generator's track every lane's rails come from the lane-wide update
// (ProfileRail::update_lanes, straight into the batch), each lane on its own seed.
TEST(LaneRuns, EachCaseIsItsScalarRunOnAGeneratorTrack) {
  check_lane_runs({"listing_car.toml", "listing"}, 4, false, LaneConstants::interleaved, fra_psd_seeds(4));
}
TEST(LaneRuns, EachCaseIsItsScalarRunOnAGeneratorTrackEightLanes) {
  check_lane_runs({"listing_car.toml", "listing"}, 8, false, LaneConstants::shared, fra_psd_seeds(8));
}
// The lanes' profiles sampled in one call (RailProfile::sample_lanes, fra_psd's
// one pass through the widest window) on one seed at eight speeds.
TEST(LaneRuns, EachCaseIsItsScalarRunOnOneSeedAtEightSpeeds) {
  check_lane_runs({"listing_car.toml", "listing"}, 8, false, LaneConstants::shared, fra_psd_speeds(8));
}

/// ProfileRail::update_lanes against each lane's own update (heights, rates
/// and, on a car with lateral channels, positions and their rates): the same
/// bits, lanes left out of `active` untouched.
void check_profile_rail_lanes(const std::string& file, std::vector<LoadOptions> tracks) {
  const int W = static_cast<int>(tracks.size());
  std::vector<std::unique_ptr<RailInput>> lane, own;
  std::vector<Model> models;
  for (int l = 0; l < W; ++l) {
    LoadResult r = load_assembly(path_of(file), tracks[l]);
    ASSERT_TRUE(r.ok()) << r.diagnostics.text();
    Diagnostics diag;
    auto m = assemble(r.spec, diag);
    ASSERT_TRUE(m) << diag.text();
    models.push_back(std::move(*m));
    lane.push_back(make_rail_input(r.spec, models.back()));
    own.push_back(make_rail_input(r.spec, models.back()));
  }
  const int C = models[0].rail_channels;
  const bool lateral = models[0].lateral_rail;
  ASSERT_GT(C, 0);
  std::vector<RailInput*> inputs;
  for (auto& r : lane) inputs.push_back(r.get());
  std::vector<double> z(static_cast<size_t>(C) * W, -7.0), zd = z, y = z, yd = z;
  const LaneRails out{W, z.data(), zd.data(), lateral ? y.data() : nullptr, lateral ? yd.data() : nullptr};
  std::vector<std::exception_ptr> error(W);
  std::vector<double> oz(C), ozd(C), oy(C), oyd(C);
  for (int step = 0; step < 5; ++step) {
    std::vector<double> t(W);
    for (int l = 0; l < W; ++l) t[l] = 0.0137 * (step + 1) * (l + 1);
    unsigned active = (1u << W) - 1u;
    if (step == 3) active &= ~2u;  // lane 1 sits this one out
    const unsigned asked = active;
    std::fill(z.begin(), z.end(), -7.0);
    ASSERT_TRUE(inputs[0]->update_lanes(inputs.data(), t.data(), active, out, error.data()));
    EXPECT_EQ(active, asked);
    for (int l = 0; l < W; ++l) {
      SCOPED_TRACE("step " + std::to_string(step) + ", lane " + std::to_string(l));
      EXPECT_FALSE(error[l]);
      if (!(asked >> l & 1u)) {
        for (int c = 0; c < C; ++c) EXPECT_EQ(z[static_cast<size_t>(c) * W + l], -7.0);
        continue;
      }
      if (lateral) own[l]->update_with_lateral(t[l], false, oz.data(), ozd.data(), oy.data(), oyd.data(), C);
      else own[l]->update(t[l], false, oz.data(), ozd.data());
      for (int c = 0; c < C; ++c) {
        const size_t j = static_cast<size_t>(c) * W + l;
        EXPECT_TRUE(same(z[j], oz[c]) && same(zd[j], ozd[c])) << "channel " << c;
        if (lateral) {
          EXPECT_TRUE(same(y[j], oy[c]) && same(yd[j], oyd[c])) << "lateral channel " << c;
        }
      }
    }
  }
  if (lateral) {  // the lateral track is there: some lateral position is not zero
    bool moved = false;
    for (double v : y) moved = moved || (v != 0.0 && v != -7.0);
    EXPECT_TRUE(moved);
  }
}

TEST(LaneRails, ProfileRailLanesAreEachLanesUpdate) { check_profile_rail_lanes("listing_car.toml", fra_psd_seeds(4)); }
TEST(LaneRails, ProfileRailLanesOnOneSeedAtSeveralSpeedsAreEachLanesUpdate) {
  check_profile_rail_lanes("listing_car.toml", fra_psd_speeds(5));
}
// The lane form keeps what it needs of each lane's input from call to call
// (ProfileRail's lane plan) only while the lanes' inputs are those of the
// last call: one input called first with two sets of other lanes in turn
// (seeds 1-4, then seeds 1 and 5-7 at other speeds, then the first set again,
// lane 2 out) gives each lane its own input's bits every time.
TEST(LaneRails, ProfileRailLanesFollowTheirInputsFromCallToCall) {
  const int W = 4;
  std::vector<LoadOptions> first = fra_psd_seeds(W), second = fra_psd_seeds(2 * W);
  second.erase(second.begin() + 1, second.begin() + W);  // seed 1, then seeds 5 .. 7
  for (int l = 1; l < W; ++l) second[l].sets = {"solver.speed=" + std::to_string(5.0 + l)};
  std::vector<Model> models;
  models.reserve(2 * W);
  std::vector<std::unique_ptr<RailInput>> inputs, own;
  for (const std::vector<LoadOptions>* set : {&first, &second})
    for (const LoadOptions& o : *set) {
      LoadResult r = load_assembly(path_of("listing_car.toml"), o);
      ASSERT_TRUE(r.ok()) << r.diagnostics.text();
      Diagnostics diag;
      auto m = assemble(r.spec, diag);
      ASSERT_TRUE(m) << diag.text();
      models.push_back(std::move(*m));
      inputs.push_back(make_rail_input(r.spec, models.back()));
      own.push_back(make_rail_input(r.spec, models.back()));
    }
  const int C = models[0].rail_channels;
  // Lane 0 is the first set's lane 0 in both calls (the same object: its plan is the one kept).
  const std::vector<int> sets[3] = {{0, 1, 2, 3}, {0, 5, 6, 7}, {0, 1, 2, 3}};
  std::vector<double> z(static_cast<size_t>(C) * W), zd = z, oz(C), ozd(C);
  std::vector<std::exception_ptr> error(W);
  for (int call = 0; call < 3; ++call) {
    std::vector<RailInput*> lanes;
    for (int k : sets[call]) lanes.push_back(inputs[k].get());
    const double t[W] = {0.21 + 0.1 * call, 0.33, 0.47 + 0.05 * call, 0.52};
    unsigned active = call == 2 ? 0b1011u : 0b1111u;
    const unsigned asked = active;
    std::fill(z.begin(), z.end(), -7.0);
    ASSERT_TRUE(lanes[0]->update_lanes(lanes.data(), t, active, {W, z.data(), zd.data(), nullptr, nullptr},
                                       error.data()));
    EXPECT_EQ(active, asked);
    for (int l = 0; l < W; ++l) {
      SCOPED_TRACE("call " + std::to_string(call) + ", lane " + std::to_string(l));
      if (!(asked >> l & 1u)) {
        for (int c = 0; c < C; ++c) EXPECT_EQ(z[static_cast<size_t>(c) * W + l], -7.0);
        continue;
      }
      own[sets[call][l]]->update(t[l], false, oz.data(), ozd.data());
      for (int c = 0; c < C; ++c) {
        const size_t j = static_cast<size_t>(c) * W + l;
        EXPECT_TRUE(same(z[j], oz[c]) && same(zd[j], ozd[c])) << "channel " << c;
      }
    }
  }
}
// Level rails (the per-lane-step benchmark's): every active lane's channels,
// lateral ones too, 0 as update_with_lateral's; a lane left out untouched.
TEST(LaneRails, FlatRailLanesAreEachLanesUpdate) {
  const int W = 4, C = 8;
  std::vector<FlatRail> flat(W, FlatRail(C));
  std::vector<RailInput*> inputs;
  for (FlatRail& f : flat) inputs.push_back(&f);
  std::vector<double> z(C * W, -7.0), zd = z, y = z, yd = z;
  std::vector<std::exception_ptr> error(W);
  const double t[W] = {0.1, 0.2, 0.3, 0.4};
  unsigned active = 0b1101u;
  ASSERT_TRUE(inputs[0]->update_lanes(inputs.data(), t, active, {W, z.data(), zd.data(), y.data(), yd.data()},
                                      error.data()));
  EXPECT_EQ(active, 0b1101u);
  std::vector<double> oz(C, -7.0), ozd = oz, oy = oz, oyd = oz;
  flat[0].update_with_lateral(0.1, false, oz.data(), ozd.data(), oy.data(), oyd.data(), C);
  for (int l = 0; l < W; ++l)
    for (int c = 0; c < C; ++c) {
      const int j = c * W + l;
      if (l == 1) {
        EXPECT_TRUE(z[j] == -7.0 && zd[j] == -7.0 && y[j] == -7.0 && yd[j] == -7.0) << "lane 1, channel " << c;
      } else {
        EXPECT_TRUE(same(z[j], oz[c]) && same(zd[j], ozd[c]) && same(y[j], oy[c]) && same(yd[j], oyd[c]))
            << "lane " << l << ", channel " << c;
      }
    }
}
TEST(LaneRails, ProfileRailLanesAreEachLanesUpdateWithLateralChannels) {
  std::vector<LoadOptions> o(3);
  for (int l = 0; l < 3; ++l) o[l].track_params = {"seed=" + std::to_string(l + 1), "repeat_length=1000"};
  check_profile_rail_lanes("hopper_3d_fra4_alignment.toml", o);
}

}  // namespace
}  // namespace railcar
