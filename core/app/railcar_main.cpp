// railcar run ASSEMBLY.toml [--speed m/s] [--duration s] [--dt s]
//             [--numerics listing|exact] [--out DIR]
//             [--track NAME] [--track-param key=value]... [--kernel compiled|generic]
// --kernel compiled (the default) compiles the model's force kernel at run time
// and falls back to the generic kernel if that fails (docs/model.md).
// --track selects a plugin track generator (replacing the file's [rail]);
// --track-param sets one of its parameters (docs/plugins.md).
// Loads and assembles the car, runs it on the assembly's rail input, writes
// DIR/ymax.csv (index,name,ymax,tmax) and DIR/history.csv (every 100 steps).
// A hand parser for now; the command-line issue replaces it.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/analysis/rest_start.hpp"
#include "core/app/modes_command.hpp"
#include "core/assembler/assembler.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"

namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "usage: railcar run ASSEMBLY.toml [--speed m/s] [--duration s] [--dt s] [--numerics listing|exact] [--out DIR]\n"
    "                  [--track NAME] [--track-param key=value]... [--kernel compiled|generic]\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double positive(const std::string& what, const std::string& s) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v) || !(v > 0)) throw UsageError(what + ": expected a positive number, got '" + s + "'");
  return v;
}

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

/// The short human summary: run conditions, carbody roll and bounce, the peak
/// wheel/rail force over its static value, wall time.
void print_summary(const std::string& file, const railcar::AssemblySpec& spec, const railcar::Model& m,
                   const railcar::RunOutput& res) {
  const std::string rail_name = spec.rail.generator.empty() ? spec.rail.type : "generator " + spec.rail.generator;
  std::printf("railcar: %s, %d DOFs, %s numerics, rail %s\n", file.c_str(), m.nq, spec.solver.numerics.c_str(),
              rail_name.c_str());
  std::printf("  speed %g m/s, step %g s, duration %g s (%ld steps)\n", spec.solver.speed, spec.solver.step,
              spec.solver.duration, res.steps);
  const int roll = m.dof("carbody.roll"), bounce = m.dof("carbody.vertical");
  if (roll >= 0)
    std::printf("  max carbody roll        %+.5f rad (%+.3f deg) at t = %.4f s\n", res.ymax[roll],
                res.ymax[roll] * 180.0 / 3.14159265358979323846, res.tmax[roll]);
  if (bounce >= 0)
    std::printf("  max carbody bounce      %+.5f m from the initial state at t = %.4f s\n", res.ymax[bounce],
                res.tmax[bounce]);
  const auto& names = m.batch(railcar::ConnectorType::wheel_rail_contact).names;
  if (!names.empty()) {
    const double static_load = railcar::total_weight(m) / static_cast<double>(names.size());
    size_t k = 0;
    for (size_t i = 1; i < names.size(); ++i)
      if (res.wheel_force_max[i] > res.wheel_force_max[k]) k = i;
    std::printf("  peak wheel/rail force   %.3f x static (%.1f kN at %s; static %.1f kN = total weight / %zu)\n",
                res.wheel_force_max[k] / static_load, res.wheel_force_max[k] / 1e3, names[k].c_str(),
                static_load / 1e3, names.size());
  }
  std::printf("  wall time               %.3f s\n", res.wall_seconds);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "modes") return railcar::modes_command({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "equilibrium") return railcar::equilibrium_command({args.begin() + 1, args.end()});
  try {
    if (args.size() < 2 || args[0] != "run") throw UsageError("expected 'run ASSEMBLY.toml', 'modes ASSEMBLY.toml' or 'equilibrium ASSEMBLY.toml'");
    const std::string file = args[1];
    std::string out_dir, numerics, kernel = "compiled";
    double speed = 0, duration = 0, dt = 0;
    railcar::LoadOptions load_options;
    for (size_t i = 2; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto next = [&]() {
        if (i + 1 >= args.size()) throw UsageError(a + ": missing value");
        return args[++i];
      };
      if (a == "--speed") speed = positive(a, next());
      else if (a == "--duration") duration = positive(a, next());
      else if (a == "--dt") dt = positive(a, next());
      else if (a == "--out") out_dir = next();
      else if (a == "--track") load_options.track = next();
      else if (a == "--track-param") load_options.track_params.push_back(next());
      else if (a == "--numerics") {
        numerics = next();
        if (numerics != "listing" && numerics != "exact") throw UsageError("--numerics: expected listing or exact");
      } else if (a == "--kernel") {
        kernel = next();
        if (kernel != "compiled" && kernel != "generic") throw UsageError("--kernel: expected compiled or generic");
      } else throw UsageError("unknown option '" + a + "'");
    }

    railcar::LoadResult loaded = railcar::load_assembly(file, load_options);
    if (!loaded.ok()) {
      std::fputs(loaded.diagnostics.text().c_str(), stderr);
      return 2;
    }
    railcar::AssemblySpec& spec = loaded.spec;
    if (speed > 0) spec.solver.speed = speed;
    if (duration > 0) spec.solver.duration = duration;
    if (dt > 0) spec.solver.step = dt;
    if (!numerics.empty()) spec.solver.numerics = numerics;
    railcar::Diagnostics diag;
    auto model = railcar::assemble(spec, diag);
    if (!model) {
      std::fputs(diag.text().c_str(), stderr);
      return 2;
    }
    *model = railcar::model_at_start(*model, spec.solver.start);  // [solver] start (core/analysis/rest_start.hpp)
    if (kernel == "compiled") railcar::attach_compiled_kernel(*model);  // warns and keeps the generic one on failure
    const railcar::Model& m = *model;
    std::unique_ptr<railcar::RailInput> rail;
    if (spec.rail.generator.empty()) {
      rail = railcar::make_rail_input(spec, m);
    } else {
      try {  // its messages start with the generator key's file:line:col
        rail = railcar::make_rail_input(spec, m);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
      }
    }

    const std::vector<std::string> names = railcar::state_names(m);
    std::ostringstream hist;
    hist << "t";
    for (const auto& n : names) hist << ',' << n;
    for (const auto& n : m.batch(railcar::ConnectorType::wheel_rail_contact).names) hist << ',' << n;
    for (const auto& n : m.batch(railcar::ConnectorType::sidebearer).names) hist << ',' << n;
    hist << '\n';
    railcar::RunSettings s;
    s.step = spec.solver.step;
    s.duration = spec.solver.duration;
    const railcar::RunOutput res = railcar::run(m, *rail, s, [&](double t, const std::vector<double>& y, const railcar::Data& d) {
      hist << g17(t);
      for (double v : y) hist << ',' << g17(v);
      for (int t2 : {static_cast<int>(railcar::ConnectorType::wheel_rail_contact), static_cast<int>(railcar::ConnectorType::sidebearer)})
        for (double f : d.force[t2]) hist << ',' << g17(f);
      hist << '\n';
    });
    for (double v : res.y)
      if (!std::isfinite(v)) throw std::runtime_error("the run produced a non-finite state (NaN or Inf)");

    if (!out_dir.empty()) {
      fs::create_directories(out_dir);
      std::ostringstream ymax;
      ymax << "index,name,ymax,tmax\n";
      for (size_t i = 0; i < names.size(); ++i)
        ymax << (i + 1) << ',' << names[i] << ',' << g17(res.ymax[i]) << ',' << g17(res.tmax[i]) << '\n';
      write_atomically(fs::path(out_dir) / "ymax.csv", ymax.str());
      write_atomically(fs::path(out_dir) / "history.csv", hist.str());
    }
    print_summary(file, spec, m, res);
    if (!out_dir.empty())
      std::printf("  wrote %s and %s\n", (fs::path(out_dir) / "ymax.csv").c_str(),
                  (fs::path(out_dir) / "history.csv").c_str());
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "railcar: error: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railcar: error: %s\n", e.what());
    return 1;
  }
}
