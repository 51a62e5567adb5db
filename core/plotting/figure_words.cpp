#include "core/plotting/figure_words.hpp"

#include <map>

#include "components/schema/number_format.hpp"
#include "core/run/run_metrics.hpp"

namespace railcar {

namespace {

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }
bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

/// The quantities of flat_metrics_with_units (core/run/run_metrics.cpp), after
/// "metrics." (the car's) or after "metrics.carbody.NAME." (one carbody's),
/// without the unit suffix (_deg and _rad say the same in words).
const std::map<std::string, std::string>& quantity_words() {
  static const std::map<std::string, std::string> w = {
      {"steps", "integration steps"},
      {"time_s", "time simulated"},
      {"settle_time_s", "settling time left out"},
      {"roll_max", "carbody roll, largest"},
      {"roll_min", "carbody roll, smallest"},
      {"roll_abs_max", "carbody roll, largest |roll|"},
      {"roll_abs_max_time_s", "time of the largest |roll|"},
      {"roll_p2p", "carbody roll, peak to peak"},
      {"bounce_rest_m", "carbody bounce: rest position"},
      {"bounce_max_m", "carbody bounce, highest"},
      {"bounce_min_m", "carbody bounce, lowest"},
      {"bounce_abs_max_m", "carbody bounce about rest, largest"},
      {"bounce_abs_max_time_s", "time of the largest bounce"},
      {"bounce_p2p_m", "carbody bounce, peak to peak"},
      {"bounce_from_initial_max_m", "carbody bounce from the start, largest"},
      {"bounce_from_initial_time_s", "time of the largest bounce from the start"},
      {"pitch_max", "carbody pitch, largest"},
      {"pitch_min", "carbody pitch, smallest"},
      {"pitch_abs_max", "carbody pitch, largest |pitch|"},
      {"pitch_p2p", "carbody pitch, peak to peak"},
      {metric_name(MetricRole::wheel_load, "_load_ratio_min"), "lowest wheel load / static"},
      {metric_name(MetricRole::wheel_load, "_load_ratio_min_time_s"), "time of the lowest wheel load"},
      {metric_name(MetricRole::wheel_load, "_load_ratio_max"), "highest wheel load / static"},
      {metric_name(MetricRole::wheel_load, "_lift_time_s"), "time with a wheel lifted"},
      {metric_name(MetricRole::contact_time, "_force_max_N"), "largest sidebearer force"},
      {metric_name(MetricRole::contact_time, "_contact_time_s"), "time with a sidebearer in contact"},
      {metric_name(MetricRole::plate_lift, "_separation_max_m"), "largest centreplate separation"},
      {metric_name(MetricRole::plate_lift, "_lift_time_s"), "time with a centreplate lifted"},
      {metric_name(MetricRole::suspension_travel, "_travel_max_m"), "largest suspension travel"},
      {metric_name(MetricRole::bottoming, "_time_s"), "time with the suspension bottomed"},
  };
  return w;
}

/// One wheel's and one sidebearer's quantities (after "metrics.wheel.NAME.").
const std::map<std::string, std::string>& part_words() {
  static const std::map<std::string, std::string> w = {
      {"static_load_N", "static load"},   {"force_min_N", "lowest force"},
      {"force_min_time_s", "time of the lowest force"}, {"force_max_N", "highest force"},
      {"ratio_min", "lowest load / static"}, {"ratio_max", "highest load / static"},
      {"lift_time_s", "time lifted"},    {"contact_time_s", "time in contact"},
  };
  return w;
}

std::string quantity(const std::string& q) {
  std::string key = q;
  for (const char* unit : {"_deg", "_rad"})
    if (ends_with(key, unit) && !ends_with(key, "_time_s")) key.resize(key.size() - 4);
  const auto it = quantity_words().find(key);
  return it == quantity_words().end() ? "" : it->second;
}

}  // namespace

std::string metric_words(const std::string& name) {
  if (!starts_with(name, "metrics.")) return name;
  const std::string rest = name.substr(8);
  // metrics.<carbody|wheel|sidebearer>.NAME.QUANTITY: the part's name in brackets.
  for (const std::string& part : {std::string("carbody."), metric_name(MetricRole::wheel_load, "."),
                                  metric_name(MetricRole::contact_time, ".")}) {
    if (!starts_with(rest, part)) continue;
    const std::string tail = rest.substr(part.size());
    const size_t dot = tail.rfind('.');
    if (dot == std::string::npos) break;
    const std::string body = tail.substr(0, dot), q = tail.substr(dot + 1);
    std::string words;
    if (part == "carbody.") {
      words = quantity(q);
    } else if (const auto it = part_words().find(q); it != part_words().end()) {
      words = part.substr(0, part.size() - 1) + " " + it->second;
    }
    return words.empty() ? name : words + " (" + body + ")";
  }
  const std::string words = quantity(rest);
  return words.empty() ? name : words;
}

std::string with_unit(const std::string& words, const std::string& unit) {
  return unit.empty() || unit == "1" ? words : words + " [" + unit + "]";
}

std::optional<LimitLine> aar_limit(const std::string& name) {
  const MetricsOptions aar;  // the verdict's limits (core/run/run_metrics.hpp)
  if (!starts_with(name, "metrics.")) return std::nullopt;
  const bool carbody_roll = starts_with(name, "metrics.carbody.") && ends_with(name, ".roll_p2p_deg");
  if (name == "metrics.roll_p2p_deg" || carbody_roll)
    return LimitLine{aar.roll_limit_deg, "AAR Chapter XI limit, " + exact(aar.roll_limit_deg) + " deg"};
  const bool wheel = starts_with(name, "metrics.wheel.") && ends_with(name, ".ratio_min");
  if (name == "metrics.wheel_load_ratio_min" || wheel)
    return LimitLine{aar.min_wheel_load_ratio, "AAR Chapter XI limit, " + exact(aar.min_wheel_load_ratio)};
  return std::nullopt;
}

}  // namespace railcar
