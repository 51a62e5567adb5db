// Whole-assembly checks the loader can make before any model is built: a body
// that nothing connects would fall freely (the run fails at ~0.45 s,
// docs/robustness.md); a connector row along an axis on which neither of its
// bodies moves at its point acts on nothing (a lateral spring between two
// wheelsets, an articulation's lateral row on a sideframe, a coupler's roll
// row between sideframes); a constraint must tie the kinds of body its
// component declares, each body once.
#include <algorithm>
#include <map>
#include <set>

#include "components/connectors/row_kinematics.hpp"
#include "core/loader/loader_detail.hpp"
#include "core/plugins/plugin_registry.hpp"

namespace railcar {
namespace loader_detail {

namespace {

const std::string& role_of(const ComponentSpec& body) {
  static const std::string none;
  const auto it = body.values.words.find("role");
  return it != body.values.words.end() ? it->second : none;
}

/// A constraint ties one subject (a sideframe) to distinct other bodies (its
/// wheelsets), each with the role its component declares (components/registry.hpp).
void check_constraint_bodies(const ComponentSpec& c, const std::map<std::string, const ComponentSpec*>& bodies,
                             Diagnostics& diag) {
  const std::string subject = "constraint '" + c.name + "'";
  auto check_role = [&](const std::string& name, const char* role, const SourcePos& at, const char* key) {
    const auto it = bodies.find(name);
    if (!role || it == bodies.end()) return;  // an unknown body is the assembler's message
    if (role_of(*it->second) != role)
      diag.error(at, subject,
                 std::string("key '") + key + "': body '" + name + "' (type '" + it->second->type() + "', role '" +
                     role_of(*it->second) + "') is not a " + role + ": expected a body with role \"" + role + "\"");
  };
  check_role(c.sideframe, c.entry->subject_role, c.refs_pos, "sideframe");
  std::set<std::string> seen;
  for (size_t i = 0; i < c.wheelsets.size(); ++i) {
    const std::string& w = c.wheelsets[i];
    const SourcePos& at = i < c.wheelsets_pos.size() ? c.wheelsets_pos[i] : c.refs_pos;
    if (!seen.insert(w).second) {
      diag.error(at, subject, "key 'wheelsets': '" + w + "' is listed twice (each wheelset carries the sideframe once)");
      continue;
    }
    if (w == c.sideframe) {
      diag.error(at, subject, "key 'wheelsets': '" + w + "' is the sideframe itself");
      continue;
    }
    check_role(w, c.entry->on_role, at, "wheelsets");
  }
}

}  // namespace

void check_connectivity(const AssemblySpec& spec, Diagnostics& diag) {
  std::map<std::string, const ComponentSpec*> bodies;
  for (const auto& b : spec.bodies) bodies.emplace(b.name, &b);
  std::map<std::string, BodyModel> models;  // built once, for the rows' kinematics
  auto model = [&](const std::string& name) -> const BodyModel* {
    const auto it = bodies.find(name);
    if (it == bodies.end()) return nullptr;  // "ground", a rail, or an unknown name (the assembler's message)
    auto m = models.find(name);
    if (m == models.end()) m = models.emplace(name, it->second->entry->build_body(it->second->values, it->second->position)).first;
    return &m->second;
  };
  auto moves = [&](const std::string& name, const Eigen::Vector3d& p, RowAxis ax) {
    const BodyModel* m = model(name);
    return m && !along_row(*m, p, ax).dof.empty();
  };
  std::set<std::string> connected;
  // Each row of a connector (`rows` of them, row names `row_names` for a several-row law).
  auto connector = [&](const ComponentSpec& c, const std::string& type, int rows, const std::vector<std::string>& row_names,
                       auto axis_of_row) {
    connected.insert(c.a);
    connected.insert(c.b);
    const bool to_rail = !c.rail.empty();
    const bool known = bodies.count(c.a) && (to_rail || c.b.empty() || c.b == "ground" || bodies.count(c.b));
    if (!known) return;
    const std::string other = to_rail ? "the " + c.rail + " rail" : "'" + c.b + "'";
    for (int r = 0; r < rows; ++r) {
      const RowAxis ax = axis_of_row(r);
      if (moves(c.a, c.position, ax) || (!to_rail && moves(c.b, c.position, ax))) continue;
      const std::string word = axis_word(ax);
      if (rows == 1 && ax == RowAxis::lateral)  // the axis was the file's choice: point at it
        diag.error(c.direction_pos, "connector '" + c.name + "'",
                   "key 'direction': lateral, but neither '" + c.a + "' nor " + other + " has a lateral freedom " +
                       "(a lateral connector between them would act on nothing)");
      else
        diag.error(c.pos, "connector '" + c.name + "'",
                   (rows == 1 ? std::string("its ") + word + " row" : "its row '" + row_names[r] + "'") +
                       " acts on nothing: neither '" + c.a + "' nor " + other + " has a " + word +
                       " freedom at its point (type '" + type + "' between these bodies)");
    }
  };
  for (const auto& c : spec.connectors) {
    const ConnectorTypeInfo& info = connector_info(c.entry->connector);
    connector(c, c.type(), info.rows, info.row_names, [&](int r) { return row_axis(info, r, c.direction); });
  }
  for (const auto& pc : spec.plugin_connectors)
    connector(pc.base, pc.law->type, 1, {}, [&](int) { return direction_axis(pc.base.direction); });
  for (const auto& c : spec.constraints) {
    connected.insert(c.sideframe);
    for (const auto& w : c.wheelsets) connected.insert(w);
    check_constraint_bodies(c, bodies, diag);
  }
  for (const auto& b : spec.bodies)
    if (!connected.count(b.name))
      diag.error(b.pos, "body '" + b.name + "'",
                 "nothing connects it: no connector or constraint names it (in a, b, sideframe or wheelsets), "
                 "so it would fall freely");
}

}  // namespace loader_detail
}  // namespace railcar
