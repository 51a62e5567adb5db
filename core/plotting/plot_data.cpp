#include "core/plotting/plot_data.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#include "components/connectors/declared_meaning.hpp"
#include "core/util/exit_codes.hpp"
#include "core/output/csv_header.hpp"
#include "core/util/exact_number.hpp"
#include "core/plotting/history_channels.hpp"

namespace railcar {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') f.back() += '"', ++i;
    else if (ch == '"') quoted = !quoted;
    else if (ch == ',' && !quoted) f.emplace_back();
    else if (ch == '\r' && i + 1 == line.size()) break;  // CRLF files
    else f.back() += ch;
  }
  return f;
}

/// A whole field as a finite number, else NaN (text, empty, "nan", "inf").
double number(const std::string& f) {
  const std::optional<double> v = read_exact_number(f);
  return v && std::isfinite(*v) ? *v : kNaN;
}

std::string safe_name(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_' ? ch : '_';
  return out;
}

bool matches(const std::string& pattern, const std::string& name) { return fnmatch(pattern.c_str(), name.c_str(), 0) == 0; }

void need_rows(const CsvTable& t, const std::string& file, const std::string& label) {
  if (t.header.size() < 2 || t.rows.empty())
    throw BadInput(file + " of '" + label + "' has no data rows (an empty or unfinished run?): nothing to plot");
}

std::string bracketed(const std::string& unit) { return unit.empty() ? std::string() : " [" + unit + "]"; }

/// The column index by name (without its unit), or npos.
size_t find_column(const CsvTable& t, const std::string& name) {
  for (size_t c = 0; c < t.header.size(); ++c)
    if (split_csv_header(t.header[c]).name == name) return c;
  return std::string::npos;
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? sep : "") + parts[i];
  return s;
}

std::string labels_of(const std::vector<PlotInput>& in, bool (*has)(const PlotInput&)) {
  std::vector<std::string> l;
  for (const auto& i : in)
    if (has(i)) l.push_back(i.label);
  return join(l, ", ");
}

bool has_history(const PlotInput& i) { return !i.history.header.empty(); }
bool has_sweep(const PlotInput& i) { return !i.sweep.header.empty(); }

/// The last component of a dotted key ("truck.lead.parameters.FRICTV" -> "FRICTV"): legends stay short.
std::string short_key(const std::string& key) {
  const size_t dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// sweep.csv: speed, the grid point's columns, status, the numbers, reason.
struct SweepColumns {
  size_t speed = 0, status = 0;
  std::vector<size_t> grid;     // between speed and status
  std::vector<size_t> numbers;  // after status, without reason
};

SweepColumns sweep_columns(const CsvTable& t, const std::string& label) {
  SweepColumns s;
  s.status = find_column(t, "status");
  const std::string speed = split_csv_header(t.header[0]).name;
  if (s.status == std::string::npos || (speed != "speed" && speed != "speed_m_s"))
    throw BadInput("sweep.csv of '" + label + "' is not a railcar sweep table (expected 'speed [m/s]', the grid's columns, "
                   "'status', ...; got '" + t.header[0] + "', ...)");
  for (size_t c = 1; c < s.status; ++c) s.grid.push_back(c);
  for (size_t c = s.status + 1; c < t.header.size(); ++c)
    if (split_csv_header(t.header[c]).name != "reason") s.numbers.push_back(c);
  return s;
}

/// The key metrics a sweep figure shows by default (the unsigned headlines of docs/metrics.md).
const std::vector<std::string>& key_metrics() {
  static const std::vector<std::string> k = {"metrics.roll_abs_max_deg",  "metrics.roll_p2p_deg",
                                             "metrics.bounce_p2p_m",      "metrics.wheel_load_ratio_min",
                                             "metrics.wheel_load_ratio_max", "metrics.wheel_lift_time_s"};
  return k;
}

/// The metric names (without units) a sweep figure draws, in order, with their units.
std::vector<std::pair<std::string, std::string>> sweep_panels(const std::vector<PlotInput>& in,
                                                              const std::vector<std::string>& patterns) {
  std::vector<std::pair<std::string, std::string>> all;  // every numeric column of every input, first seen first
  for (const auto& i : in) {
    if (!has_sweep(i)) continue;
    for (size_t c : sweep_columns(i.sweep, i.label).numbers) {
      const CsvHeaderField f = split_csv_header(i.sweep.header[c]);
      if (std::none_of(all.begin(), all.end(), [&](const auto& a) { return a.first == f.name; }))
        all.emplace_back(f.name, f.unit);
    }
  }
  std::vector<std::pair<std::string, std::string>> out;
  if (patterns.empty()) {
    for (const auto& k : key_metrics())
      for (const auto& a : all)
        if (a.first == k) out.push_back(a);
    if (!out.empty()) return out;
    // A table without the key metrics (not a sweep of this version): its car-level numbers.
    for (const auto& a : all) {
      const std::string& n = a.first;
      const bool bookkeeping = n == "steps" || n == "t_end_s" || n == "aar_pass" || n == "metrics.steps" ||
                               n == "metrics.time_s" || n == "metrics.settle_time_s" || n.ends_with("time_s");
      const bool per_connector = n.rfind("metrics." + metric_name(MetricRole::wheel_load, "."), 0) == 0 ||
                                 n.rfind("metrics." + metric_name(MetricRole::contact_time, "."), 0) == 0 ||
                                 n.rfind("metrics.carbody.", 0) == 0;
      if (!bookkeeping && !per_connector) out.push_back(a);
    }
    return out;
  }
  for (const auto& p : patterns) {
    bool any = false;
    for (const auto& a : all)
      if (matches(p, a.first)) {
        any = true;
        if (std::none_of(out.begin(), out.end(), [&](const auto& o) { return o.first == a.first; })) out.push_back(a);
      }
    if (!any) throw BadInput("--channels: '" + p + "' matches no column of sweep.csv");
  }
  return out;
}

/// The points of one input's sweep, grouped: x, and per metric the values.
struct SweepSeries {
  std::string group;  // "load_case=empty FRICTV=20000" (empty without other grid values)
  std::vector<size_t> rows;  // into the source table, sorted by x
};

}  // namespace

CsvTable parse_csv(const std::string& text) {
  CsvTable t;
  std::istringstream in(text);
  std::string line;
  if (std::getline(in, line)) t.header = csv_fields(line);
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") continue;
    std::vector<std::string> f = csv_fields(line);
    if (f.size() >= t.header.size()) t.rows.push_back(std::move(f));
  }
  return t;
}

namespace {

constexpr double kDegPerRad = 57.295779513082320876798154814105;  // 180 / pi

/// The default history figures' titles in words (a pattern given is its own title).
std::string history_words(const std::string& pattern) {
  static const std::map<std::string, std::string> w = {{"carbody.roll", "carbody roll"},
                                                       {"carbody.vertical", "carbody bounce (vertical)"},
                                                       {"force.wheel*", "wheel/rail forces"},
                                                       {"force.sidebearer*", "sidebearer forces"}};
  const auto it = w.find(pattern);
  return it == w.end() ? pattern : it->second;
}

/// The truck of a wheel/rail contact from its name: "force.wheel_front_right_lead"
/// -> "lead" (folders without plot_channels).
std::string wheel_truck(const std::string& column) { return truck_suffix(column.substr(std::string("force.wheel").size())); }

/// plot_channels' group drawn by a default pattern (history_channels.hpp).
const char* declared_group(const std::string& pattern) {
  static const std::map<std::string, const char*> g = {{"carbody.roll", "carbody_roll"},
                                                       {"carbody.vertical", "carbody_vertical"},
                                                       {"force.wheel*", "wheel_rail_contact"},
                                                       {"force.sidebearer*", "sidebearer"}};
  const auto it = g.find(pattern);
  return it == g.end() ? nullptr : it->second;
}

/// The columns of a default pattern's declared group, with each one's truck
/// (wheels only), in the table's order. Throws BadInput on a plot_channels
/// that is not as run writes it.
std::vector<std::pair<size_t, std::string>> declared_columns(const PlotInput& i, const char* group) {
  std::map<std::string, std::string> truck_of;  // column name -> truck
  try {
    const Json& g = i.plot_channels.at(group);
    if (g.is_object()) {
      for (const auto& [truck, names] : g.items())
        for (const Json& n : names) truck_of[n.get<std::string>()] = truck;
    } else {
      for (const Json& n : g) truck_of[n.get<std::string>()] = "";
    }
  } catch (const Json::exception&) {
    throw BadInput("summary.json of '" + i.label + "': plot_channels." + group +
                   " is not a list of history.csv's columns (expected as `railcar run` writes it)");
  }
  std::vector<std::pair<size_t, std::string>> cols;
  const CsvTable& t = i.history;
  for (size_t c = 1; c < t.header.size(); ++c) {
    const auto it = truck_of.find(split_csv_header(t.header[c]).name);
    if (it != truck_of.end()) cols.emplace_back(c, it->second);
  }
  return cols;
}

}  // namespace

std::vector<Figure> history_figures(const std::vector<PlotInput>& in, const std::vector<std::string>& patterns,
                                    const std::string& stem) {
  for (const auto& i : in)
    if (has_history(i)) need_rows(i.history, "history.csv", i.label);
  const bool defaults = patterns.empty();
  const std::vector<std::string> ps =
      defaults ? std::vector<std::string>{"carbody.roll", "carbody.vertical", "force.wheel*", "force.sidebearer*"} : patterns;
  const size_t inputs = static_cast<size_t>(std::count_if(in.begin(), in.end(), has_history));
  std::vector<Figure> figures;
  for (const auto& p : ps) {
    Panel panel;
    panel.key = p;
    std::vector<std::string> units, names;
    int colour = 0;
    bool envelopes = false;
    for (const auto& i : in) {
      if (!has_history(i)) continue;
      const CsvTable& t = i.history;
      if (panel.xlabel.empty()) panel.xlabel = "time " + t.header[0];
      // The declared group of a default figure (summary.json's plot_channels), else the names matching it.
      const char* group = defaults && !i.plot_channels.is_null() ? declared_group(p) : nullptr;
      std::vector<std::pair<size_t, std::string>> cols;  // column, its truck (wheels)
      if (group) {
        cols = declared_columns(i, group);
      } else {
        for (size_t c = 1; c < t.header.size(); ++c) {
          const std::string name = split_csv_header(t.header[c]).name;
          if (matches(p, name)) cols.emplace_back(c, name.rfind("force.wheel", 0) == 0 ? wheel_truck(name) : "");
        }
      }
      // Many wheel forces: an envelope per truck, not a line per wheel.
      const bool wheels = cols.size() > 2 && (group ? std::string(group) == "wheel_rail_contact"
                                                    : std::all_of(cols.begin(), cols.end(), [&](const auto& c) {
                                                        return split_csv_header(t.header[c.first]).name.rfind("force.wheel", 0) == 0;
                                                      }));
      std::vector<std::pair<std::string, std::vector<size_t>>> groups;  // title, columns
      for (const auto& [c, truck] : cols) {
        const CsvHeaderField f = split_csv_header(t.header[c]);
        const std::string g = wheels ? (truck.empty() ? "wheels" : truck + " truck") : f.name;
        auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == g; });
        if (it == groups.end() || !wheels) it = groups.insert(groups.end(), {g, {}});
        it->second.push_back(c);
        const std::string unit = f.unit == "rad" ? "deg" : f.unit == "N" ? "kN" : f.unit;
        if (std::find(units.begin(), units.end(), unit) == units.end()) units.push_back(unit);
        if (std::find(names.begin(), names.end(), f.name) == names.end()) names.push_back(f.name);
      }
      for (const auto& [g, gc] : groups) {
        Curve k;
        k.envelope = wheels;
        envelopes = envelopes || wheels;
        const std::string what = wheels ? g + ", lowest to highest of " + std::to_string(gc.size()) + " wheels" : g;
        k.title = inputs > 1 ? i.label + ": " + what : what;
        k.colour = ++colour;
        std::vector<double> scale;  // rad -> deg, N -> kN
        for (size_t c : gc) {
          const CsvHeaderField h = split_csv_header(t.header[c]);
          scale.push_back(h.unit == "rad" ? kDegPerRad : h.unit == "N" ? 1e-3 : 1.0);
        }
        for (const auto& r : t.rows) {
          k.x.push_back(number(r[0]));
          double lo = INFINITY, hi = -INFINITY;
          for (size_t j = 0; j < gc.size(); ++j) {
            const double v = number(r[gc[j]]) * scale[j];
            lo = std::min(lo, v), hi = std::max(hi, v);  // NaN compares false: skipped
          }
          if (!(lo <= hi)) lo = hi = kNaN;
          k.y.push_back(hi);
          if (wheels) k.lo.push_back(lo), k.hi.push_back(hi);
        }
        panel.curves.push_back(std::move(k));
      }
    }
    if (panel.curves.empty()) {
      if (defaults) continue;
      throw BadInput("--channels: '" + p + "' matches no column of history.csv");
    }
    std::string u;
    for (const auto& x : units) u += bracketed(x.empty() ? "?" : x);
    const std::string words = names.size() == 1 && history_words(p) == p ? names[0] : history_words(p);
    panel.ylabel = words + u;
    Figure f;
    f.title = words + (envelopes ? ", envelope per truck" : "") + " (" + labels_of(in, has_history) + ")";
    f.file = stem + "-" + safe_name(p) + ".png";
    f.panels.push_back(std::move(panel));
    figures.push_back(std::move(f));
  }
  return figures;
}

Figure sweep_figure(const std::vector<PlotInput>& in, const std::vector<std::string>& patterns, const std::string& stem) {
  for (const auto& i : in)
    if (has_sweep(i)) need_rows(i.sweep, "sweep.csv", i.label);
  const auto metrics = sweep_panels(in, patterns);
  std::vector<Panel> panels(metrics.size());
  for (size_t m = 0; m < metrics.size(); ++m) {
    panels[m].key = metrics[m].first;
    panels[m].title = with_unit(metric_words(metrics[m].first), metrics[m].second);
    panels[m].ylabel = panels[m].title;
    panels[m].points = true;
    if (const auto limit = aar_limit(metrics[m].first)) panels[m].limits.push_back(*limit);
  }
  const size_t inputs = static_cast<size_t>(std::count_if(in.begin(), in.end(), has_sweep));
  std::string xlabel;
  int colour = 0, seeds = 0;
  for (const auto& i : in) {
    if (!has_sweep(i)) continue;
    const SweepColumns sc = sweep_columns(i.sweep, i.label);
    // With sweep-stats.csv the points are its rows (the seed is not a column there).
    const bool stats = !i.stats.header.empty() && !i.stats.rows.empty();
    const CsvTable& src = stats ? i.stats : i.sweep;
    std::vector<size_t> grid;  // the source's grid columns
    if (stats) {
      const size_t seeds_col = find_column(src, "seeds");
      for (size_t c = 1; c < seeds_col && c < src.header.size(); ++c) grid.push_back(c);
      if (seeds_col != std::string::npos) seeds = std::max(seeds, static_cast<int>(number(src.rows[0][seeds_col])));
    } else {
      grid = sc.grid;
    }
    // x: speed if it varies; else the first numeric grid column that does (a one-speed --vary sweep).
    size_t x = 0;
    auto distinct = [&](size_t c) {
      std::vector<std::string> v;
      for (const auto& r : src.rows)
        if (std::find(v.begin(), v.end(), r[c]) == v.end()) v.push_back(r[c]);
      return v;
    };
    if (distinct(0).size() < 2)
      for (size_t c : grid) {
        const auto v = distinct(c);
        const bool numeric = std::all_of(v.begin(), v.end(), [](const std::string& s) { return !std::isnan(number(s)); });
        if (numeric && v.size() > 1 && split_csv_header(src.header[c]).name != "seed") {
          x = c;
          break;
        }
      }
    const CsvHeaderField xf = split_csv_header(src.header[x]);
    const std::string this_x = (x == 0 ? std::string("speed") : xf.name) +
                               bracketed(x == 0 && xf.unit.empty() ? std::string("m/s") : xf.unit);
    if (xlabel.empty()) xlabel = this_x;
    else if (xlabel != this_x)
      throw BadInput("the sweeps are against different variables ('" + xlabel + "' and '" + this_x + "' of '" + i.label +
                     "'): one figure needs one x axis");
    // Groups: the rows with the same values in the other grid columns, first seen first.
    std::vector<SweepSeries> series;
    for (size_t r = 0; r < src.rows.size(); ++r) {
      std::vector<std::string> parts;
      for (size_t c : grid)
        if (c != x) parts.push_back(short_key(split_csv_header(src.header[c]).name) + "=" + src.rows[r][c]);
      const std::string g = join(parts, " ");
      auto it = std::find_if(series.begin(), series.end(), [&](const SweepSeries& s) { return s.group == g; });
      if (it == series.end()) it = series.insert(series.end(), SweepSeries{g, {}});
      it->rows.push_back(r);
    }
    for (auto& s : series) {
      std::stable_sort(s.rows.begin(), s.rows.end(),
                       [&](size_t a, size_t b) { return number(src.rows[a][x]) < number(src.rows[b][x]); });
      ++colour;
      std::string title = inputs > 1 || s.group.empty() ? i.label : "";
      if (!s.group.empty()) title += (title.empty() ? "" : ": ") + s.group;
      for (size_t m = 0; m < metrics.size(); ++m) {
        const std::string& name = metrics[m].first;
        Curve k;
        k.title = title;
        k.colour = colour;
        const size_t y = find_column(src, stats ? name + ".p50" : name);
        if (y == std::string::npos) continue;  // an overlaid sweep without this metric
        const size_t lo = stats ? find_column(src, name + ".p5") : std::string::npos;
        const size_t hi = stats ? find_column(src, name + ".p95") : std::string::npos;
        const size_t mean = stats ? find_column(src, name + ".mean") : std::string::npos;
        for (size_t r : s.rows) {
          const auto& row = src.rows[r];
          k.x.push_back(number(row[x]));
          k.y.push_back(number(row[y]));
          if (lo != std::string::npos && hi != std::string::npos) {
            k.lo.push_back(number(row[lo]));
            k.hi.push_back(number(row[hi]));
          }
          if (mean != std::string::npos) k.y2.push_back(number(row[mean]));
        }
        panels[m].curves.push_back(std::move(k));
      }
    }
  }
  Figure f;
  f.file = stem + ".png";
  f.title = labels_of(in, has_sweep) + ": against " + xlabel;
  if (seeds > 0)
    f.note = "line: median over " + std::to_string(seeds) + " track seeds, band: 5-95 %, dashed: mean (sweep-stats.csv)";
  // A panel with no finite value (a metric the car does not have) is left out, saying so.
  std::vector<std::string> empty;
  for (auto& p : panels) {
    p.xlabel = xlabel;
    Figure one;
    one.panels.push_back(p);
    if (has_points(one)) f.panels.push_back(std::move(p));
    else empty.push_back(metric_words(p.key));
  }
  if (!empty.empty()) f.note += (f.note.empty() ? "" : "; ") + std::string("no finite value: ") + join(empty, ", ");
  return f;
}

Figure psd_figure(const CsvTable& psd, const std::string& title) {
  Panel p;
  p.key = "psd";
  p.log_y = p.log_x = true;
  p.xlabel = "frequency [Hz]";
  std::vector<std::string> units;
  for (size_t c = 1; c < psd.header.size(); ++c) {
    const CsvHeaderField h = split_csv_header(psd.header[c]);
    Curve k;
    k.title = h.name;
    k.colour = static_cast<int>(c);
    for (size_t r = 1; r < psd.rows.size(); ++r) {  // the 0 Hz bin holds only what the segment means left
      k.x.push_back(number(psd.rows[r][0]));
      const double v = number(psd.rows[r][c]);
      k.y.push_back(v > 0 ? v : kNaN);
    }
    p.curves.push_back(std::move(k));
    if (std::find(units.begin(), units.end(), h.unit) == units.end()) units.push_back(h.unit);
  }
  std::string u;
  for (const auto& x : units) u += bracketed(x.empty() ? "?" : x);
  p.ylabel = "power spectral density" + u;
  Figure f;
  f.title = "power spectral density (Welch): " + title;
  f.file = "psd.png";
  f.panels.push_back(std::move(p));
  return f;
}

Figure bifurcation_figure(const CsvTable& bifurcation, const CsvTable& ramp, const std::string& title) {
  // The columns by name, the unit from the header: metres are drawn in mm.
  auto column = [](const CsvTable& t, const std::string& name, std::string& unit) -> int {
    for (size_t c = 0; c < t.header.size(); ++c) {
      const CsvHeaderField h = split_csv_header(t.header[c]);
      if (h.name == name) {
        unit = h.unit;
        return static_cast<int>(c);
      }
    }
    return -1;
  };
  Panel p;
  p.key = "bifurcation";
  p.points = true;
  p.xlabel = "speed [m/s]";
  std::string unit = "m";
  auto curve = [&](const CsvTable& t, const std::string& y_name, const std::string& legend, int colour) {
    std::string xu, yu;
    const int cx = column(t, "speed", xu), cy = column(t, y_name, yu);
    if (cx < 0 || cy < 0) return;
    unit = yu;
    Curve k;
    k.title = legend;
    k.colour = colour;
    const double scale = yu == "m" ? 1e3 : 1.0;
    for (const auto& row : t.rows) {
      k.x.push_back(number(row[static_cast<size_t>(cx)]));
      k.y.push_back(scale * number(row[static_cast<size_t>(cy)]));
    }
    p.curves.push_back(std::move(k));
  };
  curve(bifurcation, "amplitude_last_quarter", "disturbed run at each speed: amplitude over its last quarter", 1);
  curve(ramp, "amplitude", "ramp-down: amplitude over each segment, speed falling", 2);
  p.ylabel = "limit-cycle amplitude" + bracketed(unit == "m" ? "mm" : unit);
  Figure f;
  f.title = "bifurcation diagram: " + title;
  f.file = "bifurcation.png";
  f.panels.push_back(std::move(p));
  return f;
}

namespace {

/// One measure of a figure against speed (periodic, stability): its CSV
/// column, its title in words and its axis, short, with the unit.
struct SpeedMeasure {
  const char* name;
  const char* title;
  const char* axis;
};

/// The panel of one measure against speed, drawn as points.
Panel speed_panel(const SpeedMeasure& me) {
  Panel p;
  p.key = me.name;
  p.title = me.title;
  p.xlabel = "speed [m/s]";
  p.ylabel = me.axis;
  p.points = true;
  return p;
}

/// The index of the column whose header's name (without its unit) is `name`, or -1.
int column(const CsvTable& t, const std::string& name) {
  for (size_t c = 0; c < t.header.size(); ++c)
    if (split_csv_header(t.header[c]).name == name) return static_cast<int>(c);
  return -1;
}

}  // namespace

Figure periodic_figure(const CsvTable& periodic, const CsvTable& sweep, const std::string& title) {
  const SpeedMeasure measures[] = {
      {"roll_p2p", "carbody roll, peak to peak over a period", "roll p-p [deg]"},
      {"wheel_load_ratio_min", "lowest wheel load over its static load", "wheel load / static [1]"},
      {"sidebearer_contact_fraction", "share of the period with a sidebearer closed", "sidebearer contact share [1]"}};
  Figure f;
  f.title = "periodic responses: " + title;
  f.file = "periodic.png";
  f.legend_slot = true;
  for (const SpeedMeasure& me : measures) {
    Panel p = speed_panel(me);
    // The sweep first, the periodic points over it (where they agree, the points must still show).
    const int sd = column(sweep, "direction"), sx = column(sweep, "speed"), sy = column(sweep, me.name);
    if (sd >= 0 && sx >= 0 && sy >= 0)
      for (const char* dir : {"up", "down"}) {
        Curve k;
        k.title = std::string("time-domain stepped sweep, speed ") + (dir[0] == 'u' ? "rising" : "falling");
        k.colour = dir[0] == 'u' ? 2 : 3;
        for (const auto& row : sweep.rows)
          if (row[static_cast<size_t>(sd)] == dir) {
            k.x.push_back(number(row[static_cast<size_t>(sx)]));
            k.y.push_back(number(row[static_cast<size_t>(sy)]));
          }
        if (!k.x.empty()) p.curves.push_back(std::move(k));
      }
    // The periodic points: a stable and an unstable series, NaN where the other one is.
    const int px = column(periodic, "speed"), py = column(periodic, me.name), ps = column(periodic, "stable");
    if (px >= 0 && py >= 0 && ps >= 0) {
      Curve stable, unstable;
      stable.title = "periodic response (shooting), stable";
      stable.colour = 1;
      unstable.title = "periodic response (shooting), unstable";
      unstable.colour = 7;
      for (const auto& row : periodic.rows) {
        const double x = number(row[static_cast<size_t>(px)]), y = number(row[static_cast<size_t>(py)]);
        const bool is_stable = row[static_cast<size_t>(ps)] == "1";
        stable.x.push_back(x), unstable.x.push_back(x);
        stable.y.push_back(is_stable ? y : kNaN), unstable.y.push_back(is_stable ? kNaN : y);
      }
      p.curves.push_back(std::move(stable));
      p.curves.push_back(std::move(unstable));
    }
    f.panels.push_back(std::move(p));
  }
  return f;
}

Figure stability_figure(const CsvTable& stability, const CsvTable& critical, const std::string& title) {
  // The linear critical speed: critical.csv's first row (every row holds it; NaN without a crossing).
  double critical_speed = kNaN;
  const int cc = column(critical, "critical_speed");
  if (cc >= 0 && !critical.rows.empty()) critical_speed = number(critical.rows.front()[static_cast<size_t>(cc)]);
  char critical_words[96];
  std::snprintf(critical_words, sizeof critical_words, " (dotted line: the linear critical speed, %.4g m/s)", critical_speed);
  const SpeedMeasure measures[] = {
      {"least_damped.damping_ratio", "damping ratio of the least-damped mode", "damping ratio [1]"},
      {"least_damped.frequency", "damped frequency of the least-damped mode", "frequency [Hz]"}};
  Figure f;
  // The line is named in the title: a label beside it would cover the curves on one side or the other.
  f.title = "linear stability: " + title +
            (std::isfinite(critical_speed) ? std::string(critical_words)
                                           : std::string(" (no linear critical speed: no crossing of zero damping in the scan)"));
  f.file = "stability.png";
  const int sx = column(stability, "speed");
  for (const SpeedMeasure& me : measures) {
    Panel p = speed_panel(me);
    const int sy = column(stability, me.name);
    if (sx >= 0 && sy >= 0) {
      Curve k;  // no legend entry: the panel's title names it
      k.colour = 1;
      for (const auto& row : stability.rows) {
        k.x.push_back(number(row[static_cast<size_t>(sx)]));
        k.y.push_back(number(row[static_cast<size_t>(sy)]));
      }
      p.curves.push_back(std::move(k));
    }
    // Zero damping, where the least-damped mode becomes unstable.
    if (p.key == "least_damped.damping_ratio") p.limits.push_back({0.0, "zero damping"});
    if (std::isfinite(critical_speed)) p.x_marks.push_back({critical_speed, ""});
    f.panels.push_back(std::move(p));
  }
  return f;
}

bool has_points(const Figure& f) {
  for (const auto& p : f.panels)
    for (const auto& c : p.curves)
      for (size_t i = 0; i < c.y.size(); ++i)
        if (std::isfinite(c.y[i]) && std::isfinite(c.x[i])) return true;
  return false;
}

namespace {

std::string num_text(double v) { return exact_number(v, NumberForm::gnuplot); }

bool drawable(const Curve& c) {
  for (size_t i = 0; i < c.y.size(); ++i)
    if (std::isfinite(c.x[i]) && std::isfinite(c.y[i])) return true;
  return false;
}

/// "set Xrange [a:b]" when every finite value is the same (gnuplot warns "empty
/// range" and widens it itself otherwise), else autoscale.
std::string range_command(const char* axis, double lo, double hi) {
  if (!(lo <= hi)) return std::string("set ") + axis + "range [-1:1]\n";  // nothing finite: any range
  if (hi > lo) return std::string("set autoscale ") + axis + "\n";
  const double pad = lo == 0 ? 1.0 : std::fabs(lo) * 0.1;
  return std::string("set ") + axis + "range [" + num_text(lo - pad) + ":" + num_text(hi + pad) + "]\n";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> figure_data(const Figure& f) {
  std::vector<std::pair<std::string, std::string>> files;
  size_t k = 0;
  for (const auto& p : f.panels)
    for (const auto& c : p.curves) {
      std::string d;
      for (size_t i = 0; i < c.x.size(); ++i) {
        d += num_text(c.x[i]) + ' ' + num_text(c.y[i]);
        d += ' ' + num_text(i < c.lo.size() ? c.lo[i] : kNaN) + ' ' + num_text(i < c.hi.size() ? c.hi[i] : kNaN);
        d += ' ' + num_text(i < c.y2.size() ? c.y2[i] : kNaN);
        // The verdict marks (columns 6 and 7: y where the point passes, where it fails), only where there are any.
        if (!c.verdict.empty()) {
          const int v = i < c.verdict.size() ? c.verdict[i] : -1;
          d += ' ' + num_text(v == 1 ? c.y[i] : kNaN) + ' ' + num_text(v == 0 ? c.y[i] : kNaN);
        }
        d += '\n';
      }
      std::string name = "c";  // appended piece by piece: GCC 12's false -Wrestrict on "c" + ... + ".dat"
      name += std::to_string(k++);
      name += ".dat";
      files.emplace_back(std::move(name), std::move(d));
    }
  return files;
}

std::string gnuplot_string(const std::string& s) {
  std::string q = "'";
  for (char ch : s) {
    if (ch == '\'') q += "''";  // the only escape in a single-quoted gnuplot string
    else q += std::iscntrl(static_cast<unsigned char>(ch)) ? '?' : ch;
  }
  return q + "'";
}

std::string figure_script(const Figure& f, const std::string& terminal_name) {
  // Verdict marks (Curve::verdict): an open green circle over a point that passes, a red cross over one that fails.
  static const char* const kPassMark = " points pt 6 ps 1.6 lw 2 lc rgb '#008000'";
  static const char* const kFailMark = " points pt 2 ps 2 lw 3 lc rgb '#c00000'";
  bool marked = false;  // some curve of the figure has verdict marks
  for (const auto& p : f.panels)
    for (const auto& c : p.curves) marked = marked || !c.verdict.empty();
  const size_t n = std::max<size_t>(1, f.panels.size() + (f.legend_slot ? 1 : 0));
  const size_t cols = n == 1 ? 1 : n <= 4 ? 2 : 3, rows = (n + cols - 1) / cols;
  const size_t width = cols == 1 ? 1000 : 560 * cols, height = cols == 1 ? 600 : 400 * rows + 60;
  std::ostringstream g;
  g << "set terminal " << terminal_name << " size " << width << "," << height << "\nset output 'plot.png'\n"
    << "set datafile missing 'NaN'\nset grid\n";
  const std::string title = f.note.empty() ? f.title : f.title + " -- " + f.note;
  if (f.panels.size() > 1 || f.legend_slot)
    g << "set multiplot layout " << rows << "," << cols << " title " << gnuplot_string(title) << " noenhanced\n";
  size_t k = 0;
  for (size_t pi = 0; pi < f.panels.size(); ++pi) {
    const Panel& p = f.panels[pi];
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    auto shown = [&](double v) { return std::isfinite(v) && (!p.log_y || v > 0); };
    for (const auto& c : p.curves)
      for (size_t i = 0; i < c.x.size(); ++i) {
        if (!std::isfinite(c.x[i]) || (p.log_x && c.x[i] <= 0) || !shown(c.y[i])) continue;
        xlo = std::min(xlo, c.x[i]), xhi = std::max(xhi, c.x[i]);
        for (const auto* v : {&c.y, &c.lo, &c.hi, &c.y2})
          if (i < v->size() && shown((*v)[i])) ylo = std::min(ylo, (*v)[i]), yhi = std::max(yhi, (*v)[i]);
      }
    // A limit is drawn within the range: how far a curve is from it is the point.
    for (const LimitLine& l : p.limits)
      if (ylo <= yhi) ylo = std::min(ylo, l.value), yhi = std::max(yhi, l.value);
    // So is a vertical mark (an explicit x range only where one is outside the data's).
    bool mark_outside = false;
    for (const LimitLine& l : p.x_marks)
      if (xlo <= xhi && std::isfinite(l.value) && (l.value < xlo || l.value > xhi)) {
        xlo = std::min(xlo, l.value), xhi = std::max(xhi, l.value);
        mark_outside = true;
      }
    g << "set title " << gnuplot_string(f.panels.size() > 1 || f.legend_slot ? p.title : title) << " noenhanced\n"
      << "set xlabel " << gnuplot_string(p.xlabel) << " noenhanced\nset ylabel " << gnuplot_string(p.ylabel)
      << " noenhanced\n" << (p.log_y ? "set logscale y\nset format y '%.0e'\n" : "unset logscale y\nset format y\n")
      << (p.log_x ? "set logscale x\n" : "unset logscale x\n")
      << (p.log_x && xlo < xhi ? "set xrange [" + num_text(xlo) + ":" + num_text(xhi) + "]\n"
          : mark_outside && xlo < xhi
              ? "set xrange [" + num_text(xlo - 0.05 * (xhi - xlo)) + ":" + num_text(xhi + 0.05 * (xhi - xlo)) + "]\n"
              : range_command("x", xlo, xhi))
      << (p.log_y && ylo < yhi ? "set yrange [" + num_text(ylo) + ":" + num_text(yhi) + "]\n"
          : !p.limits.empty() && ylo < yhi
              ? "set yrange [" + num_text(ylo - 0.05 * (yhi - ylo)) + ":" + num_text(yhi + 0.05 * (yhi - ylo)) + "]\n"
              : range_command("y", ylo, yhi));
    // One legend: on the first panel of a multi-panel figure, beside a single one.
    // (below a single panel: long legend entries do not narrow the plot)
    // (none where no curve of the figure's first panel has a legend entry: a panel title says what it is)
    bool entries = false;
    for (const auto& c : f.panels.front().curves) entries = entries || !c.title.empty();
    const bool key_here = pi == 0 && !f.legend_slot && entries && f.panels.size() > 1;  // top left, opaque
    if (pi == 0 && !f.legend_slot && entries)
      g << (f.panels.size() > 1 ? "set key top left box opaque noenhanced\n" : "set key below noenhanced\n");
    else g << "unset key\n";
    std::vector<std::string> items;
    for (const auto& c : p.curves) {
      std::string file = "'c";
      file += std::to_string(k++);
      file += ".dat'";
      if (!drawable(c)) continue;  // gnuplot fails on a curve with no point
      const std::string lc = " lc " + std::to_string(c.colour);
      if (c.envelope) {  // the band between the lowest and highest, edged by both
        items.push_back(file + " using 1:3:4 with filledcurves fs transparent solid 0.3 noborder" + lc + " title " +
                        gnuplot_string(c.title));
        items.push_back(file + " using 1:3 with lines lw 1" + lc + " notitle");
        items.push_back(file + " using 1:4 with lines lw 1" + lc + " notitle");
        continue;
      }
      if (!c.lo.empty()) items.push_back(file + " using 1:3:4 with filledcurves fs transparent solid 0.2 noborder" + lc + " notitle");
      items.push_back(file + " using 1:2 with " + (p.points ? "linespoints pt 7 ps 0.6" : "lines") + " lw 2" + lc +
                      (c.title.empty() ? std::string(" notitle") : " title " + gnuplot_string(c.title)));
      if (!c.y2.empty()) items.push_back(file + " using 1:5 with lines dt 2" + lc + " notitle");
      if (!c.verdict.empty()) {
        items.push_back(file + " using 1:6 with" + kPassMark + " notitle");
        items.push_back(file + " using 1:7 with" + kFailMark + " notitle");
      }
    }
    // The legend names the marks once, where it is drawn, whether or not this panel has either kind.
    if (pi == 0 && !f.legend_slot && marked) {
      items.push_back(std::string("NaN with") + kPassMark + " title 'pass'");
      items.push_back(std::string("NaN with") + kFailMark + " title 'FAIL'");
    }
    // Each limit line says what it is beside it, at its left end; at its right
    // end on the panel that carries the legend (top left, opaque), which would
    // hide it there (a limit in a sweep figure's first panel).
    int label = 0;
    for (const LimitLine& l : p.limits) {
      const bool upper = l.value > (ylo + yhi) / 2;  // the text on the panel's side of the line
      g << "set label " << ++label << " " << gnuplot_string(l.label)
        << (key_here ? " at graph 0.98, first " : " at graph 0.02, first ") << num_text(l.value)
        << (key_here ? " right" : "") << (upper ? " offset 0,-0.7" : " offset 0,0.7") << " tc rgb '#c00000' noenhanced\n";
      items.push_back(num_text(l.value) + " with lines dt 2 lw 2 lc rgb '#c00000' notitle");
    }
    // Each vertical mark: a dotted line across the panel, its text (if any) beside its top, on the
    // side of the line with more room.
    int arrow = 0;
    for (const LimitLine& l : p.x_marks) {
      if (!std::isfinite(l.value)) continue;
      g << "set arrow " << ++arrow << " from first " << num_text(l.value) << ", graph 0 to first " << num_text(l.value)
        << ", graph 1 nohead dt 3 lw 2 lc rgb '#0050b0'\n";
      if (l.label.empty()) continue;
      const bool left = xlo < xhi && l.value - xlo > xhi - l.value;
      g << "set label " << ++label << " " << gnuplot_string(l.label) << " at first " << num_text(l.value)
        << ", graph 0.93 " << (left ? "right offset -0.6,0" : "offset 0.6,0") << " tc rgb '#0050b0' noenhanced\n";
    }
    if (items.empty()) items.push_back("NaN notitle");  // not reached: figures without points are not drawn
    g << "plot " << join(items, ", ") << "\n";
    if (label > 0) g << "unset label\n";
    if (arrow > 0) g << "unset arrow\n";
  }
  if (f.legend_slot && !f.panels.empty()) {
    // The first panel's entries, drawn as NaN (nothing) in an empty slot: only the legend shows.
    std::vector<std::string> items;
    for (const auto& c : f.panels.front().curves)
      if (drawable(c))
        items.push_back(std::string("NaN with ") + (f.panels.front().points ? "linespoints pt 7 ps 0.6" : "lines") +
                        " lw 2 lc " + std::to_string(c.colour) + " title " + gnuplot_string(c.title));
    if (marked) {
      items.push_back(std::string("NaN with") + kPassMark + " title 'pass'");
      items.push_back(std::string("NaN with") + kFailMark + " title 'FAIL'");
    }
    g << "unset title\nunset xlabel\nunset ylabel\nunset border\nunset tics\nunset grid\nunset logscale\n"
      << "set xrange [0:1]\nset yrange [0:1]\nset key center center box noenhanced\n"
      << "plot " << (items.empty() ? std::string("NaN notitle") : join(items, ", ")) << "\n";
  }
  if (f.panels.size() > 1 || f.legend_slot) g << "unset multiplot\n";
  g << "unset output\n";
  return g.str();
}

bool complete_png(const std::string& bytes) {
  static const std::string iend("IEND\xAE\x42\x60\x82", 8);
  return bytes.size() > 16 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
         bytes.compare(bytes.size() - iend.size(), iend.size(), iend) == 0;
}

}  // namespace railcar
