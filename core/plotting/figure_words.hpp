// What a figure calls a CSV column (docs/cli.md "plot"): a metric's name in
// words, its unit, and the AAR Chapter XI limit that applies to it, so that a
// panel reads "carbody roll, peak to peak [deg]" with the 6 deg limit drawn,
// not "metrics.roll_p2p_deg [deg]". The limits are the AAR verdict's own
// (MetricsOptions, core/run/run_metrics.hpp), not a second table.
#pragma once

#include <optional>
#include <string>

namespace railcar {

/// A metric column's name (without ".p50" and without its unit) in words:
/// "metrics.wheel_load_ratio_min" -> "lowest wheel load / static",
/// "metrics.carbody.carbody_front.roll_p2p_deg" -> "carbody roll, peak to peak (carbody_front)".
/// A name it does not know is returned as it is.
std::string metric_words(const std::string& name);

/// "words [unit]"; nothing after the words for a dimensionless unit ("1", "").
std::string with_unit(const std::string& words, const std::string& unit);

/// A limit line: the value and its legend text ("AAR limit 6 deg").
struct LimitLine {
  double value;
  std::string label;
};

/// The AAR Chapter XI limit of a metric column, if it has one: roll peak to
/// peak (car or carbody) and the lowest wheel load over static (car or wheel).
std::optional<LimitLine> aar_limit(const std::string& name);

}  // namespace railcar
