#include "core/loader/toml_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <toml++/toml.h>

#include "components/schema/physical_bounds.hpp"
#include "components/schema/solver_schema.hpp"

#include "core/loader/set_override.hpp"
#include "core/plugins/plugin_connectors.hpp"
#include "core/plugins/plugin_registry.hpp"

namespace railcar {

namespace fs = std::filesystem;

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace {

using Params = std::map<std::string, double>;

/// Numbers in messages: "1e+300", "0.007", "nan" (std::to_string prints 1e300 with 301 digits).
std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// The node's own file when TOML++ knows it (nodes merged from an `extends` base).
SourcePos pos_of(const toml::source_region& r, const std::string& file) {
  return {r.path ? *r.path : file, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_d = 3;  // suggest only close matches (at most 2 edits)
  for (const auto& c : candidates) {
    const int d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

/// One file being read: its path (as given in messages), its parameters, the diagnostics sink.
struct FileReader {
  std::string file;
  Params params;
  Diagnostics& diag;

  SourcePos at(const toml::node& n) const { return pos_of(n.source(), file); }

  std::optional<double> number(const toml::node& n, const std::string& subject, const std::string& key) {
    if (n.is_number()) {
      // TOML allows nan and inf; no railcar number may be either.
      const double v = *n.value<double>();
      if (std::isfinite(v)) return v;
      diag.error(at(n), subject, "key '" + key + "': value " + fmt(v) + " is not a finite number");
      return std::nullopt;
    }
    if (const auto* s = n.as_string()) {
      // "$name" or "-$name": a number from the file's [parameters] (or the truck's overrides).
      const std::string& text = s->get();
      const bool negate = text.rfind("-$", 0) == 0;
      if (negate || text.rfind("$", 0) == 0) {
        const std::string name = text.substr(negate ? 2 : 1);
        const auto it = params.find(name);
        if (it != params.end()) return negate ? -it->second : it->second;
        std::vector<std::string> names;
        for (const auto& [k, v] : params) names.push_back(k);
        diag.error(at(n), subject, "key '" + key + "': unknown parameter '" + name + "'" + suggestion(name, names));
        return std::nullopt;
      }
    }
    diag.error(at(n), subject, "key '" + key + "': expected a number or \"$parameter\"");
    return std::nullopt;
  }

  std::optional<std::string> word(const toml::node& n, const std::string& subject, const std::string& key) {
    if (const auto* s = n.as_string()) return s->get();
    diag.error(at(n), subject, "key '" + key + "': expected a string");
    return std::nullopt;
  }

  std::optional<Eigen::Vector3d> vector3(const toml::node& n, const std::string& subject, const std::string& key) {
    const auto* arr = n.as_array();
    if (!arr || arr->size() != 3) {
      diag.error(at(n), subject, "key '" + key + "': expected [x, y, z] in metres");
      return std::nullopt;
    }
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      const auto x = number(*arr->get(i), subject, key);
      if (!x) return std::nullopt;
      if (std::abs(*x) > bounds::kMaxLength) {
        diag.error(at(*arr->get(i)), subject, "key '" + key + "': coordinate " + fmt(*x) + " m is beyond " +
                                                  fmt(bounds::kMaxLength) + " m from the car centre");
        return std::nullopt;
      }
      v[i] = *x;
    }
    return v;
  }

  /// Reads `[parameters]` of this file into params (existing entries, i.e. overrides, win).
  void read_parameters(const toml::table& root) {
    const auto* t = root.get_as<toml::table>("parameters");
    if (!t) return;
    for (auto&& [k, v] : *t) {
      const std::string key(k.str());
      if (params.count(key)) continue;
      if (!v.is_number()) {
        diag.error(at(v), "parameters", "key '" + key + "': expected a number");
        continue;
      }
      const double x = *v.value<double>();
      if (!std::isfinite(x))
        diag.error(at(v), "parameters", "key '" + key + "': value " + fmt(x) + " is not a finite number");
      else if (std::abs(x) > bounds::kMaxParameter)
        diag.error(at(v), "parameters", "key '" + key + "': value " + fmt(x) + " is beyond the bound |x| <= " +
                                            fmt(bounds::kMaxParameter) + " of any parameter (SI units)");
      else
        params[key] = x;
    }
  }

  void check_keys(const toml::table& t, const std::string& subject, const std::vector<std::string>& allowed) {
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        diag.error(pos_of(k.source(), file), subject, "unknown key '" + key + "'" + suggestion(key, allowed));
    }
  }

  /// Reads one [[body]], [[connector]] or [[constraint]] table. `offset` moves
  /// positions from the truck frame to the car frame; `suffix` renames.
  std::optional<ComponentSpec> component(const toml::table& t, ComponentKind kind, const Eigen::Vector3d& offset,
                                         const std::string& suffix, const PluginConnectorLaw** law_out = nullptr) {
    const char* kind_word = kind == ComponentKind::body ? "body" : kind == ComponentKind::connector ? "connector"
                                                                                                      : "constraint";
    ComponentSpec c;
    c.pos = pos_of(t.source(), file);
    const auto* name_node = t.get("name");
    if (!name_node || !name_node->is_string()) {
      diag.error(c.pos, kind_word, "missing key 'name' (a string)");
      return std::nullopt;
    }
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
    if (kind == ComponentKind::body) allowed.push_back("position");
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
        if (auto v = vector3(*n, subject, "position")) c.position = *v + offset;
    }
    if (kind == ComponentKind::connector) {
      if (const auto* n = need("point"))
        if (auto v = vector3(*n, subject, "point")) c.position = *v + offset;
      body_ref("a", c.a, c.a_pos);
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
          for (size_t i = 0; i < arr->size(); ++i) c.wheelsets.push_back(arr->get(i)->as_string()->get() + suffix);
      }
    }

    schema_values(t, schema, subject, c.pos, c.values);
    return c;
  }

  static void add_schema_keys(const ComponentSchema& schema, std::vector<std::string>& allowed) {
    for (const auto& p : schema.parameters) allowed.push_back(p.key);
    for (const auto& [key, words] : schema.choices) allowed.push_back(key);
    for (const auto& x : schema.texts) allowed.push_back(x.key);
  }

  /// The one validation of schema values, for components, plugin connector laws
  /// and track generators alike: required keys present, numbers in range (and
  /// whole where the schema says so), choices among their words, texts strings
  /// (paths relative to the file holding the key); then the defaults.
  void schema_values(const toml::table& t, const ComponentSchema& schema, const std::string& subject,
                     const SourcePos& table_pos, ParameterValues& out) {
    for (const auto& p : schema.parameters) {
      const auto* n = t.get(p.key);
      if (!n) {
        if (p.required()) diag.error(table_pos, subject, "missing required parameter '" + p.key + "' [" + p.unit + "]: " + p.doc);
        continue;
      }
      const auto v = number(*n, subject, p.key);
      if (!v) continue;
      if (!p.in_range(*v)) {
        diag.error(at(*n), subject, "key '" + p.key + "': value " + fmt(*v) + " out of range [" + fmt(p.min) + ", " +
                                        fmt(p.max) + "] " + p.unit);
        continue;
      }
      if (p.integer && std::floor(*v) != *v) {
        diag.error(at(*n), subject, "key '" + p.key + "': expected a whole number, got " + fmt(*v));
        continue;
      }
      out.numbers[p.key] = *v;
    }
    for (const auto& [key, words] : schema.choices) {
      const auto* n = t.get(key);
      if (!n) continue;
      std::optional<std::string> w;
      if (const auto* b = n->as_boolean()) w = b->get() ? "true" : "false";  // `vertical = false`
      else w = word(*n, subject, key);
      if (!w) continue;
      if (std::find(words.begin(), words.end(), *w) == words.end()) {
        std::string list;
        for (const auto& x : words) list += (list.empty() ? "" : ", ") + x;
        diag.error(at(*n), subject, "key '" + key + "': '" + *w + "' is not one of " + list);
        continue;
      }
      out.words[key] = *w;
    }
    for (const auto& x : schema.texts) {
      const auto* n = t.get(x.key);
      if (!n) {
        if (!x.fallback) diag.error(table_pos, subject, "missing required parameter '" + x.key + "' (text): " + x.doc);
        continue;
      }
      auto w = word(*n, subject, x.key);
      if (!w) continue;
      if (x.is_path) {
        // Relative to the file holding the key; command-line values ("--track-param") to the working directory.
        const std::string holder = at(*n).file;
        const fs::path path(*w);
        if (path.is_relative() && holder.rfind("--", 0) != 0) w = (fs::path(holder).parent_path() / path).string();
      }
      out.words[x.key] = *w;
    }
    fill_defaults(schema, out);
  }

  /// A validated connector of a plugin law: its parameters in schema order, then the law's own check.
  void plugin_connector(ComponentSpec c, const PluginConnectorLaw& law, AssemblySpec& spec) {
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

  /// Reads the [[body]], [[connector]] and [[constraint]] arrays of `root`.
  void components(const toml::table& root, AssemblySpec& spec, const Eigen::Vector3d& offset,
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
};

std::optional<toml::table> parse(const fs::path& path, const std::string& shown, Diagnostics& diag,
                                 const SourcePos& referenced_at) {
  const SourcePos where = referenced_at.file.empty() ? SourcePos{shown, 1, 1} : referenced_at;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    // ec: why it cannot even be looked at (a symbolic link loop); else it is not there.
    diag.error(where, "", "cannot open assembly file '" + shown + "'" + (ec ? ": " + ec.message() : ""));
    return std::nullopt;
  }
  if (fs::is_directory(path, ec)) {
    diag.error(where, "", "cannot read assembly file '" + shown + "': it is a directory");
    return std::nullopt;
  }
  if (!fs::is_regular_file(path, ec)) {  // a pipe or a device: reading could block for ever
    diag.error(where, "", "cannot read assembly file '" + shown + "': not a regular file");
    return std::nullopt;
  }
  if (!std::ifstream(path)) {  // TOML++ would call this a syntax error
    diag.error(where, "", "cannot read assembly file '" + shown + "' (no read permission?)");
    return std::nullopt;
  }
  try {
    return toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    diag.error(pos_of(e.source(), shown), "", std::string("TOML syntax: ") + std::string(e.description()));
    return std::nullopt;
  }
}

/// `extends = "base.toml"`: the base is read first and this file's tables are
/// merged over it (tables key by key, arrays such as [[truck]] replaced whole).
/// Nodes are moved, not copied: a TOML++ copy loses the node's source position.
/// `top`: an overlay's [rail] that names a `type` or `generator` replaces the
/// base's whole (a new rail input; the base's keys belong to the old one).
void merge_into(toml::table& base, toml::table& over, bool top = true) {
  for (auto&& [k, v] : over) {
    if (k.str() == "extends") continue;
    auto* bt = base.get_as<toml::table>(k.str());
    const bool new_rail = top && k.str() == "rail" && v.is_table() &&
                          (v.as_table()->contains("type") || v.as_table()->contains("generator"));
    if (bt && v.is_table() && !new_rail)
      merge_into(*bt, *v.as_table(), false);
    else
      base.insert_or_assign(k, std::move(v));
  }
}

/// The file's identity for cycle checks: the same file by any path.
fs::path identity(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

/// " -> " joined file names of a chain, for cycle messages.
std::string chain_text(const std::vector<fs::path>& chain, const fs::path& last) {
  std::string s;
  for (const auto& p : chain) s += p.filename().string() + " -> ";
  return s + last.filename().string();
}

/// Parses `path`, following a chain of `extends` (relative to each file).
/// `chain` holds the files already on the chain (identities): a file that
/// extends one of them is a cycle, reported before it is read again.
std::optional<toml::table> parse_with_extends(const fs::path& path, Diagnostics& diag, const SourcePos& at,
                                              std::vector<fs::path>& chain) {
  const fs::path id = identity(path);
  if (std::find(chain.begin(), chain.end(), id) != chain.end()) {
    diag.error(at, "", "key 'extends': a cycle of overlays (" + chain_text(chain, id) + ")");
    return std::nullopt;
  }
  chain.push_back(id);
  auto root = parse(path, path.string(), diag, at);
  if (!root) return std::nullopt;
  const auto* ext = root->get("extends");
  if (!ext) return root;
  const SourcePos ext_pos = pos_of(ext->source(), path.string());
  if (!ext->is_string()) {
    diag.error(ext_pos, "", "key 'extends': expected a file name");
    return std::nullopt;
  }
  auto base = parse_with_extends(path.parent_path() / ext->as_string()->get(), diag, ext_pos, chain);
  if (!base) return std::nullopt;
  merge_into(*base, *root);
  return base;
}

void read_solver(FileReader& r, const toml::table& root, AssemblySpec& spec) {
  const auto* t = root.get_as<toml::table>("solver");
  if (!t) return;
  // The numbers and their bounds are declared once (components/schema/solver_schema.cpp).
  const ComponentSchema& schema = solver_schema();
  std::vector<std::string> allowed;
  FileReader::add_schema_keys(schema, allowed);
  r.check_keys(*t, "solver", allowed);
  ParameterValues v;
  r.schema_values(*t, schema, "solver", r.at(*t), v);
  if (const auto it = v.words.find("numerics"); it != v.words.end()) spec.solver.numerics = it->second;
  // start only when given: otherwise load_assembly decides from [initial_state].
  if (t->get("start"))
    if (const auto it = v.words.find("start"); it != v.words.end()) spec.solver.start = it->second;
  const std::pair<const char*, double*> numbers[] = {{"gravity", &spec.solver.gravity},
                                                    {"step", &spec.solver.step},
                                                    {"duration", &spec.solver.duration},
                                                    {"speed", &spec.solver.speed}};
  for (const auto& [key, out] : numbers)
    if (const auto it = v.numbers.find(key); it != v.numbers.end()) *out = it->second;
}

void read_rail(FileReader& r, const toml::table& root, AssemblySpec& spec) {
  const auto* t = root.get_as<toml::table>("rail");
  if (!t) return;
  if (const auto* g = t->get("generator")) {
    // A plugin track generator: the table's other keys are its parameters.
    const auto name = r.word(*g, "rail", "generator");
    if (!name) return;
    spec.rail.generator = *name;
    spec.rail.generator_pos = r.at(*g);
    if (const auto* ty = t->get("type"))
      r.diag.error(r.at(*ty), "rail", "key 'type': give either 'type' (a built-in rail input) or 'generator', not both");
    const PluginTrackGenerator* gen = nullptr;
    try {
      gen = plugin_registry().generator(*name);
    } catch (const PluginError& e) {
      r.diag.error(r.at(*g), "rail", e.what());
      return;
    }
    if (!gen) {
      r.diag.error(r.at(*g), "rail", "unknown track generator '" + *name + "': no loaded plugin provides it and no " +
                                         *name + ".so is on the plugin search path" +
                                         suggestion(*name, plugin_registry().generator_names()));
      return;
    }
    spec.rail.generator_entry = gen;
    std::vector<std::string> allowed = {"generator", "start_distance"};
    FileReader::add_schema_keys(gen->schema, allowed);
    r.check_keys(*t, "rail", allowed);
    if (const auto* n = t->get("start_distance"))
      if (auto v = r.number(*n, "rail", "start_distance")) spec.rail.start_distance = *v;
    r.schema_values(*t, gen->schema, "rail", r.at(*g), spec.rail.generator_values);
    return;
  }
  r.check_keys(*t, "rail", {"type", "generator", "track_class", "seed", "amplitude", "period"});
  if (const auto* n = t->get("type"))
    if (auto w = r.word(*n, "rail", "type")) {
      if (*w != "listing_random" && *w != "harmonic" && *w != "flat")
        r.diag.error(r.at(*n), "rail", "key 'type': '" + *w + "' is not one of listing_random, harmonic, flat "
                                       "(plugin track generators: generator = \"NAME\")");
      else
        spec.rail.type = *w;
    }
  if (const auto* n = t->get("track_class"))
    if (auto v = r.number(*n, "rail", "track_class")) {
      if (*v != 4 && *v != 5 && *v != 6) r.diag.error(r.at(*n), "rail", "key 'track_class': expected 4, 5 or 6");
      else spec.rail.track_class = static_cast<int>(*v);
    }
  if (const auto* n = t->get("seed"))
    if (auto v = r.number(*n, "rail", "seed")) spec.rail.seed = *v;
  // Harmonic input (docs/robustness.md): an amplitude beyond a clearance-sized
  // 1 m or a period outside [0.1 m, 1 km] is a typo.
  auto bounded = [&](const char* key, double lo, double hi, double& out) {
    const auto* n = t->get(key);
    if (!n) return;
    const auto v = r.number(*n, "rail", key);
    if (!v) return;
    if (*v < lo || *v > hi)
      r.diag.error(r.at(*n), "rail", std::string("key '") + key + "': value " + fmt(*v) + " out of range [" + fmt(lo) +
                                         ", " + fmt(hi) + "] m");
    else
      out = *v;
  };
  bounded("amplitude", 0.0, bounds::kMaxClearance, spec.rail.amplitude);
  bounded("period", 0.1, bounds::kMaxLength, spec.rail.period);
}

/// `[plugins] load = ["name", "../lib/libfoo.so"]`: libraries loaded before any
/// type is resolved; names along the search path, paths relative to the file
/// holding the key.
void read_plugins(FileReader& r, const toml::table& root, AssemblySpec& spec) {
  const auto* t = root.get_as<toml::table>("plugins");
  if (!t) return;
  r.check_keys(*t, "plugins", {"load"});
  const auto* n = t->get("load");
  if (!n) return;
  const auto* arr = n->as_array();
  if (!arr) {
    r.diag.error(r.at(*n), "plugins", "key 'load': expected an array of library names or paths");
    return;
  }
  for (const auto& el : *arr) {
    const auto* str = el.as_string();
    if (!str) {
      r.diag.error(r.at(el), "plugins", "key 'load': expected a library name or path (a string)");
      continue;
    }
    const fs::path holder(r.at(el).file);
    try {
      spec.plugin_libraries.push_back(plugin_registry().load(str->get(), holder.parent_path()));
    } catch (const PluginError& e) {
      r.diag.error(r.at(el), "plugins", e.what());
    }
  }
}

/// --track NAME and --track-param key=value (core/app): written into the [rail]
/// table as if the file had them, with source positions "--track:1:C" and
/// "--track-param:N:C" (N = which --track-param, C = the column in its text).
void apply_track_options(toml::table& root, const LoadOptions& o, Diagnostics& diag) {
  if (!o.track.empty()) {
    toml::table rail;
    try {
      rail = toml::parse("generator = \"" + o.track + "\"", std::string_view("--track"));
    } catch (const toml::parse_error& e) {
      diag.error({"--track", 1, 1}, "", "bad generator name '" + o.track + "'");
      return;
    }
    root.insert_or_assign("rail", std::move(rail));
  }
  if (o.track_params.empty()) return;
  if (!root.get_as<toml::table>("rail")) root.insert_or_assign("rail", toml::table{});
  toml::table& rail = *root.get_as<toml::table>("rail");
  for (size_t i = 0; i < o.track_params.size(); ++i) {
    const std::string& kv = o.track_params[i];
    const int line = static_cast<int>(i) + 1;
    const size_t eq = kv.find('=');
    const std::string key = kv.substr(0, eq);
    const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
    if (eq == std::string::npos || !bare) {
      diag.error({"--track-param", line, 1}, "rail", "expected key=value, got '" + kv + "'");
      continue;
    }
    // Lines before it make the parsed node's line the option's number.
    const std::string pad(i, '\n');
    toml::table one;
    try {
      one = toml::parse(pad + kv, std::string_view("--track-param"));
    } catch (const toml::parse_error&) {
      // Not a TOML value (a bare file name): the text itself, as a string.
      std::string quoted;
      for (char ch : kv.substr(eq + 1)) quoted += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
      try {
        one = toml::parse(pad + key + "=\"" + quoted + "\"", std::string_view("--track-param"));
      } catch (const toml::parse_error&) {
        diag.error({"--track-param", line, 1}, "rail", "cannot read '" + kv + "'");
        continue;
      }
    }
    for (auto&& [k, v] : one) rail.insert_or_assign(k, std::move(v));  // a copy would lose the source position
  }
  if (!rail.get("generator"))
    diag.error({"--track-param", 1, 1}, "rail", "--track-param needs a track generator (--track NAME or [rail] generator)");
}

/// `[options] set = { "TYPE.KEY" = value }`: KEY (a parameter or a choice of
/// TYPE's schema, validated by it) set on every body, connector or constraint of
/// built-in type TYPE, over the value each file gave. One overlay line then
/// switches a law or an option on for the whole car.
void apply_type_settings(FileReader& r, const toml::table& set, AssemblySpec& spec) {
  for (auto&& [k, v] : set) {
    const std::string full(k.str());
    const SourcePos where = pos_of(k.source(), r.file);
    const auto dot = full.find('.');
    const RegistryEntry* entry = dot == std::string::npos ? nullptr : find_component(full.substr(0, dot));
    if (!entry) {
      r.diag.error(where, "options", "key 'set': '" + full + "' is not TYPE.KEY of a built-in component type");
      continue;
    }
    const ComponentSchema& schema = *entry->schema;
    const std::string key = full.substr(dot + 1);
    std::optional<double> number;
    std::optional<std::string> word;
    if (const ParameterSpec* p = schema.find(key)) {
      number = r.number(v, "options", full);
      if (number && !p->in_range(*number)) {
        r.diag.error(r.at(v), "options", "key '" + full + "': value " + std::to_string(*number) + " out of range [" +
                                             std::to_string(p->min) + ", " + std::to_string(p->max) + "] " + p->unit);
        number.reset();
      }
      if (!number) continue;
    } else if (const auto c = schema.choices.find(key); c != schema.choices.end()) {
      if (const auto* b = v.as_boolean()) word = b->get() ? "true" : "false";
      else word = r.word(v, "options", full);
      if (word && std::find(c->second.begin(), c->second.end(), *word) == c->second.end()) {
        std::string list;
        for (const auto& x : c->second) list += (list.empty() ? "" : ", ") + x;
        r.diag.error(r.at(v), "options", "key '" + full + "': '" + *word + "' is not one of " + list);
        word.reset();
      }
      if (!word) continue;
    } else {
      r.diag.error(where, "options", "key 'set': '" + schema.type + "' has no parameter or choice '" + key + "'");
      continue;
    }
    for (auto* list : {&spec.bodies, &spec.connectors, &spec.constraints})
      for (auto& c : *list)
        if (c.entry == entry) {
          if (number) c.values.numbers[key] = *number;
          else c.values.words[key] = *word;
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

}  // namespace

LoadResult load_assembly(const fs::path& car_file, const LoadOptions& options) {
  LoadResult out;
  Diagnostics& diag = out.diagnostics;
  AssemblySpec& spec = out.spec;
  spec.file = car_file.string();
  std::vector<fs::path> chain;  // the car file and its bases: no truck file may be one of them
  auto root = parse_with_extends(car_file, diag, {}, chain);
  if (!root) return out;
  apply_track_options(*root, options, diag);
  SetOverrides sets(options.sets, diag);
  sets.apply_to_car(*root);

  FileReader car{spec.file, {}, diag};
  car.check_keys(*root, "", {"car", "parameters", "solver", "rail", "options", "initial_state", "body", "truck",
                             "connector", "constraint", "extends", "plugins"});
  // A section of the wrong TOML type would otherwise be skipped in silence.
  for (const char* key : {"car", "parameters", "solver", "rail", "options", "initial_state", "plugins"})
    if (const auto* n = root->get(key); n && !n->is_table())
      diag.error(car.at(*n), "", std::string("key '") + key + "': expected a table [" + key + "]");
  if (const auto* n = root->get("truck"); n && !(n->is_array() && n->as_array()->is_array_of_tables()))
    diag.error(car.at(*n), "truck", "expected an array of tables [[truck]]");
  car.read_parameters(*root);
  read_plugins(car, *root, spec);  // first: plugins provide types used below
  if (const auto* d = root->get_as<toml::table>("car")) {
    car.check_keys(*d, "car", {"description"});
    if (const auto* n = d->get("description")) {
      if (const auto* s = n->as_string()) spec.description = s->get();
      else diag.error(car.at(*n), "car", "key 'description': expected a string");
    }
  }
  read_solver(car, *root, spec);
  read_rail(car, *root, spec);
  car.components(*root, spec, Eigen::Vector3d::Zero(), "");

  // Trucks: each [[truck]] reads its sub-assembly file with its own offset and suffix.
  if (const auto* trucks = root->get_as<toml::array>("truck")) {
    for (const auto& el : *trucks) {
      const auto* t = el.as_table();
      if (!t) continue;
      car.check_keys(*t, "truck", {"name", "file", "position", "parameters"});
      const auto* name = t->get_as<std::string>("name");
      const auto* file = t->get_as<std::string>("file");
      const std::string subject = "truck '" + (name ? name->get() : std::string("?")) + "'";
      if (!name || !file) {
        diag.error(pos_of(t->source(), spec.file), subject, "expected keys 'name' and 'file' (strings)");
        continue;
      }
      Eigen::Vector3d offset = Eigen::Vector3d::Zero();
      if (const auto* p = t->get("position"))
        if (auto v = car.vector3(*p, subject, "position")) offset = *v;
      // Relative to the file that holds this [[truck]] (a base reached through `extends`, or the car file).
      const fs::path holder = file->source().path ? fs::path(*file->source().path) : car_file;
      const fs::path truck_path = holder.parent_path() / file->get();
      const SourcePos file_pos = pos_of(file->source(), spec.file);
      if (std::find(chain.begin(), chain.end(), identity(truck_path)) != chain.end()) {
        diag.error(file_pos, subject, "key 'file': '" + file->get() + "' is the car file itself or one of its bases "
                                      "(a car cannot include itself as a truck)");
        continue;
      }
      auto troot = parse(truck_path, truck_path.string(), diag, file_pos);
      if (!troot) continue;
      // Sub-assemblies do not nest: [truck] is the truck file's description.
      if (const auto* inner = troot->get("truck"); inner && !inner->is_table()) {
        diag.error(pos_of(inner->source(), truck_path.string()), "",
                   "key 'truck': a truck file's [truck] is its description table; truck files cannot include "
                   "[[truck]] sub-assemblies");
        continue;
      }
      sets.apply_to_truck(*troot, name->get());
      FileReader truck{truck_path.string(), {}, diag};
      if (const auto* n = t->get("parameters"); n && !n->is_table())
        diag.error(car.at(*n), subject, "key 'parameters': expected a table { NAME = value }");
      if (const auto* over = t->get_as<toml::table>("parameters"))
        for (auto&& [k, v] : *over)
          if (auto x = car.number(v, subject, std::string(k.str()))) truck.params[std::string(k.str())] = *x;
      truck.check_keys(*troot, "", {"truck", "parameters", "body", "connector", "constraint"});
      truck.read_parameters(*troot);
      // An override the truck file does not declare: at the override's key (a
      // `--set truck.<name>.parameters.<NAME>` included), with a suggestion.
      if (const auto* over = t->get_as<toml::table>("parameters")) {
        const auto* declared = troot->get_as<toml::table>("parameters");
        std::vector<std::string> names;
        if (declared)
          for (auto&& [k, v] : *declared) names.emplace_back(k.str());
        for (auto&& [k, v] : *over)
          if (!declared || !declared->get(k.str()))
            diag.error(pos_of(k.source(), spec.file), subject,
                       "parameter '" + std::string(k.str()) + "' is not declared in " + truck_path.string() +
                           suggestion(std::string(k.str()), names));
      }
      truck.components(*troot, spec, offset, "_" + name->get());
    }
  }

  if (const auto* init = root->get_as<toml::table>("initial_state"))
    for (auto&& [k, v] : *init)
      if (auto x = car.number(v, "initial_state", std::string(k.str()))) {
        if (std::abs(*x) > bounds::kMaxInitialOffset) {
          diag.error(car.at(v), "initial_state", "key '" + std::string(k.str()) + "': value " + fmt(*x) +
                                                     " is beyond the bound |q0| <= " + fmt(bounds::kMaxInitialOffset) +
                                                     " (m or rad) of an initial position");
          continue;
        }
        spec.initial_state[std::string(k.str())] = *x;
        spec.initial_state_pos[std::string(k.str())] = pos_of(k.source(), spec.file);
      }

  // [solver] start: the file's choice, else the initial state where one is given, else rest.
  if (spec.solver.start.empty()) spec.solver.start = root->get("initial_state") ? "initial_state" : "rest";

  // options.set: one key on every component of a type (the corrected-physics overlays).
  if (const auto* opts = root->get_as<toml::table>("options"))
    if (const auto* set = opts->get_as<toml::table>("set")) apply_type_settings(car, *set, spec);

  // options.omit_types: drop connectors of the named types (e.g. the Stucki dampers).
  if (const auto* opts = root->get_as<toml::table>("options")) {
    car.check_keys(*opts, "options", {"omit_types", "set"});
    if (const auto* n = opts->get("omit_types"); n && !n->is_array())
      diag.error(car.at(*n), "options", "key 'omit_types': expected an array of connector type names");
    if (const auto* omit = opts->get_as<toml::array>("omit_types"))
      for (const auto& el : *omit) {
        const auto* s = el.as_string();
        if (!s || (!find_component(s->get()) && !plugin_registry().find_connector_law(s->get()))) {
          diag.error(pos_of(el.source(), spec.file), "options", "key 'omit_types': unknown component type");
          continue;
        }
        std::erase_if(spec.connectors, [&](const ComponentSpec& c) { return c.type() == s->get(); });
        std::erase_if(spec.plugin_connectors, [&](const PluginConnectorSpec& c) { return c.law->type == s->get(); });
      }
  }
  sets.report_unapplied();
  check_unique_names(spec, diag);
  if (diag.ok() && spec.bodies.empty())
    diag.error({spec.file, 1, 1}, "", "no bodies: the assembly has no [[body]] and no [[truck]] (an empty file?)");
  return out;
}

}  // namespace railcar
