#include "core/loader/toml_loader.hpp"

#include <algorithm>
#include <set>
#include <toml++/toml.h>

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
    if (n.is_number()) return n.value<double>();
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
      if (v.is_number())
        params[key] = *v.value<double>();
      else
        diag.error(at(v), "parameters", "key '" + key + "': expected a number");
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
                                         const std::string& suffix) {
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
    if (!c.entry || c.entry->schema->kind != kind) {
      std::vector<std::string> names;
      for (const auto& e : component_registry())
        if (e.schema->kind == kind) names.push_back(e.schema->type);
      diag.error(at(*type_node), subject, "unknown " + std::string(kind_word) + " type '" + type + "'" + suggestion(type, names));
      return std::nullopt;
    }
    const ComponentSchema& schema = *c.entry->schema;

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
    for (const auto& p : schema.parameters) allowed.push_back(p.key);
    for (const auto& [key, words] : schema.choices) allowed.push_back(key);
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
        if (!arr || arr->size() != 2 || !arr->get(0)->is_string() || !arr->get(1)->is_string())
          diag.error(at(*n), subject, "key 'wheelsets': expected [\"front\", \"rear\"] body names");
        else
          for (size_t i = 0; i < 2; ++i) c.wheelsets.push_back(arr->get(i)->as_string()->get() + suffix);
      }
    }

    // Schema parameters: required present, numbers in range; choices among their words.
    for (const auto& p : schema.parameters) {
      const auto* n = t.get(p.key);
      if (!n) {
        if (p.required()) diag.error(c.pos, subject, "missing required parameter '" + p.key + "' [" + p.unit + "]: " + p.doc);
        continue;
      }
      const auto v = number(*n, subject, p.key);
      if (!v) continue;
      if (!p.in_range(*v)) {
        diag.error(at(*n), subject, "key '" + p.key + "': value " + std::to_string(*v) + " out of range [" +
                                        std::to_string(p.min) + ", " + std::to_string(p.max) + "] " + p.unit);
        continue;
      }
      c.values.numbers[p.key] = *v;
    }
    for (const auto& [key, words] : schema.choices) {
      const auto* n = t.get(key);
      if (!n) continue;
      const auto w = word(*n, subject, key);
      if (!w) continue;
      if (std::find(words.begin(), words.end(), *w) == words.end()) {
        std::string list;
        for (const auto& x : words) list += (list.empty() ? "" : ", ") + x;
        diag.error(at(*n), subject, "key '" + key + "': '" + *w + "' is not one of " + list);
        continue;
      }
      c.values.words[key] = *w;
    }
    fill_defaults(schema, c.values);
    return c;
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
        auto c = component(*el.as_table(), kind, offset, suffix);
        if (!c) continue;
        auto& list = kind == ComponentKind::body ? spec.bodies : kind == ComponentKind::connector ? spec.connectors
                                                                                                  : spec.constraints;
        list.push_back(std::move(*c));
      }
    }
  }
};

std::optional<toml::table> parse(const fs::path& path, const std::string& shown, Diagnostics& diag,
                                 const SourcePos& referenced_at) {
  if (!fs::exists(path)) {
    diag.error(referenced_at.file.empty() ? SourcePos{shown, 1, 1} : referenced_at, "",
               "cannot open assembly file '" + shown + "'");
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
void merge_into(toml::table& base, const toml::table& over) {
  for (auto&& [k, v] : over) {
    if (k.str() == "extends") continue;
    auto* bt = base.get_as<toml::table>(k.str());
    if (bt && v.is_table())
      merge_into(*bt, *v.as_table());
    else
      base.insert_or_assign(k, v);
  }
}

/// Parses `path`, following a chain of `extends` (relative to each file).
std::optional<toml::table> parse_with_extends(const fs::path& path, Diagnostics& diag, const SourcePos& at,
                                              int depth) {
  auto root = parse(path, path.string(), diag, at);
  if (!root) return std::nullopt;
  const auto* ext = root->get("extends");
  if (!ext) return root;
  const SourcePos ext_pos = pos_of(ext->source(), path.string());
  if (!ext->is_string()) {
    diag.error(ext_pos, "", "key 'extends': expected a file name");
    return std::nullopt;
  }
  if (depth > 8) {
    diag.error(ext_pos, "", "key 'extends': chain deeper than 8 files (a cycle?)");
    return std::nullopt;
  }
  auto base = parse_with_extends(path.parent_path() / ext->as_string()->get(), diag, ext_pos, depth + 1);
  if (!base) return std::nullopt;
  merge_into(*base, *root);
  return base;
}

void read_solver(FileReader& r, const toml::table& root, AssemblySpec& spec) {
  const auto* t = root.get_as<toml::table>("solver");
  if (!t) return;
  r.check_keys(*t, "solver", {"numerics", "gravity", "step", "duration", "speed"});
  if (const auto* n = t->get("numerics"))
    if (auto w = r.word(*n, "solver", "numerics")) {
      if (*w != "listing" && *w != "exact")
        r.diag.error(r.at(*n), "solver", "key 'numerics': '" + *w + "' is not one of exact, listing");
      else
        spec.solver.numerics = *w;
    }
  const std::pair<const char*, double*> numbers[] = {{"gravity", &spec.solver.gravity},
                                                    {"step", &spec.solver.step},
                                                    {"duration", &spec.solver.duration},
                                                    {"speed", &spec.solver.speed}};
  for (const auto& [key, out] : numbers)
    if (const auto* n = t->get(key))
      if (auto v = r.number(*n, "solver", key)) {
        if (!(*v > 0)) r.diag.error(r.at(*n), "solver", std::string("key '") + key + "': must be positive");
        else *out = *v;
      }
}

void read_rail(FileReader& r, const toml::table& root, AssemblySpec& spec) {
  const auto* t = root.get_as<toml::table>("rail");
  if (!t) return;
  r.check_keys(*t, "rail", {"type", "track_class", "seed", "amplitude", "period"});
  if (const auto* n = t->get("type"))
    if (auto w = r.word(*n, "rail", "type")) {
      if (*w != "listing_random" && *w != "harmonic" && *w != "flat")
        r.diag.error(r.at(*n), "rail", "key 'type': '" + *w + "' is not one of listing_random, harmonic, flat");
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
  if (const auto* n = t->get("amplitude"))
    if (auto v = r.number(*n, "rail", "amplitude")) spec.rail.amplitude = *v;
  if (const auto* n = t->get("period"))
    if (auto v = r.number(*n, "rail", "period")) spec.rail.period = *v;
}

void check_unique_names(AssemblySpec& spec, Diagnostics& diag) {
  std::map<std::string, const ComponentSpec*> seen;
  for (const auto* list : {&spec.bodies, &spec.connectors, &spec.constraints})
    for (const auto& c : *list) {
      const auto [it, fresh] = seen.emplace(c.name, &c);
      if (!fresh)
        diag.error(c.pos, "'" + c.name + "'",
                   "duplicate name (first defined at " + it->second->pos.file + ":" +
                       std::to_string(it->second->pos.line) + ")");
    }
}

}  // namespace

LoadResult load_assembly(const fs::path& car_file) {
  LoadResult out;
  Diagnostics& diag = out.diagnostics;
  AssemblySpec& spec = out.spec;
  spec.file = car_file.string();
  auto root = parse_with_extends(car_file, diag, {}, 0);
  if (!root) return out;

  FileReader car{spec.file, {}, diag};
  car.check_keys(*root, "", {"car", "parameters", "solver", "rail", "options", "initial_state", "body", "truck",
                             "connector", "constraint", "extends"});
  car.read_parameters(*root);
  if (const auto* d = root->get_as<toml::table>("car")) {
    car.check_keys(*d, "car", {"description"});
    if (const auto* s = d->get_as<std::string>("description")) spec.description = s->get();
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
      auto troot = parse(truck_path, truck_path.string(), diag, pos_of(file->source(), spec.file));
      if (!troot) continue;
      FileReader truck{truck_path.string(), {}, diag};
      if (const auto* over = t->get_as<toml::table>("parameters"))
        for (auto&& [k, v] : *over)
          if (auto x = car.number(v, subject, std::string(k.str()))) truck.params[std::string(k.str())] = *x;
      truck.check_keys(*troot, "", {"truck", "parameters", "body", "connector", "constraint"});
      truck.read_parameters(*troot);
      for (const auto& [k, v] : truck.params)
        if (const auto* declared = troot->get_as<toml::table>("parameters"); !declared || !declared->get(k))
          diag.error(pos_of(t->source(), spec.file), subject, "parameter '" + k + "' is not declared in " + truck_path.string());
      truck.components(*troot, spec, offset, "_" + name->get());
    }
  }

  if (const auto* init = root->get_as<toml::table>("initial_state"))
    for (auto&& [k, v] : *init)
      if (auto x = car.number(v, "initial_state", std::string(k.str()))) {
        spec.initial_state[std::string(k.str())] = *x;
        spec.initial_state_pos[std::string(k.str())] = pos_of(k.source(), spec.file);
      }

  // options.omit_types: drop connectors of the named types (e.g. the Stucki dampers).
  if (const auto* opts = root->get_as<toml::table>("options")) {
    car.check_keys(*opts, "options", {"omit_types"});
    if (const auto* omit = opts->get_as<toml::array>("omit_types"))
      for (const auto& el : *omit) {
        const auto* s = el.as_string();
        if (!s || !find_component(s->get())) {
          diag.error(pos_of(el.source(), spec.file), "options", "key 'omit_types': unknown component type");
          continue;
        }
        std::erase_if(spec.connectors, [&](const ComponentSpec& c) { return c.type() == s->get(); });
      }
  }
  check_unique_names(spec, diag);
  return out;
}

}  // namespace railcar
