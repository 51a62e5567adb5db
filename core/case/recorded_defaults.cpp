#include "core/case/recorded_defaults.hpp"

#include <algorithm>
#include <optional>

#include "components/schema/number_format.hpp"
#include "core/case/case_options.hpp"
#include "core/rail/reference_tracks.hpp"

namespace railcar {

const std::vector<RecordedDefault>& recorded_defaults() {
  // before: no ramp-in and metrics from t = 0 (CHANGELOG.md 2026-12-17, "Changed").
  static const std::vector<RecordedDefault> d = {
      {"--ramp-in", "ramp_in", "ramp_in_m", "m", kDefaultRampIn_m, 0.0, "2026-12-17", true},
      {"--settle-time", "settle_time", "settle_time_s", "s", kDefaultSettleTime_s, 0.0, "2026-12-17", false},
  };
  return d;
}

Json defaults_record() {
  Json j = Json::object();
  for (const RecordedDefault& d : recorded_defaults()) j[d.key] = json_value(d.now);
  return j;
}

namespace {

/// `o[key]` if `o` is an object holding a number there.
std::optional<double> number_at(const Json& o, const char* key) {
  if (!o.is_object()) return std::nullopt;
  const auto it = o.find(key);
  if (it == o.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

}  // namespace

std::vector<DefaultChange> changed_defaults(const Json& reproduce, const std::vector<std::string>& arguments) {
  std::vector<DefaultChange> out;
  const Json none = Json::object();
  const auto d = reproduce.find("defaults"), r = reproduce.find("resolved");
  const Json& defaults = d != reproduce.end() ? *d : none;
  const Json& resolved = r != reproduce.end() ? *r : none;
  const bool has_defaults = d != reproduce.end();
  for (const RecordedDefault& e : recorded_defaults()) {
    if (std::find(arguments.begin(), arguments.end(), e.option) != arguments.end()) continue;  // given: no default
    if (e.rest_start_only && resolved.is_object() && resolved.contains("start") &&
        resolved.at("start") != Json("rest"))
      continue;  // the default did not apply to the record's run (and does not to its rerun)
    // The record's own statement of its defaults; else the value that was in force; else the option's absence.
    std::optional<double> then = number_at(defaults, e.key);
    if (!has_defaults) then = number_at(resolved, e.resolved_key).value_or(e.before);
    if (then && *then != e.now) out.push_back({&e, *then});
  }
  return out;
}

std::string change_text(const DefaultChange& c) {
  const RecordedDefault& e = *c.entry;
  return std::string(e.option) + " was " + exact(c.then) + " " + e.unit + " when the record was made, it is " +
         exact(e.now) + " " + e.unit + " now (CHANGELOG.md, " + e.since + ")";
}

}  // namespace railcar
