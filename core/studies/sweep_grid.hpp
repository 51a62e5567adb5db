// The grid of `railcar sweep` beyond speed (docs/cli.md, "railcar sweep"):
// --vary KEY=VALUES (any assembly key, applied as a --set), --vary-track
// KEY=VALUES (a track generator parameter, applied as a --track-param),
// --seeds (the generator's `seed` parameter) and --load-case NAME=KEY=VALUE
// (named sets of --set overrides). Every point is a set of overrides appended
// to the sweep's own, so a case is exactly `railcar run` with those options.
#pragma once

#include <string>
#include <vector>

#include "core/case/case_options.hpp"

namespace railcar {

/// One varied key and its values, as text (a range's values written by exact(),
/// which reads back to the same double).
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

struct LoadCaseSpec {
  std::string name;
  std::vector<std::string> sets;  // PATH=VALUE, as --set takes them
};

struct SweepGridOptions {
  std::vector<std::string> vary, vary_track, load_cases;  // one per occurrence
  std::string seeds;                                       // "" = none
};

struct SweepGrid {
  std::vector<GridAxis> vary;        // --vary, in the order given
  std::vector<GridAxis> vary_track;  // --vary-track
  std::vector<LoadCaseSpec> load_cases;  // empty: none
  std::vector<std::string> seeds;        // empty: none
  bool empty() const { return vary.empty() && vary_track.empty() && load_cases.empty() && seeds.empty(); }
};

/// `s` split at each `sep` outside TOML quotes ("a,b" or 'a,b' is one part);
/// a leading or trailing separator gives an empty part (the caller refuses it).
std::vector<std::string> split_list(const std::string& s, char sep);

/// Refuses (BadInput) a --set of the sweep that sets solver.speed, which each case's --speeds value overrides.
void refuse_speed_sets(const std::vector<std::string>& sets);

/// Parses the options; throws BadInput naming the option and what was expected.
SweepGrid parse_sweep_grid(const SweepGridOptions& o);

/// One point of the grid with its seed (not its speed): indices into the axes.
struct GridPoint {
  size_t load_case = 0;          // into load_cases (0 if none)
  std::vector<size_t> vary;      // one index per --vary axis
  std::vector<size_t> vary_track;
  size_t seed = 0;               // into seeds (0 if none)
  size_t group = 0;              // the point without its seed (sweep-stats.csv's row)
};

/// How many points grid_points() gives (a double: the product cannot overflow
/// before it is checked against the case limit).
double grid_point_count(const SweepGrid& g);

/// Every point: load case outermost, then the --vary axes in order, then
/// --vary-track, the seed innermost (so a group's seeds are consecutive).
std::vector<GridPoint> grid_points(const SweepGrid& g);

/// The sweep's options with the point's overrides appended: --set the load
/// case's then the --vary values; --track-param the --vary-track values then
/// seed=S. Later overrides win, as for repeated --set.
CaseOptions point_options(const CaseOptions& base, const SweepGrid& g, const GridPoint& p);

/// The column names the grid adds to sweep.csv after speed_m_s: load_case,
/// each --vary key, track.KEY for each --vary-track, seed (those given).
std::vector<std::string> grid_columns(const SweepGrid& g, bool with_seed);

/// The point's values in grid_columns() order.
std::vector<std::string> grid_values(const SweepGrid& g, const GridPoint& p, bool with_seed);

/// --seeds needs a track generator with a `seed` parameter: throws BadInput
/// naming the generator (or the [rail] type) otherwise.
void check_seeds_apply(const SweepGrid& g, const AssemblySpec& spec);

/// summary.json's "grid" record (JSON object text).
std::string grid_json(const SweepGrid& g, const std::vector<double>& speeds);

}  // namespace railcar
