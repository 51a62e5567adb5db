// What `railcar plot` makes of a run's history.csv or a sweep's sweep.csv
// (docs/cli.md), apart from running gnuplot (core/app/plot_command.cpp): the
// CSV read, the plots chosen by --channels, and each plot's gnuplot script and
// data. The script uses fixed file names (plot.dat, plot.png, in gnuplot's
// working folder) and puts every user text (folder name, column names) in
// single-quoted gnuplot strings, where gnuplot does no backquote, macro or
// escape substitution, with control characters replaced: no folder or column
// name can run a command or break the script (tests/fuzz: plot_inputs).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace railcar {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // rows of the header's width only
};

/// Parses CSV text (quoted fields, "" inside quotes); rows narrower than the header are dropped.
CsvTable parse_csv(const std::string& text);

struct PlotSpec {
  size_t x = 0;
  std::vector<size_t> ys;
  std::string title, xlabel, ylabel, file;  // file: the PNG's name inside the folder
};

/// The plots of a history table: one per pattern (default: carbody.roll,
/// carbody.vertical, force.wheel*, force.sidebearer*). Throws BadInput if the
/// table has no rows, or an explicit pattern matches no column (a default
/// pattern that matches nothing is skipped). `label` names the folder in titles.
std::vector<PlotSpec> history_plots(const CsvTable& t, const std::vector<std::string>& patterns, const std::string& label);

/// The plots of a sweep table: one per wanted column (default: the car-level
/// results and metrics). Throws BadInput as history_plots.
std::vector<PlotSpec> sweep_plots(const CsvTable& t, const std::vector<std::string>& patterns, const std::string& label);

/// gnuplot's input for `p`: the data (plot.dat) and the script writing plot.png.
std::string plot_data_text(const CsvTable& t, const PlotSpec& p);
std::string plot_script_text(const CsvTable& t, const PlotSpec& p, const std::string& terminal);

/// A gnuplot single-quoted string of `s` (control characters as '?').
std::string gnuplot_string(const std::string& s);

/// Does `bytes` end with PNG's IEND chunk (a complete PNG, not one truncated by a full disk)?
bool complete_png(const std::string& bytes);

}  // namespace railcar
