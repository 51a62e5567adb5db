// What `run` and `sweep` share: the options that choose an assembly and its run
// conditions, and turning them into a validated spec, an assembled Model (with
// its compiled kernel) and the rail input of one case.
#pragma once

#include "components/schema/number_format.hpp"

#include <memory>
#include <optional>
#include <string>

#include "core/assembler/model.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/rail_input.hpp"
#include "core/run/run_metrics.hpp"

// CLI11's types by declaration only: <CLI/CLI.hpp> costs 9 s of CPU per
// translation unit at -O3 and 48 s under the sanitizer preset's old -O2 -g
// (its namespace-scope validators are compiled in every file that includes it;
// docs/performance.md, "CI time"), and most files that include this header
// never touch the command line. The files that add or check options include
// <CLI/CLI.hpp> themselves.
namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace railcar {

struct CaseOptions {
  std::string file;
  std::optional<double> speed, duration, dt;  // override [solver] (after any --set)
  std::string numerics;                       // "" = the file's
  std::string kernel = "compiled";
  LoadOptions load;                           // --track, --track-param, --set
  AarCase aar = AarCase::none;                // --aar: the regime the verdict is for
  std::optional<double> settle_time_s;        // --settle-time: metrics skip t <= this; absent: kDefaultSettleTime_s
  bool unstable_step = false;                 // --allow-unstable-step: skip the stable-step check
  bool allow_long = false;                    // --allow-long: run more than kMaxSteps steps
  std::optional<double> ramp_in;              // --ramp-in: the track ramp-in [m] (ramp_in_distance)
  /// --geometry: a track geometry file (CSV or TOML, core/rail/track_geometry_file.hpp)
  /// the case runs on (core/run/curved_track.hpp, docs/curving.md "Dynamic curving"); "" = tangent track.
  std::string geometry;
};

/// Above this many RK4 steps (duration / step) a run is refused unless
/// --allow-long (docs/cli.md): 1e8 steps of the listing car take about an
/// hour, and a larger count is far more often a typo (--dt 1e-12) than a study.
inline constexpr double kMaxSteps = 1e8;

/// The metrics' settling time when --settle-time is not given [s]: past the
/// listing start's wheel lift (the file's Y0 is not at rest: ~16 ms,
/// docs/metrics.md) and a tenth of the thesis' 5 s runs, so that the headline
/// figures are the ride's, not the start's. Stated in the printed summary.
constexpr double kDefaultSettleTime_s = 0.5;

/// The settling time in force: --settle-time, else kDefaultSettleTime_s.
inline double settle_time(const CaseOptions& o) { return o.settle_time_s.value_or(kDefaultSettleTime_s); }

/// A CLI11 check: a finite number > 0 (CLI::PositiveNumber lets NaN through).
const CLI::Validator& positive_number();

/// The shortest text that reads back as `v` (std::to_chars): bounds in messages.


/// A CLI11 check: a finite number in [lo, hi] ("expected a number in [lo, hi] UNIT WHAT").
CLI::Validator number_in(double lo, double hi, const std::string& unit, const std::string& what = "");

/// A CLI11 check: a whole number in [lo, hi], checked before CLI11 converts it
/// (so that an overflow is this message, not CLI11's "Could not convert").
CLI::Validator count_in(long lo, long hi);

/// A CLI11 check of `--out DIR` (output_folder_problem, core/output/staged_output.hpp):
/// not empty, not the root, "." or "..": refused before anything is computed.
CLI::Validator output_folder();

/// The --aar word of a regime: to_string's words hyphenated ("twist and roll" -> "twist-and-roll").
std::string aar_word(AarCase c);

/// number_in with the bounds of the [solver] key `key` (components/schema/solver_schema.cpp):
/// a command-line value is held to the bounds of the file's key it overrides.
CLI::Validator solver_bounds(const std::string& key);

/// Adds ASSEMBLY.toml and the run-condition options to `cmd` (`--speed` only if with_speed).
void add_case_options(CLI::App& cmd, CaseOptions& o, bool with_speed);

/// Adds `--geometry FILE` (CaseOptions::geometry) to `cmd`: the commands that run a case in time (run, sweep).
void add_geometry_option(CLI::App& cmd, CaseOptions& o);

struct LoadedCase {
  AssemblySpec spec;
  std::unique_ptr<Model> model;
  std::string kernel;  // the kernel in use: "compiled", or "generic" (asked for, or the fallback)
  std::vector<std::string> source_files;  // LoadResult::source_files
};

/// Loads, applies the overrides, assembles and attaches the kernel. Throws
/// BadInput with the loader's or assembler's diagnostics.
LoadedCase load_case(const CaseOptions& o);

/// The rail input of `spec` on `m` (on m's track geometry, if it has one:
/// core/run/curved_track.hpp); throws BadInput (messages start with the
/// generator key's file:line:col).
std::unique_ptr<RailInput> make_case_rail(const AssemblySpec& spec, const Model& m, std::optional<double> ramp_in);

/// Whether a case starting at rest rests on the rail heights under its wheels
/// at t = 0 (issue #17): [solver] start = "rest", no ramp-in
/// (ramp_in_distance(spec, ramp_in) == 0) and a track that is not flat. With a
/// ramp-in every rail is 0 at t = 0 and the rest is the level-track one.
bool rests_on_track(const AssemblySpec& spec, std::optional<double> ramp_in);

/// The case's starting model: model_at_start(m, spec.solver.start), on the rail
/// heights that a fresh rail input of `spec` (its speed) gives each wheel at
/// t = 0 when rests_on_track, else on level track. Throws BadInput naming the
/// file when there is no rest or the rail cannot be made.
Model case_model_at_start(const AssemblySpec& spec, const Model& m, std::optional<double> ramp_in);

/// "listing_random", "harmonic", "flat" or "generator NAME".
std::string rail_name(const AssemblySpec& spec);

}  // namespace railcar
