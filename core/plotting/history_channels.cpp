#include "core/plotting/history_channels.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <set>

#include "components/connectors/track_relative.hpp"
#include "core/assembler/lateral_law_input.hpp"
#include "core/assembler/wheel_forces.hpp"
#include "core/util/exit_codes.hpp"
#include "core/run/run.hpp"

namespace railcar {

bool needs_acceleration(const std::vector<HistoryChannel>& channels) {
  for (const auto& c : channels)
    if (c.needs_acceleration()) return true;
  return false;
}

double HistoryChannel::value(const std::vector<double>& y, const Data& d, const double* ydot) const {
  const int nq = static_cast<int>(y.size() / 2);
  switch (source) {
    case Source::state: return y[static_cast<size_t>(index)];
    case Source::acceleration: return ydot[nq + index];
    case Source::point:
      return order == 2 ? point.along(type == 1, ydot, nq) : point.along(type == 1, y.data(), order == 1 ? nq : 0);
    case Source::rail: return d.rail_z[static_cast<size_t>(index)];
    case Source::force: return d.force[static_cast<size_t>(type)][static_cast<size_t>(index)];
    case Source::plugin_force: return d.plugin_force[static_cast<size_t>(index)];
    case Source::wheel: return wheel->value(y, d);
  }
  return 0.0;
}

double WheelChannel::value(const std::vector<double>& y, const Data& d) const {
  if (vertical && contact_type >= 0) return d.force[static_cast<size_t>(contact_type)][static_cast<size_t>(contact_offset)];
  const auto terms = [&](int r) { return CoordinateTerms{dof[r].data(), coeff[r].data(), dof[r].size()}; };
  const CoordinateTerms rows[2] = {terms(place_rows[0]), terms(place_rows[1])};
  // As the kernels give the law its rails and curve (core/assembler/lateral_law_input.hpp).
  const LawInput<2> in = lateral_law_input(rows, y.data(), y.size() / 2, &d, rail, loads.empty() ? nullptr : loads.data());
  const ConnectorTypeInfo& info = connector_info(static_cast<ConnectorType>(law_type));
  if (per_wheel && quantity != Quantity::position && quantity != Quantity::yaw &&
      quantity != Quantity::angle_of_attack) {
    const CoordinateTerms all[4] = {terms(0), terms(1), terms(2), terms(3)};
    const WheelSideForces f =
        info.wheel_side(params.data(), mode, law_input<4>(all, y.data(), y.size() / 2, &d, vertical_rail, rail));
    if (quantity == Quantity::contact_angle) return f.contact_angle;
    if (quantity == Quantity::wheel_climb) return f.beyond_table ? 1.0 : 0.0;
    return vertical ? f.vertical : f.lateral;
  }
  if (quantity == Quantity::position || quantity == Quantity::yaw || quantity == Quantity::angle_of_attack) {
    // As the law reads its wheelset (track_relative.hpp): against the rails and the curve under the axle.
    TrackRelative r = track_relative(in, params[static_cast<size_t>(info.speed_slot)]);
    const TrackCurve c = on_track_curve(r, params.data() + info.curve_slot, in);
    if (quantity == Quantity::position) return r.y;
    if (quantity == Quantity::yaw) return r.psi;
    return c.k < 0.0 ? r.psi : -r.psi;  // the front to the outside: right of a left curve (k > 0) or of tangent track
  }
  const WheelPairForces f = connector_info(static_cast<ConnectorType>(law_type)).wheels(params.data(), mode, in);
  if (quantity == Quantity::contact_angle) return f.contact_angle[side];
  if (quantity == Quantity::wheel_climb) return f.beyond_table[side] ? 1.0 : 0.0;
  return vertical ? f.vertical[side] : f.lateral[side];
}

std::vector<HistoryChannel> all_history_channels(const Model& m) {
  std::vector<HistoryChannel> out;
  const std::vector<std::string> names = state_names(m);
  for (size_t i = 0; i < names.size(); ++i) {
    const bool rate = static_cast<int>(i) >= m.nq;
    const size_t k = i % static_cast<size_t>(m.nq);
    const std::string u = m.dof_unit(static_cast<int>(k));  // from the kind its body declares
    out.push_back({names[i], rate ? u + "/s" : u, HistoryChannel::Source::state, 0, static_cast<int>(i)});
  }
  for (int k = 0; k < m.nq; ++k) {
    out.push_back(
        {m.dof_names[k] + ".acc", std::string(m.dof_unit(k)) + "/s^2", HistoryChannel::Source::acceleration, 0, k});
  }
  for (size_t p = 0; p < m.points.size(); ++p) {
    const BodyPoint& bp = m.points[p];
    for (int axis = 0; axis < 2; ++axis) {
      if ((axis == 0 ? bp.vertical_dof : bp.lateral_dof).empty()) continue;  // the body cannot move it that way
      const std::string base = "point." + bp.body + "." + bp.name + (axis == 0 ? ".vertical" : ".lateral");
      const char* units[] = {"m", "m/s", "m/s^2"};
      const char* suffix[] = {"", ".rate", ".acc"};
      for (int order = 0; order < 3; ++order)
        out.push_back({base + suffix[order], units[order], HistoryChannel::Source::point, axis, static_cast<int>(p),
                       order, bp});
    }
  }
  for (int c = 0; c < m.rail_channels; ++c)
    out.push_back({"rail." + std::to_string(c / 2 + 1) + (c % 2 == 0 ? ".right" : ".left"), "m",
                   HistoryChannel::Source::rail, 0, c});
  for (int t = 0; t < static_cast<int>(ConnectorType::count); ++t) {
    const ConnectorBatch& b = m.batches[static_cast<size_t>(t)];
    for (int i = 0; i < b.count; ++i)
      for (int r = 0; r < b.rows_per; ++r) {
        // A law with several rows names them (the centreplate: vertical, lateral).
        const std::string& rn = connector_info(b.type).row_names[static_cast<size_t>(r)];
        const std::string row = rn.empty() ? "" : "." + rn;
        out.push_back({"force." + b.names[static_cast<size_t>(i)] + row, "N", HistoryChannel::Source::force, t,
                       i * b.rows_per + r});
      }
  }
  for (int i = 0; i < m.plugin_connectors.count; ++i)
    out.push_back({"force." + m.plugin_connectors.names[static_cast<size_t>(i)], "N",
                   HistoryChannel::Source::plugin_force, 0, i});
  const std::vector<MetricSource> contacts = metric_sources(m, MetricRole::wheel_load);
  for (const WheelsetSource& w : wheelset_sources(m)) {
    for (int side = 0; side < 2; ++side)
      for (bool vertical : {false, true}) {
        // The wheelset's law, or a per-wheel law's instance on this wheel.
        const MetricSource& law = w.per_wheel ? w.wheel[side] : w.law;
        const ConnectorBatch& b = m.batches[static_cast<size_t>(law.type)];
        const ConnectorTypeInfo& info = connector_info(law.type);
        auto c = std::make_shared<WheelChannel>();
        c->law_type = static_cast<int>(law.type);
        c->mode = b.law[static_cast<size_t>(law.index)];
        c->per_wheel = w.per_wheel;
        for (int r = 0; r < (w.per_wheel ? 4 : 2); ++r) {
          const int coord = b.coord[static_cast<size_t>(law.offset + r)];
          for (int k = m.coords.start[coord]; k < m.coords.start[coord + 1]; ++k) {
            c->dof[r].push_back(m.coords.dof[static_cast<size_t>(k)]);
            c->coeff[r].push_back(m.coords.coeff[static_cast<size_t>(k)]);
          }
          // A per-wheel law's rows that place the wheelset, by their declared axes.
          if (w.per_wheel && info.row_axes[static_cast<size_t>(r)] == RowAxis::lateral) c->place_rows[0] = r;
          if (w.per_wheel && info.row_axes[static_cast<size_t>(r)] == RowAxis::yaw) c->place_rows[1] = r;
        }
        if (w.per_wheel && info.uses_rail) c->vertical_rail = b.rail[static_cast<size_t>(law.index)];
        c->params.assign(b.p(law.index), b.p(law.index) + b.stride);
        c->side = side;
        c->rail = b.lateral_rail[static_cast<size_t>(law.index)];
        if (const int* lf = b.loads(law.index)) c->loads.assign(lf, lf + 4);
        c->vertical = vertical;
        if (w.contact[side] >= 0) {
          const MetricSource& k = contacts[static_cast<size_t>(w.contact[side])];
          c->contact_type = static_cast<int>(k.type);
          c->contact_offset = k.offset;
        }
        HistoryChannel h{"wheel." + w.name + (side == 0 ? ".left" : ".right") + (vertical ? ".vertical" : ".lateral"),
                         "N", HistoryChannel::Source::wheel};
        h.wheel = c;
        out.push_back(std::move(h));
        if (vertical) continue;
        auto a = std::make_shared<WheelChannel>(*c);  // the same law and wheel: its contact angle
        a->quantity = WheelChannel::Quantity::contact_angle;
        HistoryChannel ha{"wheel." + w.name + (side == 0 ? ".left" : ".right") + ".contact_angle", "rad",
                          HistoryChannel::Source::wheel};
        ha.wheel = std::move(a);
        out.push_back(std::move(ha));
        // Whether it stands past its law's contact table on its flange's side (1, else 0): a wheel climb.
        auto wc = std::make_shared<WheelChannel>(*c);
        wc->quantity = WheelChannel::Quantity::wheel_climb;
        HistoryChannel hw{"wheel." + w.name + (side == 0 ? ".left" : ".right") + ".wheel_climb", "1",
                          HistoryChannel::Source::wheel};
        hw.wheel = std::move(wc);
        out.push_back(std::move(hw));
        if (side != 0) continue;
        // The wheelset's place against the track, once per law.
        const std::pair<WheelChannel::Quantity, const char*> places[] = {
            {WheelChannel::Quantity::position, "lateral"},
            {WheelChannel::Quantity::yaw, "yaw"},
            {WheelChannel::Quantity::angle_of_attack, "angle_of_attack"}};
        for (const auto& [q, word] : places) {
          auto p = std::make_shared<WheelChannel>(*c);
          p->quantity = q;
          HistoryChannel hp{"wheelset." + w.name + "." + word, q == WheelChannel::Quantity::position ? "m" : "rad",
                            HistoryChannel::Source::wheel};
          hp.wheel = std::move(p);
          out.push_back(std::move(hp));
        }
      }
  }
  return out;
}

std::vector<HistoryChannel> default_history_channels(const Model& m) {
  std::vector<HistoryChannel> out;
  for (const auto& c : all_history_channels(m)) {
    const bool wanted = c.source == HistoryChannel::Source::state ||
                        (c.source == HistoryChannel::Source::force &&
                         connector_info(static_cast<ConnectorType>(c.type)).default_channel);
    if (wanted) out.push_back(c);
  }
  return out;
}

std::vector<HistoryChannel> select_history_channels(const Model& m, const std::vector<std::string>& patterns) {
  if (patterns.empty()) return default_history_channels(m);
  const std::vector<HistoryChannel> all = all_history_channels(m);
  std::vector<char> chosen(all.size(), 0);
  for (const auto& p : patterns) {
    bool any = false;
    for (size_t i = 0; i < all.size(); ++i)
      if (fnmatch(p.c_str(), all[i].name.c_str(), 0) == 0) chosen[i] = 1, any = true;
    if (!any)
      throw BadInput("--channels: '" + p + "' matches no channel (names: '<dof>', '<dof>.rate', '<dof>.acc', "
                     "'point.<body>.<point>.<vertical|lateral>[.rate|.acc]', 'rail.<axle>.<right|left>', 'force.<connector>', 'wheel.<law>.<left|right>.<lateral|vertical|contact_angle|wheel_climb>', 'wheelset.<law>.<lateral|yaw|angle_of_attack>'; `railcar describe` lists the DOFs and connectors)");
  }
  std::vector<HistoryChannel> out;
  for (size_t i = 0; i < all.size(); ++i)
    if (chosen[i]) out.push_back(all[i]);
  return out;
}

std::string truck_suffix(const std::string& rest_of_name) {
  std::string rest = rest_of_name;
  for (const char* word : {"_front", "_rear", "_middle", "_right", "_left"})
    if (rest.rfind(word, 0) == 0) rest = rest.substr(std::string(word).size());
  for (const char* word : {"_right", "_left"})
    if (rest.rfind(word, 0) == 0) rest = rest.substr(std::string(word).size());
  return rest.empty() || rest[0] != '_' ? std::string() : rest.substr(1);
}

Json plot_channels(const Model& m, const std::vector<HistoryChannel>& written) {
  // The carbody of the roll and bounce figures: the one body with role
  // "carbody" (its default points say so, BodyPoint::carbody), whatever its
  // name; a car of several carbodies (a consist, an articulated car) has
  // none, as before: one figure per carbody is `--channels`' job.
  std::set<std::string> carbodies;
  for (const BodyPoint& p : m.points)
    if (p.carbody) carbodies.insert(p.body);
  const std::string carbody = carbodies.size() == 1 ? *carbodies.begin() : std::string();
  auto state = [&](const DofKind& kind) {
    Json names = Json::array();
    const int k = carbody.empty() ? -1 : m.body_dof(carbody, kind);
    for (const auto& c : written)
      if (k >= 0 && c.source == HistoryChannel::Source::state && c.index == k) names.push_back(c.name);
    return names;
  };
  Json wheels = Json::object(), sidebearers = Json::array();
  for (const auto& c : written) {
    if (c.source != HistoryChannel::Source::force) continue;
    const ConnectorType t = static_cast<ConnectorType>(c.type);
    const ConnectorBatch& b = m.batch(t);
    const std::string& connector = b.names[static_cast<size_t>(c.index / b.rows_per)];
    const ReportGroup g = connector_info(t).report_group;
    if (g == ReportGroup::wheel_rail_contact) wheels[truck_suffix(connector.substr(std::min(connector.find('_'), connector.size())))].push_back(c.name);
    if (g == ReportGroup::sidebearer) sidebearers.push_back(c.name);
  }
  Json out = Json::object();
  out["carbody_roll"] = state(DofKind::rotation(Axis::x));
  out["carbody_vertical"] = state(DofKind::translation(Axis::z));
  out["wheel_rail_contact"] = wheels;
  out["sidebearer"] = sidebearers;
  return out;
}

}  // namespace railcar
