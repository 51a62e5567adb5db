#include "core/app/plot_data.hpp"

#include <fnmatch.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/app/exit_codes.hpp"
#include "core/app/history_channels.hpp"

namespace railcar {

namespace {

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') f.back() += '"', ++i;
    else if (ch == '"') quoted = !quoted;
    else if (ch == ',' && !quoted) f.emplace_back();
    else f.back() += ch;
  }
  return f;
}

/// The unit of a history or sweep column, from its name (docs/cli.md).
std::string unit_of(const std::string& name) {
  if (name.rfind("force.", 0) == 0) return "N";
  if (name.rfind("rail.", 0) == 0) return "m";
  const bool rate = name.ends_with(".rate");
  const std::string dof = rate ? name.substr(0, name.size() - 5) : name;
  if (dof.find('.') != std::string::npos) return dof_unit(dof) + (rate ? "/s" : "");
  // sweep.csv columns end in their unit.
  for (const auto& [tail, unit] : std::vector<std::pair<std::string, std::string>>{
           {"_rad", "rad"}, {"_deg", "deg"}, {"_m", "m"}, {"_N", "N"}, {"_s", "s"}, {"_over_static", "1 (ratio to static)"}})
    if (name.ends_with(tail)) return unit;
  if (name.find("ratio") != std::string::npos) return "1 (ratio to static)";
  return "";
}

std::string safe_name(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_' ? ch : '_';
  return out;
}

bool matches(const std::string& pattern, const std::string& name) { return fnmatch(pattern.c_str(), name.c_str(), 0) == 0; }

void need_rows(const CsvTable& t, const std::string& file) {
  if (t.header.size() < 2 || t.rows.empty())
    throw BadInput(file + " has no data rows (an empty or unfinished run?): nothing to plot");
}

}  // namespace

CsvTable parse_csv(const std::string& text) {
  CsvTable t;
  std::istringstream in(text);
  std::string line;
  if (std::getline(in, line)) t.header = csv_fields(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f = csv_fields(line);
    if (f.size() >= t.header.size()) t.rows.push_back(std::move(f));
  }
  return t;
}

std::vector<PlotSpec> history_plots(const CsvTable& t, const std::vector<std::string>& patterns, const std::string& label) {
  need_rows(t, "history.csv");
  const bool defaults = patterns.empty();
  const std::vector<std::string> ps =
      defaults ? std::vector<std::string>{"carbody.roll", "carbody.vertical", "force.wheel*", "force.sidebearer*"} : patterns;
  std::vector<PlotSpec> plots;
  for (const auto& p : ps) {
    PlotSpec s;
    std::string units;
    for (size_t c = 1; c < t.header.size(); ++c)
      if (matches(p, t.header[c])) {
        s.ys.push_back(c);
        // Appended piece by piece (not "[" + x + "]": a false -Wrestrict in GCC 12).
        std::string u = "[";
        u += unit_of(t.header[c]);
        u += "]";
        if (units.find(u) == std::string::npos) {
          if (!units.empty()) units += " ";
          units += u;
        }
      }
    if (s.ys.empty()) {
      if (defaults) continue;
      throw BadInput("--channels: '" + p + "' matches no column of history.csv");
    }
    s.title = p + " (" + label + ")";
    s.xlabel = "time t [s]";
    s.ylabel = (s.ys.size() == 1 ? t.header[s.ys[0]] : p) + " " + units;
    s.file = "history-" + safe_name(p) + ".png";
    plots.push_back(std::move(s));
  }
  return plots;
}

std::vector<PlotSpec> sweep_plots(const CsvTable& t, const std::vector<std::string>& patterns, const std::string& label) {
  need_rows(t, "sweep.csv");
  std::vector<bool> used(patterns.size(), false);
  std::vector<PlotSpec> plots;
  for (size_t c = 1; c < t.header.size(); ++c) {
    const std::string& name = t.header[c];
    bool wanted = false;
    if (patterns.empty()) {
      // By default the car-level numbers: not bookkeeping, not per wheel or sidebearer.
      const bool bookkeeping = name == "status" || name == "reason" || name == "steps" || name == "t_end_s" ||
                               name == "aar_pass" || name == "metrics.steps" || name == "metrics.time_s" ||
                               name == "metrics.settle_time_s";
      const bool per_connector = name.rfind("metrics.wheel.", 0) == 0 || name.rfind("metrics.sidebearer.", 0) == 0;
      wanted = !bookkeeping && !per_connector;
    } else {
      for (size_t i = 0; i < patterns.size(); ++i)
        if (matches(patterns[i], name)) wanted = used[i] = true;
    }
    if (!wanted) continue;
    const std::string u = unit_of(name);
    plots.push_back({0, {c}, name + " (" + label + ")", "speed V [m/s]", name + (u.empty() ? "" : " [" + u + "]"),
                     "sweep-" + safe_name(name) + ".png"});
  }
  for (size_t i = 0; i < patterns.size(); ++i)
    if (!used[i]) throw BadInput("--channels: '" + patterns[i] + "' matches no column of sweep.csv");
  return plots;
}

std::string gnuplot_string(const std::string& s) {
  std::string q = "'";
  for (char ch : s) {
    if (ch == '\'') q += "''";  // the only escape in a single-quoted gnuplot string
    else q += std::iscntrl(static_cast<unsigned char>(ch)) ? '?' : ch;
  }
  return q + "'";
}

std::string plot_data_text(const CsvTable& t, const PlotSpec& p) {
  std::string d;
  for (const auto& r : t.rows) {
    // Data reach gnuplot as numbers or NaN only: a field is never script text, but keep it one token.
    auto field = [](const std::string& f) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      const bool number = !f.empty() && *end == '\0' && !std::isnan(v) && f.find_first_of(" \t") == std::string::npos;
      return number ? f : std::string("NaN");
    };
    d += field(r[p.x]);
    for (size_t y : p.ys) d += ' ' + field(r[y]);
    d += '\n';
  }
  return d;
}

std::string plot_script_text(const CsvTable& t, const PlotSpec& p, const std::string& terminal) {
  std::ostringstream g;
  g << "set terminal " << terminal << "\nset output 'plot.png'\nset title " << gnuplot_string(p.title)
    << " noenhanced\nset xlabel " << gnuplot_string(p.xlabel) << " noenhanced\nset ylabel " << gnuplot_string(p.ylabel)
    << " noenhanced\nset grid\nset key outside right noenhanced\nset datafile missing 'NaN'\nplot ";
  for (size_t i = 0; i < p.ys.size(); ++i)
    g << (i ? ", " : "") << "'plot.dat' using 1:" << i + 2 << " with "
      << (p.xlabel.rfind("speed", 0) == 0 ? "linespoints" : "lines") << " title " << gnuplot_string(t.header[p.ys[i]]);
  g << "\nunset output\n";
  return g.str();
}

bool complete_png(const std::string& bytes) {
  static const std::string iend("IEND\xAE\x42\x60\x82", 8);
  return bytes.size() > 16 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
         bytes.compare(bytes.size() - iend.size(), iend.size(), iend) == 0;
}

}  // namespace railcar
