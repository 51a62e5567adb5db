// railcar plot DIR: PNG plots through gnuplot from the CSV files of `run`
// (history.csv: one plot per --channels pattern, its matching columns against
// time) and `sweep` (sweep.csv: one plot per result or metric column against
// speed). What is plotted and gnuplot's input come from core/app/plot_data.hpp;
// here gnuplot runs, from an argument vector (never a shell), in a work folder
// DIR/.plot-tmp-<pid> with fixed file names, and each PNG is moved into DIR
// only once it is complete. One PNG per plot, each listed on stdout.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/app/child_process.hpp"
#include "core/app/commands.hpp"
#include "core/app/exit_codes.hpp"
#include "core/app/plot_data.hpp"
#include "core/app/staged_output.hpp"

namespace railcar {

namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::string dir, what = "all";
  std::vector<std::string> channels;
  bool force = false;
};

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw BadInput("cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool write_text(const fs::path& file, const std::string& text) {
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  return static_cast<bool>(f);
}

/// gnuplot's work folder inside DIR, removed at the end whatever happens.
struct WorkFolder {
  fs::path path;
  explicit WorkFolder(const fs::path& dir) : path(dir / (".plot-tmp-" + std::to_string(getpid()))) {
    std::error_code ec;
    fs::remove_all(path, ec);
    if (!fs::create_directory(path, ec) || ec)
      throw BadInput("cannot write into '" + dir.string() + "' (creating '" + path.string() + "': " + ec.message() + ")");
  }
  ~WorkFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// Whether any y column of `p` has a finite number (a metric of a run shorter
/// than its settling time is empty or nan in every row: gnuplot would fail on it).
bool has_points(const CsvTable& t, const PlotSpec& p) {
  for (const auto& row : t.rows)
    for (size_t y : p.ys) {
      char* end = nullptr;
      const double v = std::strtod(row[y].c_str(), &end);
      if (end != row[y].c_str() && std::isfinite(v)) return true;
    }
  return false;
}

int plot_main(const PlotOptions& o) {
  const fs::path dir(o.dir);
  if (!fs::is_directory(dir)) throw BadInput("'" + o.dir + "' is not a folder (expected the --out folder of run or sweep)");
  const bool history = (o.what == "history" || o.what == "all") && fs::exists(dir / "history.csv");
  const bool sweep = (o.what == "sweep" || o.what == "all") && fs::exists(dir / "sweep.csv");
  if (!history && !sweep)
    throw BadInput("nothing to plot in '" + o.dir + "': no " +
                   (o.what == "history" ? "history.csv" : o.what == "sweep" ? "sweep.csv" : "history.csv or sweep.csv"));
  // Everything is checked before any PNG is written.
  std::vector<std::pair<CsvTable, std::vector<PlotSpec>>> jobs;
  if (history) {
    CsvTable t = parse_csv(read_text(dir / "history.csv"));
    std::vector<PlotSpec> p = history_plots(t, o.channels, o.dir);
    jobs.emplace_back(std::move(t), std::move(p));
  }
  if (sweep) {
    CsvTable t = parse_csv(read_text(dir / "sweep.csv"));
    std::vector<PlotSpec> p = sweep_plots(t, o.channels, o.dir);
    jobs.emplace_back(std::move(t), std::move(p));
  }
  if (!o.force && !is_railcar_output(dir))
    throw BadInput("'" + o.dir + "' is not a railcar output (it has no " + kOutputMarker +
                   " file): refusing to write PNGs into it; pass --force to write them anyway");
  if (run_child({"gnuplot", "--version"}, {}, "/dev/null", "/dev/null") != 0)
    throw BadInput("gnuplot not found: install it (Debian: apt-get install gnuplot-nox; scripts/setup.sh does)");
  // pngcairo draws antialiased lines; gnuplot-nox also has the older libgd png.
  const std::string term = run_child({"gnuplot", "-e", "set terminal pngcairo"}, {}, "/dev/null", "/dev/null") == 0
                               ? "pngcairo size 1000,600"
                               : "png size 1000,600";
  const WorkFolder work(dir);
  int unwritten = 0, failed = 0, drawn = 0;
  for (const auto& [table, plots] : jobs)
    for (const PlotSpec& p : plots) {
      const fs::path png = dir / p.file;
      if (!has_points(table, p)) {
        std::fprintf(stderr, "railcar plot: note: %s not drawn: no finite value (a run shorter than its --settle-time?)\n",
                     p.file.c_str());
        continue;
      }
      ++drawn;
      if (!write_text(work.path / "plot.dat", plot_data_text(table, p)) ||
          !write_text(work.path / "plot.gp", plot_script_text(table, p, term))) {
        std::fprintf(stderr, "railcar plot: error: cannot write gnuplot's input for %s (disk full?)\n", png.c_str());
        ++unwritten;
        continue;
      }
      // gnuplot's messages are captured ("empty y range" on a constant column is
      // a warning, not a fault) and shown only if it fails: stdout lists only the
      // files written, stderr stays quiet on success.
      if (run_child({"gnuplot", "plot.gp"}, work.path, {}, work.path / "gnuplot.err") != 0) {
        std::error_code ec;
        const std::string said = fs::exists(work.path / "gnuplot.err", ec) ? read_text(work.path / "gnuplot.err") : "";
        std::fprintf(stderr, "railcar plot: gnuplot failed on %s%s%s", png.c_str(), said.empty() ? "" : ":\n",
                     said.c_str());
        if (said.empty() || said.back() != '\n') std::fputc('\n', stderr);
        ++failed;
        continue;
      }
      std::error_code ec;
      if (!fs::exists(work.path / "plot.png") || !complete_png(read_text(work.path / "plot.png"))) {
        std::fprintf(stderr, "railcar plot: error: %s would be incomplete (disk full?): not written\n", png.c_str());
        ++unwritten;
      } else if (fs::rename(work.path / "plot.png", png, ec); ec) {
        std::fprintf(stderr, "railcar plot: error: cannot write %s: %s\n", png.c_str(), ec.message().c_str());
        ++unwritten;
      } else {
        std::printf("%s\n", png.c_str());
      }
      fs::remove(work.path / "plot.png", ec);
    }
  if (drawn == 0 && !unwritten && !failed)
    throw BadInput("nothing to plot in '" + o.dir + "': no chosen column has a finite value (a run shorter than its "
                   "--settle-time has no metrics)");
  return unwritten ? kExitBadInput : failed ? kExitInternal : kExitCompleted;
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
                  "car-level results and metrics) (repeatable; a pattern matching nothing is an error)")
      ->type_name("PATTERN")
      ->allow_extra_args(false);
  cmd->add_flag("--force", o->force, "write the PNGs even into a folder that is not a railcar output");
  cmd->footer("Examples:\n  railcar plot run-default\n"
              "  railcar plot run-default --channels 'carbody.*' --channels 'force.centreplate*'\n"
              "  railcar plot sweep --what sweep\n"
              "Writes DIR/history-<pattern>.png and DIR/sweep-<column>.png and lists them on stdout.\n"
              "Exit status: 0 done, 2 bad input (no data rows, a pattern matching nothing, not a railcar output),\n"
              "gnuplot missing or a PNG that cannot be written (disk full), 1 gnuplot failed.\n");
  cmd->callback([o, &action] { action = [o] { return plot_main(*o); }; });
}

}  // namespace railcar
