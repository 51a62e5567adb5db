#include "core/studies/sweep_grid.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "components/schema/number_format.hpp"
#include "core/util/exit_codes.hpp"
#include "core/loader/set_override.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/output/json_text.hpp"
#include "core/util/exact_number.hpp"

namespace railcar {

std::vector<std::string> split_list(const std::string& s, char sep) {
  std::vector<std::string> parts(1);
  char quote = 0;  // inside "..." or '...' (TOML strings): a separator there is text
  for (size_t k = 0; k < s.size(); ++k) {
    const char ch = s[k];
    if (quote == '"' && ch == '\\' && k + 1 < s.size()) {
      parts.back() += ch;
      parts.back() += s[++k];
      continue;
    }
    if (quote ? ch == quote : (ch == '"' || ch == '\'')) quote = quote ? 0 : ch;
    if (!quote && ch == sep) parts.emplace_back();
    else parts.back() += ch;
  }
  if (s.empty()) parts.clear();
  return parts;
}

namespace {

/// The most cases one axis may give (as --speeds).
constexpr double kMaxAxisValues = 100000;

double range_number(const std::string& s, const std::string& what) {
  const std::optional<double> v = read_exact_number(s);
  if (!v || !std::isfinite(*v)) throw BadInput(what + ": expected a number, got '" + s + "'");
  return *v;
}

/// A seed: a whole number within +-2^53, read exactly (a double would round
/// 9007199254740993 to ...992 and run another seed than the one asked for).
long long whole_number(const std::string& s, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0')
    throw BadInput(what + ": expected whole numbers, got '" + s + "'");
  if (errno == ERANGE || v > 9007199254740992LL || v < -9007199254740992LL)
    throw BadInput(what + ": " + s + " is beyond +-2^53 = 9007199254740992 (the largest exact whole number)");
  return v;
}

/// FIRST:LAST:STEP as FIRST + i STEP up to LAST inclusive (by multiplication,
/// as --speeds; the 1e-9 keeps a LAST a whole number of steps away despite
/// rounding), each value as the shortest text that reads back to it.
std::vector<std::string> range_values(const std::string& text, const std::string& what, bool whole) {
  const auto parts = split_list(text, ':');
  if (parts.size() != 3 && !(whole && parts.size() == 2))
    throw BadInput(what + ": expected FIRST:LAST:STEP" + std::string(whole ? " or FIRST:LAST" : "") + " or a list A,B,C, got '" +
                   text + "'");
  auto number = [&](const std::string& t) {
    return whole ? static_cast<double>(whole_number(t, what)) : range_number(t, what);
  };
  const double a = number(parts[0]), b = number(parts[1]);
  const double step = parts.size() == 3 ? number(parts[2]) : 1.0;
  if (!(step > 0)) throw BadInput(what + ": STEP must be above 0, got '" + parts[2] + "'");
  if (b < a) throw BadInput(what + ": LAST (" + parts[1] + ") is below FIRST (" + parts[0] + ")");
  const double n = std::floor((b - a) / step + 1e-9);
  if (n >= kMaxAxisValues) throw BadInput(what + ": more than 100000 values");
  std::vector<std::string> v;
  for (int i = 0; i <= static_cast<int>(n); ++i) {
    const double x = a + i * step;
    if (whole) {
      if (x != std::floor(x) || std::fabs(x) > 9007199254740992.0)
        throw BadInput(what + ": expected whole numbers, got " + exact(x));
      v.push_back(std::to_string(static_cast<long long>(x)));
    } else {
      v.push_back(exact(x));
    }
  }
  return v;
}

/// A range (with ':') or a comma list of texts passed on as given.
std::vector<std::string> axis_values(const std::string& text, const std::string& what, bool whole) {
  if (split_list(text, ':').size() > 1) return range_values(text, what, whole);
  std::vector<std::string> v = split_list(text, ',');
  for (const auto& x : v) {
    if (x.empty()) throw BadInput(what + ": an empty value in '" + text + "'");
    if (whole) whole_number(x, what);
  }
  if (v.empty()) throw BadInput(what + ": no value given");
  return v;
}

/// KEY=VALUES. --vary's KEY is an assembly path, read by the loader's own
/// parser and kept in its one spelling, so that parameters."MC" and
/// parameters.MC are one axis; --vary-track's is a generator parameter's name.
GridAxis parse_axis(const std::string& kv, const std::string& option, bool path) {
  GridAxis a;
  size_t eq = kv.find('=');
  if (path) {
    const DottedPath p = parse_dotted_path(kv, true);
    eq = p.ok ? p.end : std::string::npos;
    if (p.ok) a.key = dotted_path_text(p.segments);
  } else if (eq != std::string::npos) {
    a.key = kv.substr(0, eq);
  }
  if (eq == std::string::npos || eq == 0)
    throw BadInput(option + ": expected KEY=FIRST:LAST:STEP or KEY=A,B,C, got '" + kv + "'");
  a.values = axis_values(kv.substr(eq + 1), option + " " + a.key, false);
  return a;
}

/// The speed of a sweep's case is its --speeds value: a grid key that sets it would be overridden in silence.
void refuse_speed_key(const std::string& key, const std::string& where) {
  if (key == "solver.speed")
    throw BadInput(where + " solver.speed: the sweep's speeds are --speeds (each case runs at its --speeds value)");
}

bool is_name(const std::string& s) {
  if (s.empty()) return false;
  for (char ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') return false;
  return true;
}

}  // namespace

void refuse_speed_sets(const std::vector<std::string>& sets) {
  for (const auto& text : sets) {
    const DottedPath p = parse_dotted_path(text, true);
    if (p.ok) refuse_speed_key(dotted_path_text(p.segments), "--set");
  }
}

SweepGrid parse_sweep_grid(const SweepGridOptions& o) {
  SweepGrid g;
  for (const auto& kv : o.vary) {
    GridAxis a = parse_axis(kv, "--vary", true);
    refuse_speed_key(a.key, "--vary");
    for (const auto& b : g.vary)
      if (b.key == a.key) throw BadInput("--vary: '" + a.key + "' is varied twice");
    g.vary.push_back(std::move(a));
  }
  for (const auto& kv : o.vary_track) {
    GridAxis a = parse_axis(kv, "--vary-track", false);
    for (const auto& b : g.vary_track)
      if (b.key == a.key) throw BadInput("--vary-track: '" + a.key + "' is varied twice");
    if (a.key == "seed" && !o.seeds.empty()) throw BadInput("--vary-track seed and --seeds: give the seeds once");
    g.vary_track.push_back(std::move(a));
  }
  for (const auto& text : o.load_cases) {
    const size_t eq = text.find('=');
    const std::string name = text.substr(0, eq);
    if (eq == std::string::npos || !is_name(name) || text.find('=', eq + 1) == std::string::npos)
      throw BadInput("--load-case: expected NAME=PATH=VALUE (NAME of letters, digits, '_' or '-'), got '" + text + "'");
    LoadCaseSpec* c = nullptr;
    for (auto& l : g.load_cases)
      if (l.name == name) c = &l;
    const DottedPath path = parse_dotted_path(text.substr(eq + 1), true);
    if (!path.ok)
      throw BadInput("--load-case " + name + ": expected PATH=VALUE after the name, got '" + text.substr(eq + 1) + "'");
    refuse_speed_key(dotted_path_text(path.segments), "--load-case " + name + ":");
    if (!c) c = &g.load_cases.emplace_back(LoadCaseSpec{name, {}});
    c->sets.push_back(text.substr(eq + 1));  // repeated NAME: one more override of that case
  }
  if (!o.seeds.empty()) g.seeds = axis_values(o.seeds, "--seeds", true);
  return g;
}

double grid_point_count(const SweepGrid& g) {
  double n = static_cast<double>(std::max<size_t>(1, g.load_cases.size())) * static_cast<double>(std::max<size_t>(1, g.seeds.size()));
  for (const auto& a : g.vary) n *= static_cast<double>(a.values.size());
  for (const auto& a : g.vary_track) n *= static_cast<double>(a.values.size());
  return n;
}

std::vector<GridPoint> grid_points(const SweepGrid& g) {
  // Axis sizes in loop order, outermost first; an absent axis counts once.
  std::vector<size_t> sizes{std::max<size_t>(1, g.load_cases.size())};
  for (const auto& a : g.vary) sizes.push_back(a.values.size());
  for (const auto& a : g.vary_track) sizes.push_back(a.values.size());
  sizes.push_back(std::max<size_t>(1, g.seeds.size()));
  size_t total = 1;
  for (size_t s : sizes) total *= s;
  std::vector<GridPoint> points;
  points.reserve(total);
  std::vector<size_t> idx(sizes.size(), 0);
  for (size_t n = 0; n < total; ++n) {
    GridPoint p;
    size_t k = 0;
    p.load_case = idx[k++];
    for (size_t i = 0; i < g.vary.size(); ++i) p.vary.push_back(idx[k++]);
    for (size_t i = 0; i < g.vary_track.size(); ++i) p.vary_track.push_back(idx[k++]);
    p.seed = idx[k];
    p.group = n / sizes.back();
    points.push_back(std::move(p));
    for (size_t d = sizes.size(); d-- > 0;) {  // odometer, innermost axis fastest
      if (++idx[d] < sizes[d]) break;
      idx[d] = 0;
    }
  }
  return points;
}

CaseOptions point_options(const CaseOptions& base, const SweepGrid& g, const GridPoint& p) {
  CaseOptions o = base;
  if (!g.load_cases.empty())
    for (const auto& s : g.load_cases[p.load_case].sets) o.load.sets.push_back(s);
  for (size_t i = 0; i < g.vary.size(); ++i) o.load.sets.push_back(g.vary[i].key + "=" + g.vary[i].values[p.vary[i]]);
  for (size_t i = 0; i < g.vary_track.size(); ++i)
    o.load.track_params.push_back(g.vary_track[i].key + "=" + g.vary_track[i].values[p.vary_track[i]]);
  if (!g.seeds.empty()) o.load.track_params.push_back("seed=" + g.seeds[p.seed]);
  return o;
}

std::vector<std::string> grid_columns(const SweepGrid& g, bool with_seed) {
  std::vector<std::string> c;
  if (!g.load_cases.empty()) c.push_back("load_case");
  for (const auto& a : g.vary) c.push_back(a.key);
  for (const auto& a : g.vary_track) c.push_back("track." + a.key);
  if (with_seed && !g.seeds.empty()) c.push_back("seed");
  return c;
}

std::vector<std::string> grid_values(const SweepGrid& g, const GridPoint& p, bool with_seed) {
  std::vector<std::string> v;
  if (!g.load_cases.empty()) v.push_back(g.load_cases[p.load_case].name);
  for (size_t i = 0; i < g.vary.size(); ++i) v.push_back(g.vary[i].values[p.vary[i]]);
  for (size_t i = 0; i < g.vary_track.size(); ++i) v.push_back(g.vary_track[i].values[p.vary_track[i]]);
  if (with_seed && !g.seeds.empty()) v.push_back(g.seeds[p.seed]);
  return v;
}

void check_seeds_apply(const SweepGrid& g, const AssemblySpec& spec) {
  if (g.seeds.empty()) return;
  if (spec.rail.generator.empty())
    throw BadInput("--seeds: the track is the built-in [rail] type '" + spec.rail.type +
                   "', not a track generator; --seeds sets a generator's seed parameter (--track NAME or [rail] generator)");
  if (!spec.rail.generator_entry || !spec.rail.generator_entry->schema.find("seed"))
    throw BadInput("--seeds: track generator '" + spec.rail.generator + "' has no seed parameter");
}

std::string grid_json(const SweepGrid& g, const std::vector<double>& speeds) {
  auto strings = [](const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_string(v[i]);
    return s + "]";
  };
  auto axes = [&](const std::vector<GridAxis>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i)
      s += std::string(i ? ", " : "") + "{\"key\": " + json_string(v[i].key) + ", \"values\": " + strings(v[i].values) + "}";
    return s + "]";
  };
  std::string s = "{\"speeds\": [";
  for (size_t i = 0; i < speeds.size(); ++i) s += (i ? ", " : "") + exact_number(speeds[i], NumberForm::json);
  s += "], \"vary\": " + axes(g.vary) + ", \"vary_track\": " + axes(g.vary_track) + ", \"seeds\": " + strings(g.seeds) +
       ", \"load_cases\": [";
  for (size_t i = 0; i < g.load_cases.size(); ++i)
    s += std::string(i ? ", " : "") + "{\"name\": " + json_string(g.load_cases[i].name) + ", \"set\": " +
         strings(g.load_cases[i].sets) + "}";
  return s + "]}";
}

}  // namespace railcar
