// Units in CSV headers (docs/cli.md, "Units in CSV headers"): every numeric
// column of history.csv, ymax.csv, sweep.csv and sweep-stats.csv is headed
// `NAME [UNIT]` (`carbody.roll [rad]`, `force.wheel_front_right_lead [N]`,
// `metrics.roll_p2p_deg [deg]`, `1` for a ratio or a count). The NAME is the
// channel's or metric's own name (as in --channels and summary.json); the UNIT
// is the one its definition declares (HistoryChannel::unit, FlatMetric::unit):
// this file only joins and splits them. Text columns (status, reason, the
// grid's point) have no unit and are headed by their name alone.
#pragma once

#include <string>

namespace railcar {

/// "NAME [UNIT]"; NAME alone if `unit` is empty.
std::string csv_header(const std::string& name, const std::string& unit);

/// The header of a statistic of the column headed `header`: "NAME.STAT [UNIT]"
/// (sweep-stats.csv: `metrics.roll_p2p_deg [deg]`, "p95" -> `metrics.roll_p2p_deg.p95 [deg]`).
std::string csv_stat_header(const std::string& header, const std::string& stat);

struct CsvHeaderField {
  std::string name, unit;  // unit empty: the field had none
};

/// The inverse of csv_header: "carbody.roll [rad]" -> {"carbody.roll", "rad"};
/// a field not ending in " [...]" is all name (a text column, or a file
/// written before headers carried units).
CsvHeaderField split_csv_header(const std::string& field);

}  // namespace railcar
