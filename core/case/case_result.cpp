#include "core/case/case_result.hpp"

#include <limits>
#include <stdexcept>

#include "core/case/case_options.hpp"
#include "core/output/csv_header.hpp"

namespace railcar {

namespace {

Json verdict_document(const AarVerdict& v) {
  return Json{{"applies", v.applies},           {"pass", v.pass},
              {"roll_p2p_deg", v.roll_p2p_deg}, {"roll_limit_deg", v.roll_limit_deg},
              {"min_wheel_ratio", v.min_wheel_ratio}, {"min_wheel_limit", v.min_wheel_limit},
              {"text", v.text}};
}

Json carbody_verdict_document(const AarVerdict& v) {
  return Json{{"body", v.body}, {"pass", v.pass}, {"roll_p2p_deg", v.roll_p2p_deg}, {"text", v.text}};
}

Json ride_document(const PointRide& p) {
  return Json{{"body", p.body},
              {"point", p.point},
              {"x_m", p.x_m},
              {"sperling_wz_vertical", p.vertical.sperling_wz},
              {"sperling_wz_lateral", p.lateral.sperling_wz},
              {"iso2631_aw_vertical_m_s2", p.vertical.iso_aw},
              {"iso2631_aw_lateral_m_s2", p.lateral.iso_aw},
              {"samples", p.vertical.samples},
              {"sample_dt_s", p.sample_dt_s}};
}

Json lateral_document(const BodyLateral& b) {
  const LateralAccelerationMetrics& a = b.acceleration;
  return Json{{"body", b.body},
              {"lateral_acceleration_abs_max_m_s2", a.abs_max_m_s2},
              {"lateral_acceleration_p2p_m_s2", a.p2p_m_s2},
              {"cfr213_333_rms_max_g", a.hunting_rms_max_g},
              {"cfr213_333_rms_max_end_s", a.hunting_rms_max_end_s},
              {"cfr213_333_time_over_s", a.hunting_time_s},
              {"cfr213_333_hunting", a.hunting},
              {"chapter11_sd_max_g", a.chapter11_sd_max_g},
              {"chapter11_sd_max_end_s", a.chapter11_sd_max_end_s},
              {"samples", a.samples},
              {"sample_dt_s", b.sample_dt_s}};
}

/// The wheel-climb criterion's rule (ours, not Appendix C's: docs/metrics.md "Wheel climb").
constexpr const char* kWheelClimbRule = "no wheel past its law's contact table (a wheel climb), for any distance";

/// One verdict (Appendix C's, or the wheel climb's): the held figure, its limit, pass (true, false, or null: not judged).
Json appendix_c_verdict(const DerailmentMetrics::Verdict& v, const char* rule) {
  return Json{{"value", v.value}, {"limit", v.limit}, {"pass", v.pass < 0 ? Json() : Json(v.pass == 1)}, {"rule", rule}};
}

Json derailment_document(const DerailmentMetrics& d) {
  Json wheels = Json::array(), axles = Json::array(), sides = Json::array();
  for (const WheelQuotients& w : d.wheels)
    wheels.push_back(Json{{"wheel", w.name},
                          {"vertical_source", w.vertical_source},
                          {"static_load_N", w.static_load_N},
                          {"nadal_limit", w.nadal_limit},
                          {"nadal_limit_cfr238", w.nadal_limit_cfr238},
                          {"l_v_max", w.l_v_max},
                          {"l_v_max_time_s", w.l_v_max_time_s},
                          {"l_v_5ft_max", w.l_v_5ft_max},
                          {"over_nadal_m", w.over_nadal_m},
                          {"over_nadal_longest_m", w.over_nadal_longest_m},
                          {"contact_angle_max_rad", w.contact_angle_max_rad},
                          {"vertical_ratio_min", w.vertical_ratio_min},
                          {"vertical_ratio_min_time_s", w.vertical_ratio_min_time_s},
                          {"vertical_ratio_5ft_min", w.vertical_ratio_5ft_min},
                          {"wheel_climb_judged", w.wheel_climb_judged},
                          {"wheel_climb_m", w.wheel_climb_m},
                          {"wheel_climb_s", w.wheel_climb_s},
                          {"wheel_climb_first_time_s", w.wheel_climb_first_time_s}});
  for (const AxleQuotients& a : d.axles)
    axles.push_back(Json{{"axle", a.name},
                         {"static_load_N", a.static_load_N},
                         {"net_lateral_ratio_max", a.net_lateral_ratio_max},
                         {"net_lateral_ratio_max_time_s", a.net_lateral_ratio_max_time_s},
                         {"net_lateral_ratio_5ft_max", a.net_lateral_ratio_5ft_max}});
  for (const TruckSideQuotients& t : d.truck_sides)
    sides.push_back(Json{{"side", t.name}, {"l_v_max", t.l_v_max}, {"l_v_5ft_max", t.l_v_5ft_max}});
  return Json{{"single_wheel_l_v_5ft_max", d.single_wheel_l_v_5ft_max},
              {"single_wheel_l_v_5ft_max_at", d.single_wheel_l_v_5ft_max_at},
              {"single_wheel_l_v_over_nadal_5ft", d.single_wheel_l_v_over_nadal_5ft},
              {"single_wheel_l_v_over_nadal_cfr238_5ft", d.single_wheel_l_v_over_nadal_cfr238_5ft},
              {"cfr238_appendix_c",
               Json{{"single_wheel_l_v", appendix_c_verdict(d.single_wheel_l_v, "(a)(1) L/V held over 5 ft / Nadal at mu = 0.5 <= 1")},
                    {"net_axle_lateral", appendix_c_verdict(d.net_axle_lateral, "(a)(2) net axle lateral / static axle load <= 0.5")},
                    {"vertical_ratio", appendix_c_verdict(d.vertical_ratio, "(a)(3) vertical wheel force / static > 0.10")},
                    {"truck_side_l_v", appendix_c_verdict(d.truck_side_l_v, "(a)(5) truck side L/V <= 0.6")}}},
              {"wheel_climb", appendix_c_verdict(d.wheel_climb, kWheelClimbRule)},
              {"wheel_climb_m", d.wheel_climb_m},
              {"wheel_climb_s", d.wheel_climb_s},
              {"wheel_climb_at", d.wheel_climb_at},
              {"wheel_climb_first_time_s", d.wheel_climb_first_time_s},
              {"over_nadal_longest_m", d.over_nadal_longest_m},
              {"contact_angle_max_rad", d.contact_angle_max_rad},
              {"truck_side_l_v_5ft_max", d.truck_side_l_v_5ft_max},
              {"net_axle_lateral_ratio_5ft_max", d.net_axle_lateral_ratio_5ft_max},
              {"vertical_ratio_5ft_min", d.vertical_ratio_5ft_min},
              {"window_m", d.window_m},
              {"window_samples", d.window_samples},
              {"low_pass_hz", d.low_pass_hz},
              {"samples", d.samples},
              {"sample_dt_s", d.sample_dt_s},
              {"wheels", std::move(wheels)},
              {"axles", std::move(axles)},
              {"truck_sides", std::move(sides)}};
}

/// The car's derailment figures a sweep row carries, and each wheel's, axle's and truck side's, with their units.
constexpr std::pair<const char*, const char*> kDerailmentColumns[] = {{"single_wheel_l_v_5ft_max", "1"},
                                                                       {"single_wheel_l_v_over_nadal_5ft", "1"},
                                                                       {"over_nadal_longest_m", "m"},
                                                                       {"contact_angle_max_rad", "rad"},
                                                                       {"truck_side_l_v_5ft_max", "1"},
                                                                       {"net_axle_lateral_ratio_5ft_max", "1"},
                                                                       {"vertical_ratio_5ft_min", "1"}};
constexpr std::pair<const char*, const char*> kWheelColumns[] = {
    {"l_v_5ft_max", "1"}, {"over_nadal_m", "m"}, {"contact_angle_max_rad", "rad"}, {"vertical_ratio_5ft_min", "1"}};
/// The wheel climb's, the car's and each wheel's, after all of those (the columns before keep their places).
constexpr std::pair<const char*, const char*> kWheelClimbColumns[] = {{"wheel_climb_m", "m"}, {"wheel_climb_first_time_s", "s"}};

/// The lateral figures a sweep row carries of each body, with their units.
constexpr std::pair<const char*, const char*> kLateralColumns[] = {{"lateral_acceleration_abs_max_m_s2", "m/s^2"},
                                                                    {"lateral_acceleration_p2p_m_s2", "m/s^2"},
                                                                    {"cfr213_333_rms_max_g", "g"},
                                                                    {"cfr213_333_time_over_s", "s"},
                                                                    {"chapter11_sd_max_g", "g"},
                                                                    {"chapter11_sd_max_end_s", "s"}};

/// The ride indices a sweep row carries of each point, with their units.
constexpr std::pair<const char*, const char*> kRideColumns[] = {{"sperling_wz_vertical", "1"},
                                                                 {"sperling_wz_lateral", "1"},
                                                                 {"iso2631_aw_vertical_m_s2", "m/s^2"},
                                                                 {"iso2631_aw_lateral_m_s2", "m/s^2"}};

double number(const Json& v) { return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN(); }

std::vector<FlatMetric> columns_with_units(const CaseRun& c) {
  const Json& r = c.result;
  std::vector<FlatMetric> v = {{"steps", number(r.at("steps")), "1"}, {"t_end_s", number(r.at("t_end")), "s"}};
  size_t i = 0;
  for (const auto& [name, value] : r.at("results").items()) v.push_back({name, number(value), result_unit(i++)});
  // The metrics' values from the document, their units from their definitions
  // (the same list, in the same order: a mismatch is a bug here).
  const std::vector<FlatMetric> defined = flat_metrics_with_units(c.metrics);
  const size_t first_added = defined.size() - added_metrics_with_units(c.metrics).size();
  std::vector<FlatMetric> metrics;
  for (const auto& [name, value] : r.at("metrics").items()) {
    if (value.is_string()) continue;  // metrics_texts: not columns
    const size_t k = metrics.size();
    if (k >= defined.size() || defined[k].name != name) throw std::logic_error("case columns: metrics out of order at " + name);
    metrics.push_back({"metrics." + name, number(value), defined[k].unit});
  }
  if (metrics.size() != defined.size()) throw std::logic_error("case columns: metrics missing from the document");
  v.insert(v.end(), metrics.begin(), metrics.begin() + static_cast<std::ptrdiff_t>(first_added));
  v.push_back({"aar_pass", r.at("aar").at("pass").get<bool>() ? 1.0 : 0.0, "1"});
  // Appended (after the columns sweep.csv had before): existing columns keep their places.
  v.insert(v.end(), metrics.begin() + static_cast<std::ptrdiff_t>(first_added), metrics.end());
  for (const Json& a : r.at("aar_carbodies"))
    v.push_back({"aar_carbodies." + a.at("body").get<std::string>() + ".pass", a.at("pass").get<bool>() ? 1.0 : 0.0, "1"});
  for (const Json& p : r.at("ride")) {
    const std::string prefix = "ride." + p.at("body").get<std::string>() + "." + p.at("point").get<std::string>() + ".";
    for (const auto& [key, unit] : kRideColumns) v.push_back({prefix + key, number(p.at(key)), unit});
  }
  if (r.contains("lateral"))
    for (const Json& b : r.at("lateral")) {
      const std::string prefix = "lateral." + b.at("body").get<std::string>() + ".";
      for (const auto& [key, unit] : kLateralColumns) v.push_back({prefix + key, number(b.at(key)), unit});
    }
  if (r.contains("derailment")) {
    const Json& d = r.at("derailment");
    for (const auto& [key, unit] : kDerailmentColumns) v.push_back({std::string("derailment.") + key, number(d.at(key)), unit});
    for (const Json& w : d.at("wheels"))
      for (const auto& [key, unit] : kWheelColumns)
        v.push_back({"derailment." + w.at("wheel").get<std::string>() + "." + key, number(w.at(key)), unit});
    for (const Json& a : d.at("axles"))
      v.push_back({"derailment." + a.at("axle").get<std::string>() + ".net_lateral_ratio_5ft_max",
                   number(a.at("net_lateral_ratio_5ft_max")), "1"});
    for (const Json& t : d.at("truck_sides"))
      v.push_back({"derailment.truck_side." + t.at("side").get<std::string>() + ".l_v_5ft_max", number(t.at("l_v_5ft_max")), "1"});
    for (const auto& [key, unit] : kWheelClimbColumns) v.push_back({std::string("derailment.") + key, number(d.at(key)), unit});
    for (const Json& w : d.at("wheels"))  // only the judged wheels': a cone has no table, so no column
      if (w.at("wheel_climb_judged").get<bool>())
        for (const auto& [key, unit] : kWheelClimbColumns)
          v.push_back({"derailment." + w.at("wheel").get<std::string>() + "." + key, number(w.at(key)), unit});
  }
  return v;
}

}  // namespace

Json case_result(const CaseRun& c) {
  const RunOutput& o = c.output;
  Json results = Json::object();
  for (const auto& [name, value] : c.results) results[name] = value;
  Json per_carbody = Json::array(), ride = Json::array();
  for (const AarVerdict& v : c.aar_carbodies) per_carbody.push_back(carbody_verdict_document(v));
  for (const PointRide& p : c.ride) ride.push_back(ride_document(p));
  Json doc{{"status", to_string(o.status)},
              {"reason", o.reason},
              {"steps", o.steps},
              {"t_end", o.t_end},
              {"wall_seconds", o.wall_seconds},
              {"results", std::move(results)},
              {"metrics", metrics_document(c.metrics)},
              {"aar", verdict_document(c.aar)},
              {"aar_carbodies", std::move(per_carbody)},
              {"ride", std::move(ride)}};
  // Only on a car with lateral wheel/rail laws: a vertical car's document is unchanged.
  if (!c.lateral.empty()) {
    Json lateral = Json::array();
    for (const BodyLateral& b : c.lateral) lateral.push_back(lateral_document(b));
    doc["lateral"] = std::move(lateral);
  }
  if (c.derailment) doc["derailment"] = derailment_document(*c.derailment);
  return doc;
}

Json summary_document(const AssemblySpec& spec, const std::string& kernel, const CaseRun& c, const Json& reproduce) {
  Json j = Json::object();
  j["file"] = spec.file;
  if (!reproduce.is_null()) j["reproduce"] = reproduce;
  j["conditions"] = Json{{"speed", spec.solver.speed},         {"dt", spec.solver.step},
                         {"duration", spec.solver.duration},   {"numerics", spec.solver.numerics},
                         {"track", rail_name(spec)},           {"kernel", kernel}};
  for (const auto& [key, value] : c.result.items()) j[key] = value;
  return j;
}

std::string summary_json(const Json& summary) {
  std::string s = "{";
  bool first = true;
  for (const auto& [key, value] : summary.items()) {
    s += (first ? "\n  " : ",\n  ") + json_string(key) + ": ";
    first = false;
    if (key == "reproduce") {
      s += json_text(value);  // the record as rerun reads it, compact
    } else if (key == "metrics") {
      s += json_lines(value);
    } else if ((key == "ride" || key == "lateral") && !value.empty()) {
      for (size_t i = 0; i < value.size(); ++i) s += (i ? ",\n    " : "[\n    ") + json_inline(value[i]);
      s += "\n  ]";
    } else {
      s += json_inline(value);
    }
  }
  return s + "\n}\n";
}

std::string summary_json(const AssemblySpec& spec, const std::string& kernel, const CaseRun& c, const Json& reproduce) {
  return summary_json(summary_document(spec, kernel, c, reproduce));
}

Scalars case_columns(const CaseRun& c) {
  Scalars v;
  for (FlatMetric& m : columns_with_units(c)) v.emplace_back(std::move(m.name), m.value);
  return v;
}

std::vector<std::string> case_column_headers(const CaseRun& c) {
  std::vector<std::string> h;
  for (const FlatMetric& m : columns_with_units(c)) h.push_back(csv_header(m.name, m.unit));
  return h;
}

}  // namespace railcar
