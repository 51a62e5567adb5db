// railcar plot DIR: PNG plots through gnuplot from the CSV files of `run`
// (history.csv: one plot per --channels pattern, its matching columns against
// time) and `sweep` (sweep.csv: one plot per result or metric column against speed).
// Axes carry units, taken from the column names (docs/cli.md). The data are
// re-written for gnuplot as plain columns, so quoted CSV fields (a failed
// case's reason) never reach it. One PNG per plot, each listed on stdout.
#include <fnmatch.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <unistd.h>

#include "core/app/commands.hpp"
#include "core/app/history_channels.hpp"
#include "core/app/exit_codes.hpp"

namespace railcar {

namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::string dir, what = "all";
  std::vector<std::string> channels;
};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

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

Table read_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw BadInput("cannot read " + file.string());
  Table t;
  std::string line;
  if (std::getline(in, line)) t.header = csv_fields(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(csv_fields(line));
  return t;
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

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

std::string terminal() {
  // pngcairo draws antialiased lines; gnuplot-nox also has the older libgd png.
  return std::system("gnuplot -e 'set terminal pngcairo' > /dev/null 2>&1") == 0 ? "pngcairo size 1000,600"
                                                                                   : "png size 1000,600";
}

std::string safe_name(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_' ? ch : '_';
  return out;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) q += ch == '"' || ch == '\\' ? std::string("\\") + ch : std::string(1, ch);
  return q + "\"";
}

/// One PNG: columns `ys` of `t` against column `x`; returns false if gnuplot fails.
bool plot(const Table& t, size_t x, const std::vector<size_t>& ys, const std::string& title, const std::string& xlabel,
          const std::string& ylabel, const fs::path& png, const std::string& term) {
  const fs::path data = png.string() + ".dat", script = png.string() + ".gp";
  {
    std::ofstream d(data);
    for (const auto& r : t.rows) {
      if (r.size() < t.header.size()) continue;
      d << r[x];
      for (size_t y : ys) d << ' ' << (r[y] == "nan" || r[y].empty() ? "NaN" : r[y]);
      d << '\n';
    }
  }
  {
    std::ofstream g(script);
    g << "set terminal " << term << "\nset output " << quoted(png.string()) << "\nset title " << quoted(title)
      << " noenhanced\nset xlabel " << quoted(xlabel) << " noenhanced\nset ylabel " << quoted(ylabel)
      << " noenhanced\nset grid\nset key outside right noenhanced\nset datafile missing 'NaN'\nplot ";
    for (size_t i = 0; i < ys.size(); ++i)
      g << (i ? ", " : "") << quoted(data.string()) << " using 1:" << i + 2 << " with "
        << (xlabel.rfind("speed", 0) == 0 ? "linespoints" : "lines") << " title " << quoted(t.header[ys[i]]);
    g << "\n";
  }
  // gnuplot's warnings go to stderr: stdout lists only the files written.
  const int rc = std::system(("gnuplot " + quoted(script.string())).c_str());
  std::error_code ec;
  fs::remove(data, ec);
  fs::remove(script, ec);
  return rc == 0;
}

int plot_main(const PlotOptions& o) {
  const fs::path dir(o.dir);
  if (!fs::is_directory(dir)) throw BadInput("'" + o.dir + "' is not a folder (expected the --out folder of run or sweep)");
  const bool history = (o.what == "history" || o.what == "all") && fs::exists(dir / "history.csv");
  const bool sweep = (o.what == "sweep" || o.what == "all") && fs::exists(dir / "sweep.csv");
  if (!history && !sweep)
    throw BadInput("nothing to plot in '" + o.dir + "': no " +
                   (o.what == "history" ? "history.csv" : o.what == "sweep" ? "sweep.csv" : "history.csv or sweep.csv"));
  if (!have_gnuplot()) throw BadInput("gnuplot not found: install it (Debian: apt-get install gnuplot-nox; scripts/setup.sh does)");
  const std::string term = terminal();
  int written = 0, failed = 0;
  auto one = [&](const Table& t, size_t x, const std::vector<size_t>& ys, const std::string& title,
                 const std::string& xlabel, const std::string& ylabel, const fs::path& png) {
    if (plot(t, x, ys, title, xlabel, ylabel, png, term)) {
      std::printf("%s\n", png.c_str());
      ++written;
    } else {
      std::fprintf(stderr, "railcar plot: gnuplot failed on %s\n", png.c_str());
      ++failed;
    }
  };
  if (history) {
    const Table t = read_csv(dir / "history.csv");
    std::vector<std::string> patterns = o.channels;
    if (patterns.empty()) patterns = {"carbody.roll", "carbody.vertical", "force.wheel*", "force.sidebearer*"};
    for (const auto& p : patterns) {
      std::vector<size_t> ys;
      std::string units;
      for (size_t c = 1; c < t.header.size(); ++c)
        if (fnmatch(p.c_str(), t.header[c].c_str(), 0) == 0) {
          ys.push_back(c);
          const std::string u = unit_of(t.header[c]);
          if (units.find("[" + u + "]") == std::string::npos) units += (units.empty() ? "" : " ") + ("[" + u + "]");
        }
      if (ys.empty()) {
        if (!o.channels.empty()) std::fprintf(stderr, "railcar plot: no history.csv column matches '%s'\n", p.c_str());
        continue;
      }
      one(t, 0, ys, p + " (" + o.dir + ")", "time t [s]", (ys.size() == 1 ? t.header[ys[0]] : p) + " " + units,
          dir / ("history-" + safe_name(p) + ".png"));
    }
  }
  if (sweep) {
    const Table t = read_csv(dir / "sweep.csv");
    for (size_t c = 0; c < t.header.size(); ++c) {
      const std::string& name = t.header[c];
      bool wanted = false;
      if (o.channels.empty()) {
        // By default the car-level numbers: not bookkeeping, not per wheel or sidebearer.
        const bool bookkeeping = c == 0 || name == "status" || name == "reason" || name == "steps" ||
                                 name == "t_end_s" || name == "aar_pass" || name == "metrics.steps" ||
                                 name == "metrics.time_s" || name == "metrics.settle_time_s";
        const bool per_connector = name.rfind("metrics.wheel.", 0) == 0 || name.rfind("metrics.sidebearer.", 0) == 0;
        wanted = !bookkeeping && !per_connector;
      } else {
        for (const auto& p : o.channels) wanted = wanted || (c > 0 && fnmatch(p.c_str(), name.c_str(), 0) == 0);
      }
      if (!wanted) continue;
      const std::string u = unit_of(name);
      one(t, 0, {c}, name + " (" + o.dir + ")", "speed V [m/s]", name + (u.empty() ? "" : " [" + u + "]"),
          dir / ("sweep-" + safe_name(name) + ".png"));
    }
  }
  return failed ? kExitInternal : kExitCompleted;
}

}  // namespace

void add_plot_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand("plot", "PNG plots (gnuplot) of a run's history.csv or a sweep's sweep.csv");
  cmd->add_option("dir", o->dir, "the --out folder of run or sweep")->required()->type_name("DIR");
  cmd->add_option("--what", o->what, "history, sweep or all (default: all that DIR has)")
      ->check(CLI::IsMember({"history", "sweep", "all"}));
  cmd->add_option("--channels", o->channels,
                  "history: one plot per glob pattern, with every matching column (default carbody.roll, "
                  "carbody.vertical, force.wheel*, force.sidebearer*); sweep: the columns to plot (default: the "
                  "car-level results and metrics) (repeatable)")
      ->type_name("PATTERN")
      ->allow_extra_args(false);
  cmd->footer("Examples:\n  railcar plot run-default\n"
              "  railcar plot run-default --channels 'carbody.*' --channels 'force.centreplate*'\n"
              "  railcar plot sweep --what sweep\n"
              "Writes DIR/history-<pattern>.png and DIR/sweep-<column>.png and lists them on stdout.\n"
              "Exit status: 0 done, 2 bad input or gnuplot missing, 1 gnuplot failed.\n");
  cmd->callback([o, &action] { action = [o] { return plot_main(*o); }; });
}

}  // namespace railcar
