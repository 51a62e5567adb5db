// railcar psd DIR --channel NAME: the power spectral density of history.csv
// channels (docs/cli.md), Welch's estimate (core/run/welch_psd.hpp), written
// to DIR/psd.csv: a column f [Hz], then one column per channel [unit^2/Hz].
// The file is written beside and renamed into place, so an interrupted psd
// leaves the previous psd.csv, if any, whole.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "core/case/case_options.hpp"
#include "core/case/case_run.hpp"
#include "cli/commands.hpp"
#include "core/util/exit_codes.hpp"
#include "core/plotting/figure_drawing.hpp"
#include "core/plotting/plot_data.hpp"
#include "core/output/staged_output.hpp"
#include "core/output/csv_header.hpp"
#include "core/run/ride_quality.hpp"
#include "core/run/welch_psd.hpp"
#include "core/util/file_text.hpp"
#include "core/util/exact_number.hpp"
#include "components/schema/number_format.hpp"
#include "components/schema/solver_schema.hpp"

namespace railcar {

namespace {

namespace fs = std::filesystem;

/// --segment's shortest: the shortest [solver] step (a segment is at least 8 rows anyway).
double shortest_segment_s() { return solver_schema().find("step")->min; }
/// --segment's and --from's longest: a history is at most the longest [solver] duration.
double longest_record_s() { return solver_schema().find("duration")->max; }

struct PsdOptions {
  std::string dir;
  std::vector<std::string> channels;
  double segment_s = 0, from_s = 0;
  bool plot = false;
};

/// A header cell names `name`, with its unit after it ("carbody.vertical [m]", core/output/csv_header.hpp).
bool names(const std::string& cell, const std::string& name) { return split_csv_header(cell).name == name; }

/// The unit of a PSD of a quantity in `unit`: its square per hertz ("m^2/Hz", "(m/s^2)^2/Hz").
std::string psd_unit(const std::string& unit) {
  if (unit.empty() || unit == "1") return "1/Hz";
  return (unit.find_first_of("/^") == std::string::npos ? unit : "(" + unit + ")") + "^2/Hz";
}

size_t column(const CsvTable& t, const std::string& name, const fs::path& file) {
  for (size_t i = 0; i < t.header.size(); ++i)
    if (names(t.header[i], name)) return i;
  std::string have;
  for (size_t i = 1; i < t.header.size() && i < 12; ++i) have += (i > 1 ? ", " : "") + t.header[i];
  throw BadInput(file.string() + ": no channel '" + name + "' (it has " + have +
                 (t.header.size() > 12 ? ", ...)" : ")") + "; `railcar run --channels` chooses what history.csv holds");
}

double cell_number(const std::string& s, const fs::path& file, size_t row) {
  const std::optional<double> v = read_exact_number(s);
  if (!v || !std::isfinite(*v))
    throw BadInput(file.string() + ":" + std::to_string(row + 2) + ": '" + s + "' is not a finite number");
  return *v;
}

int psd_main(const PsdOptions& o) {
  const fs::path file = fs::path(o.dir) / "history.csv";
  // The one bounded reader (core/util/file_text.hpp): a FIFO or /dev/zero is refused, not waited on.
  std::string text;
  try {
    text = read_file_text(file);
  } catch (const UnreadableFile& e) {
    throw BadInput(std::string(e.what()) + " (expected the history.csv of a folder written by `railcar run --out`)");
  }
  const CsvTable t = parse_csv(text);
  if (t.header.empty() || !names(t.header[0], "t")) throw BadInput(file.string() + ": expected a first column 't'");
  std::vector<size_t> cols;
  for (const auto& c : o.channels) cols.push_back(column(t, c, file));
  // The rows at t >= --from; their times must be evenly spaced (history.csv's --every).
  std::vector<double> time;
  std::vector<std::vector<double>> x(cols.size());
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const double tr = cell_number(t.rows[r][0], file, r);
    if (tr < o.from_s) continue;
    time.push_back(tr);
    for (size_t c = 0; c < cols.size(); ++c) x[c].push_back(cell_number(t.rows[r][cols[c]], file, r));
  }
  if (time.size() < 8)
    throw BadInput(file.string() + ": " + std::to_string(time.size()) + " rows at t >= " + exact(o.from_s) +
                   " s; a PSD needs at least 8");
  const double dt = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  if (!(dt > 0))
    throw BadInput(file.string() + ": the t column does not advance (" + std::to_string(time.size()) +
                   " rows from t = " + exact_number(time.front()) + " s to " + exact_number(time.back()) +
                   " s); expected rows evenly spaced in increasing t");
  for (size_t i = 1; i < time.size(); ++i)
    if (std::abs(time[i] - time[i - 1] - dt) > 1e-6 * dt + 1e-12)
      throw BadInput(file.string() + ": the rows are not evenly spaced in t (at t = " + std::to_string(time[i]) + " s)");
  // Default segment: a quarter of the record (7 segments at 50 % overlap), at
  // a length of small prime factors (a fast transform).
  const int n = static_cast<int>(time.size());
  // Compared as a double first: --segment / dt may be beyond any int.
  if (o.segment_s > 0 && std::lround(o.segment_s / dt) > n)
    throw BadInput("--segment " + exact(o.segment_s) + " s is longer than the record (" + exact(n * dt) +
                   " s at t >= --from)");
  const int want = o.segment_s > 0 ? static_cast<int>(std::lround(o.segment_s / dt)) : n / 4;
  const int segment = ride_record_length(std::max(want, 8));
  std::vector<WelchPsd> psd;
  for (const auto& series : x) psd.push_back(welch_psd(series, dt, segment));
  std::ostringstream out;
  out << csv_header("f", "Hz");
  for (size_t c = 0; c < cols.size(); ++c)
    out << ',' << csv_header(o.channels[c], psd_unit(split_csv_header(t.header[cols[c]]).unit));
  out << '\n';
  for (size_t k = 0; k < psd.front().f.size(); ++k) {
    out << exact_number(psd.front().f[k]);
    for (const auto& p : psd) out << ',' << exact_number(p.psd[k]);
    out << '\n';
  }
  const fs::path target = fs::path(o.dir) / "psd.csv";
  // Never replace a psd.csv (or psd.png) railcar did not write: in a folder without
  // the marker (core/output/staged_output.hpp), an existing one is the user's.
  std::error_code ec;
  for (const fs::path& mine : {target, fs::path(o.dir) / "psd.png"}) {
    if (mine != target && !o.plot) continue;
    const fs::file_status was = fs::symlink_status(mine, ec);
    if (fs::exists(was) && !fs::is_regular_file(was))
      throw BadInput(mine.string() + " exists and is not a regular file: refusing to replace it");
    if (fs::exists(was) && !is_railcar_output(o.dir))
      throw BadInput(mine.string() + " exists and " + o.dir +
                     " is not a railcar output (no .railcar-output marker): refusing to replace it");
  }
  // Written beside, as a new file of this process's own name (created
  // exclusively: a planted link is refused, never followed), then renamed in.
  clean_stale_parts(o.dir, ".psd.csv");  // of a psd killed before its rename
  const fs::path part = fs::path(o.dir) / (".psd.csv.part-" + std::to_string(getpid()));
  try {
    write_new_file(part, out.str());
  } catch (const UnwritableFile& e) {
    throw BadInput(e.what());
  }
  fs::rename(part, target, ec);
  if (ec) {
    std::error_code e;
    fs::remove(part, e);  // ours: created above
    throw BadInput("cannot replace " + target.string() + ": " + ec.message());
  }
  std::printf("railcar psd: %s, %zu channel%s, %d rows from t = %g s every %g s, %d segments of %d samples (%g s, "
              "df = %g Hz), Hann window, 50 %% overlap\n  wrote %s [unit^2/Hz]\n",
              file.string().c_str(), cols.size(), cols.size() == 1 ? "" : "s", n, time.front(), dt,
              psd.front().segments, segment, segment * dt, psd.front().df, target.string().c_str());
  if (!o.plot) return kExitCompleted;
  std::fflush(stdout);  // before gnuplot's PNG is listed
  char what[160];
  std::snprintf(what, sizeof what, "%s, %d segments of %g s (df = %g Hz) from t = %g s", o.dir.c_str(),
                psd.front().segments, segment * dt, psd.front().df, time.front());
  return draw_figures({psd_figure(parse_csv(out.str()), what)}, o.dir);
}

}  // namespace

void add_psd_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<PsdOptions>();
  CLI::App* cmd = app.add_subcommand("psd", "power spectral density of history.csv channels (Welch), into DIR/psd.csv");
  cmd->add_option("dir", o->dir, "a folder written by `railcar run --out`")->required()->type_name("DIR");
  cmd->add_option("--channel", o->channels, "a history.csv column (repeatable)")
      ->required()
      ->type_name("NAME")
      ->allow_extra_args(false);
  cmd->add_option("--segment", o->segment_s,
                  "Welch segment length [s] (default: a quarter of the record; the frequency resolution is 1/segment)")
      ->check(number_in(shortest_segment_s(), longest_record_s(), "s", "a Welch segment, at most the longest [solver] duration"))
      ->type_name("SECONDS");
  cmd->add_option("--from", o->from_s, "use the rows at t >= this [s] (default 0; e.g. the settling time)")
      ->check(number_in(0, longest_record_s(), "s", "a time, at most the longest [solver] duration"))
      ->type_name("SECONDS");
  cmd->add_flag("--plot", o->plot, "also draw DIR/psd.png (gnuplot): the channels' densities, logarithmic axes");
  cmd->footer(
      "Examples:\n"
      "  railcar run assemblies/listing_car.toml --channels 'point.carbody.*.acc' --every 10 --out ride\n"
      "  railcar psd ride --channel point.carbody.front_end.vertical.acc --from 1 --segment 2 --plot\n"
      "psd.csv: f [Hz], then each channel's one-sided density [unit^2/Hz]; its sum times df is the variance of\n"
      "the content above 1/segment (each segment's mean and what is slower are taken out).\n");
  cmd->callback([o, &action] { action = [o] { return psd_main(*o); }; });
}

}  // namespace railcar
