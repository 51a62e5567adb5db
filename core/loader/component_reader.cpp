#include "core/loader/loader_detail.hpp"

#include <algorithm>
#include <cctype>

#include "core/loader/decimal_sum.hpp"
#include "core/plugins/plugin_registry.hpp"

namespace railcar {
namespace loader_detail {

double FileReader::along(double x) const { return car_shift == 0.0 ? x : decimal_sum(x, car_shift); }

Eigen::Vector3d FileReader::placed(const Eigen::Vector3d& v, const Eigen::Vector3d& offset) const {
  Eigen::Vector3d p = v + offset;
  p.x() = along(p.x());
  return p;
}

/// Reads one [[body]], [[connector]] or [[constraint]] table. `offset` moves
/// positions from the truck frame to the car frame; `suffix` renames.
std::optional<ComponentSpec> FileReader::component(const toml::table& t, ComponentKind kind,
                                                   const Eigen::Vector3d& offset, const std::string& suffix,
                                                   const PluginConnectorLaw** law_out) {
  const char* kind_word = kind == ComponentKind::body ? "body" : kind == ComponentKind::connector ? "connector"
                                                                                                    : "constraint";
  ComponentSpec c;
  c.pos = at(t);
  const auto* name_node = t.get("name");
  if (!name_node || !name_node->is_string()) {
    diag.error(c.pos, kind_word, "missing key 'name' (a string)");
    return std::nullopt;
  }
  if (!check_name(*name_node, name_node->as_string()->get(), kind_word)) return std::nullopt;
  c.name = name_node->as_string()->get() + suffix;
  const std::string subject = std::string(kind_word) + " '" + c.name + "'";
  const auto* type_node = t.get("type");
  if (!type_node || !type_node->is_string()) {
    diag.error(c.pos, subject, "missing key 'type' (a string)");
    return std::nullopt;
  }
  const std::string type = type_node->as_string()->get();
  c.entry = find_component(type);
  const ComponentSchema* found = c.entry && c.entry->schema->kind == kind ? c.entry->schema : nullptr;
  if (!c.entry && kind == ComponentKind::connector) {
    // Not built in: a plugin connector law of that name (loaded by name if needed).
    try {
      if (const PluginConnectorLaw* law = find_plugin_connector_law(type)) {
        found = &law->schema;
        if (law_out) *law_out = law;
      }
    } catch (const PluginError& e) {
      diag.error(at(*type_node), subject, e.what());
      return std::nullopt;
    }
  }
  if (!found) {
    std::vector<std::string> names;
    for (const auto& e : component_registry())
      if (e.schema->kind == kind) names.push_back(e.schema->type);
    if (kind == ComponentKind::connector)
      for (const auto& n : plugin_registry().connector_law_names()) names.push_back(n);
    diag.error(at(*type_node), subject, "unknown " + std::string(kind_word) + " type '" + type + "'" + suggestion(type, names));
    return std::nullopt;
  }
  const ComponentSchema& schema = *found;

  // Structural keys of this kind, then the schema's parameters and choices.
  std::vector<std::string> allowed = {"name", "type"};
  if (kind == ComponentKind::body) allowed.insert(allowed.end(), {"position", "points"});
  if (kind == ComponentKind::connector) {
    allowed.insert(allowed.end(), {"a", "point"});
    if (schema.axes == ConnectorAxes::vertical_to_rail) allowed.push_back("rail");
    else allowed.push_back("b");
    if (schema.axes == ConnectorAxes::vertical_or_lateral) allowed.push_back("direction");
  }
  if (kind == ComponentKind::constraint) allowed.insert(allowed.end(), {"sideframe", "wheelsets"});
  add_schema_keys(schema, allowed);
  check_keys(t, subject, allowed);

  auto need = [&](const char* key) -> const toml::node* {
    const auto* n = t.get(key);
    if (!n) diag.error(c.pos, subject, std::string("missing required key '") + key + "'");
    return n;
  };
  auto body_ref = [&](const char* key, std::string& out, SourcePos& where) {
    if (const auto* n = need(key)) {
      if (auto w = word(*n, subject, key)) {
        out = (*w == "ground") ? *w : *w + suffix;
        where = at(*n);
      }
    }
  };
  if (kind == ComponentKind::body) {
    if (const auto* n = need("position"))
      if (auto v = vector3(*n, subject, "position")) c.position = placed(*v, offset);
    // Named points (docs/assembly-format.md): car-frame positions, moved with a truck like `position`.
    if (const auto* n = t.get("points")) {
      const auto* pts = n->as_table();
      if (!pts) diag.error(at(*n), subject, "key 'points': expected a table of name = [x, y, z] (car frame, m)");
      for (const auto& [key, node] : pts ? *pts : toml::table{}) {
        const std::string pname(key.str());
        const bool fine = !pname.empty() && std::all_of(pname.begin(), pname.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
        });
        if (!fine) {
          diag.error(at(node), subject, "key 'points': '" + pname + "' is not a point name: expected letters, digits, "
                                        "'_', '-' only (it names the channels point.<body>.<point>.*)");
          continue;
        }
        if (auto v = vector3(node, subject, "points." + pname)) c.points.emplace_back(pname, placed(*v, offset));
      }
    }
  }
  if (kind == ComponentKind::connector) {
    if (const auto* n = need("point"))
      if (auto v = vector3(*n, subject, "point")) c.position = placed(*v, offset);
    body_ref("a", c.a, c.a_pos);
    // The ground is only ever b: laws with a sign (d = u_b - u_a: a stop's
    // compression side, a sidebearer's gap) are written for a body at a.
    if (c.a == "ground")
      diag.error(c.a_pos, subject, "key 'a': 'ground' cannot be a: a is the body the connector acts on (d = u_b - u_a); "
                                   "name the body in a and \"ground\" in b");
    if (schema.axes == ConnectorAxes::vertical_to_rail) {
      if (const auto* n = need("rail"))
        if (auto w = word(*n, subject, "rail")) {
          c.rail = *w;
          if (c.rail != "left" && c.rail != "right") diag.error(at(*n), subject, "key 'rail': expected \"left\" or \"right\"");
        }
    } else {
      body_ref("b", c.b, c.b_pos);
      // d = u_b - u_a would be identically 0 (or, to ground, a spring from the ground to itself).
      if (!c.a.empty() && c.a == c.b)
        diag.error(c.b_pos, subject, "key 'b': connects '" + c.a + "' to itself (a and b must differ)");
    }
    if (schema.axes == ConnectorAxes::vertical_or_lateral) {
      if (const auto* n = need("direction"))
        if (auto w = word(*n, subject, "direction")) {
          c.direction = *w;
          c.direction_pos = at(*n);
          if (c.direction != "vertical" && c.direction != "lateral")
            diag.error(at(*n), subject, "key 'direction': expected \"vertical\" or \"lateral\"");
        }
    }
  }
  if (kind == ComponentKind::constraint) {
    body_ref("sideframe", c.sideframe, c.refs_pos);
    if (const auto* n = need("wheelsets")) {
      const auto* arr = n->as_array();
      bool names = arr && (arr->size() == 2 || arr->size() == 3);
      for (size_t i = 0; names && i < arr->size(); ++i) names = arr->get(i)->is_string();
      if (!names)
        diag.error(at(*n), subject,
                   "key 'wheelsets': expected [\"front\", \"rear\"] or [\"front\", \"middle\", \"rear\"] body names");
      else
        for (size_t i = 0; i < arr->size(); ++i) {
          c.wheelsets.push_back(arr->get(i)->as_string()->get() + suffix);
          c.wheelsets_pos.push_back(at(*arr->get(i)));
        }
    }
  }

  schema_values(t, schema, subject, c.pos, c.values);
  return c;
}

/// A validated connector of a plugin law: its parameters in schema order, then the law's own check.
void FileReader::plugin_connector(ComponentSpec c, const PluginConnectorLaw& law, AssemblySpec& spec) {
  PluginConnectorSpec pc;
  bool complete = true;  // a missing required parameter is already reported
  for (const auto& p : law.schema.parameters) {
    const auto it = c.values.numbers.find(p.key);
    complete = complete && it != c.values.numbers.end();
    pc.params.push_back(complete ? it->second : 0.0);
  }
  try {
    const std::string problem = complete ? law.check(pc.params) : "";
    if (!problem.empty()) diag.error(c.pos, "connector '" + c.name + "'", problem);
  } catch (const PluginError& e) {
    diag.error(c.pos, "connector '" + c.name + "'", e.what());
  }
  c.entry = nullptr;
  pc.base = std::move(c);
  pc.law = &law;
  spec.plugin_connectors.push_back(std::move(pc));
}

/// Reads the [[body]], [[connector]] and [[constraint]] arrays of `root` ([[repeat]] blocks expanded into them).
void FileReader::components(const toml::table& root, AssemblySpec& spec, const Eigen::Vector3d& offset,
                            const std::string& suffix) {
  const std::pair<const char*, ComponentKind> sections[] = {{"body", ComponentKind::body},
                                                           {"connector", ComponentKind::connector},
                                                           {"constraint", ComponentKind::constraint}};
  for (const auto& [section, kind] : sections) {
    const auto* node = root.get(section);
    if (!node) continue;
    const auto* arr = node->as_array();
    if (!arr || !arr->is_array_of_tables()) {
      diag.error(at(*node), section, std::string("expected an array of tables [[") + section + "]]");
      continue;
    }
    for (const auto& el : *arr) {
      const PluginConnectorLaw* law = nullptr;
      auto c = component(*el.as_table(), kind, offset, suffix, &law);
      if (!c) continue;
      if (law) {
        plugin_connector(std::move(*c), *law, spec);
        continue;
      }
      auto& list = kind == ComponentKind::body ? spec.bodies : kind == ComponentKind::connector ? spec.connectors
                                                                                                : spec.constraints;
      list.push_back(std::move(*c));
    }
  }
}

void check_unique_names(AssemblySpec& spec, Diagnostics& diag) {
  std::map<std::string, const ComponentSpec*> seen;
  auto add = [&](const ComponentSpec& c) {
    const auto [it, fresh] = seen.emplace(c.name, &c);
    if (!fresh)
      diag.error(c.pos, "'" + c.name + "'",
                 "duplicate name (first defined at " + it->second->pos.file + ":" +
                     std::to_string(it->second->pos.line) + ")");
  };
  for (const auto* list : {&spec.bodies, &spec.connectors, &spec.constraints})
    for (const auto& c : *list) add(c);
  for (const auto& pc : spec.plugin_connectors) add(pc.base);
}
}  // namespace loader_detail
}  // namespace railcar
