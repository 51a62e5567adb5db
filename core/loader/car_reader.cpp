// A consist's [[car]] entries (docs/assembly-format.md, "Several cars in one
// file"): each names a whole car file, read as if it stood alone, then placed
// along the consist and given the car's name (or prefix).
#include <algorithm>
#include <cctype>

#include "components/schema/number_format.hpp"
#include "components/schema/physical_bounds.hpp"
#include "core/loader/loader_detail.hpp"
#include "core/util/shown_text.hpp"

namespace railcar {
namespace loader_detail {

bool is_consist(const toml::table& root) {
  const auto* n = root.get("car");
  return n && n->is_array() && n->as_array()->is_array_of_tables();
}

std::vector<std::string> declared_parameters(const toml::table& root) {
  std::vector<std::string> names;
  if (const auto* declared = root.get_as<toml::table>("parameters"))
    for (auto&& [k, v] : *declared) names.emplace_back(k.str());
  return names;
}

std::set<std::string> all_names(const AssemblySpec& spec) {
  std::set<std::string> names;
  for (const auto* list : {&spec.bodies, &spec.connectors, &spec.constraints})
    for (const auto& c : *list) names.insert(c.name);
  for (const auto& pc : spec.plugin_connectors) names.insert(pc.base.name);
  return names;
}

void append_level(AssemblySpec& from, AssemblySpec& to) {
  auto move_all = [](auto& src, auto& dst) {
    for (auto& x : src) dst.push_back(std::move(x));
    src.clear();
  };
  move_all(from.bodies, to.bodies);
  move_all(from.connectors, to.connectors);
  move_all(from.constraints, to.constraints);
  move_all(from.plugin_connectors, to.plugin_connectors);
}

namespace {

/// The car's name in one of its names, where the project's names put the place
/// (kind first, place last): before the truck name a name ends in, since that
/// truck is now `<car>_<truck>` (bolster_lead -> bolster_front_lead,
/// centreplate_right_lead -> centreplate_right_front_lead), else at the end
/// (carbody -> carbody_front). The longest truck name wins.
std::string renamed(const std::string& n, const std::string& car, const std::vector<std::string>& trucks) {
  size_t best = 0;
  for (const auto& t : trucks)
    if (t.size() > best && (n == t || (n.size() > t.size() && n.ends_with("_" + t)))) best = t.size();
  if (best == 0) return n + "_" + car;
  return n.substr(0, n.size() - best) + car + "_" + n.substr(n.size() - best);
}

/// How a [[car]] renames its file's names: by `name` (renamed above) or by `prefix` (put in front).
struct CarNaming {
  std::string name, prefix;
  const std::vector<std::string>& trucks;
  std::string operator()(const std::string& n) const { return name.empty() ? prefix + n : renamed(n, name, trucks); }
};

/// Gives every name and body reference of `spec` the car's name or prefix (its
/// positions were moved along the consist as they were read: FileReader::car_shift).
void rename(AssemblySpec& spec, const CarNaming& naming) {
  auto ref = [&](std::string& s) {
    if (!s.empty() && s != "ground") s = naming(s);
  };
  auto one = [&](ComponentSpec& c) {
    c.name = naming(c.name);
    ref(c.a), ref(c.b), ref(c.sideframe);
    for (auto& w : c.wheelsets) ref(w);
  };
  for (auto* list : {&spec.bodies, &spec.connectors, &spec.constraints})
    for (auto& c : *list) one(c);
  for (auto& pc : spec.plugin_connectors) one(pc.base);
  // DOF names are <body>.<dof>: the body part is renamed.
  std::map<std::string, double> state;
  std::map<std::string, SourcePos> state_pos;
  for (const auto& [dof, x] : spec.initial_state) {
    const size_t dot = dof.find('.');
    const std::string body = dof.substr(0, dot);
    const std::string key = naming(body) + (dot == std::string::npos ? "" : dof.substr(dot));
    state[key] = x;
    if (const auto p = spec.initial_state_pos.find(dof); p != spec.initial_state_pos.end()) state_pos[key] = p->second;
  }
  spec.initial_state = std::move(state);
  spec.initial_state_pos = std::move(state_pos);
}

/// Moves the entries of `from` whose names are in `own` to `to` (order kept); the rest stay.
void take_own(AssemblySpec& from, const std::set<std::string>& own, AssemblySpec& to) {
  auto split = [&](auto& src, auto& dst, auto name_of) {
    const auto mid = std::stable_partition(src.begin(), src.end(), [&](const auto& c) { return own.count(name_of(c)); });
    for (auto it = src.begin(); it != mid; ++it) dst.push_back(std::move(*it));
    src.erase(src.begin(), mid);
  };
  auto plain = [](const ComponentSpec& c) -> const std::string& { return c.name; };
  split(from.bodies, to.bodies, plain);
  split(from.connectors, to.connectors, plain);
  split(from.constraints, to.constraints, plain);
  split(from.plugin_connectors, to.plugin_connectors,
        [](const PluginConnectorSpec& c) -> const std::string& { return c.base.name; });
}

}  // namespace

std::optional<std::string> car_address(const toml::table& car) {
  if (const auto* n = car.get_as<std::string>("name")) return n->get();
  if (const auto* p = car.get_as<std::string>("prefix")) {
    std::string a = p->get();
    while (!a.empty() && a.back() == '_') a.pop_back();  // prefix = "front_" is the car "front"
    return a;
  }
  return std::nullopt;
}

IncludedTrucks read_cars(FileReader& consist, const toml::table& root, const std::vector<fs::path>& chain,
                         const Origin& origin, AssemblySpec& spec) {
  IncludedTrucks out;
  if (!is_consist(root)) return out;
  Diagnostics& diag = consist.diag;
  std::map<std::string, SourcePos> seen;  // car name -> its name key
  for (const auto& el : *root.get_as<toml::array>("car")) {
    const auto& t = *el.as_table();
    consist.check_keys(t, "car", {"name", "prefix", "file", "position", "parameters"});
    // A car takes its names one of two ways: `name` puts it where the project's names say the
    // place (carbody_front), `prefix` puts it before every name (front_carbody).
    const toml::node* name_node = t.get("name");
    const toml::node* prefix_node = t.get("prefix");
    const auto* name = t.get_as<std::string>("name");
    const auto* prefix = t.get_as<std::string>("prefix");
    const std::optional<std::string> address = car_address(t);
    const std::string subject = "car '" + (address && !address->empty() ? *address : std::string("?")) + "'";
    IncludedCar as;
    as.subject = subject;
    const SourcePos table_pos = consist.at(t);
    if (name_node && prefix_node) {
      diag.error(consist.at(*prefix_node), subject, "keys 'name' and 'prefix': give one of them, not both (name: "
                                                    "carbody_<name>, bolster_<name>_<truck>; prefix: <prefix>carbody)");
      continue;
    }
    if (!name_node && !prefix_node) {
      diag.error(table_pos, subject, "missing required key 'name' or 'prefix' (a string: the car's name, which its "
                                     "names take as carbody_<name>, or a prefix put before every name: <prefix>carbody)");
      continue;
    }
    if (name_node && !name) {
      diag.error(consist.at(*name_node), subject, "key 'name': expected a string (the car's name in the consist)");
      continue;
    }
    if (prefix_node && !prefix) {
      diag.error(consist.at(*prefix_node), subject, "key 'prefix': expected a string (put before every name of the car)");
      continue;
    }
    if (name && !consist.check_name(*name_node, name->get(), "car")) continue;
    // A prefix heads every name (and so every DOF and CSV column): a name's characters, some other than '_'.
    if (prefix && (address->empty() || !std::all_of(prefix->get().begin(), prefix->get().end(), [](char ch) {
                     return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
                   }))) {
      diag.error(consist.at(*prefix_node), subject, "key 'prefix': '" + shown_text(prefix->get()) + "' is not a prefix: "
                 "expected letters, digits, '_', '-' only, not empty and not only '_' (e.g. \"front_\"; it heads "
                 "every name of the car)");
      continue;
    }
    const toml::node& address_node = name ? *name_node : *prefix_node;
    if (const auto [it, fresh] = seen.emplace(*address, consist.at(address_node)); !fresh) {
      const std::string first = " (first at " + it->second.file + ":" + std::to_string(it->second.line) + ")";
      if (name)
        diag.error(consist.at(address_node), subject, "key 'name': duplicate car name" + first + "; each car's names take its name");
      else
        diag.error(consist.at(address_node), subject, "key 'prefix': a second car '" + *address + "'" + first +
                   "; --set addresses a prefixed car by its prefix without the trailing '_' (car." + *address + ".<key>)");
      continue;
    }
    // The car centre (the car file's origin) along the consist: a car stands on the rails, so
    // only its place along the track is free (x forward, the consist file's frame).
    bool placed = false;
    if (const auto* p = t.get("position")) {
      if (p->is_array()) {
        diag.error(consist.at(*p), subject, "key 'position': expected a number in metres (the car centre's x along "
                                            "the consist, forward positive), not [x, y, z]: a car stands on the rails");
      } else if (const auto x = consist.number(*p, subject, "position")) {
        if (std::abs(*x) > bounds::kMaxLength)
          diag.error(consist.at(*p), subject, "key 'position': " + exact(*x) + " m is beyond " +
                                                  exact(bounds::kMaxLength) + " m from the consist's origin");
        else
          as.shift = consist.along(*x), placed = true;  // a car of a car of a consist: the places add
      }
    } else {
      diag.error(table_pos, subject, "missing required key 'position' (a number in metres: the car centre's x along "
                                     "the consist, forward positive)");
    }
    if (const auto* n = t.get("parameters"); n && !n->is_table())
      diag.error(consist.at(*n), subject, "key 'parameters': expected a table { NAME = value }");
    if (const auto* over = t.get_as<toml::table>("parameters"))
      for (auto&& [k, v] : *over)
        if (auto x = consist.number(v, subject, std::string(k.str()))) {
          as.params[std::string(k.str())] = *x;
          as.param_pos[std::string(k.str())] = pos_of(k.source(), consist.file);
        }
    const auto* file = t.get_as<std::string>("file");
    if (!file) {
      if (const auto* n = t.get("file"))
        diag.error(consist.at(*n), subject, "key 'file': expected a string (the car file, relative to this file)");
      else
        diag.error(table_pos, subject, "missing required key 'file' (a string: the car file, relative to this file)");
      continue;
    }
    if (!placed) continue;
    // Relative to the file that holds this [[car]] (a base reached through `extends`, or the consist file).
    const std::string holder = file->source().path ? *file->source().path : consist.file;
    const fs::path car_path = consist.origin.dir_of(holder) / file->get();
    const SourcePos file_pos = consist.at(*file);
    if (const auto it = std::find(chain.begin(), chain.end(), identity(car_path)); it != chain.end()) {
      diag.error(file_pos, subject, "key 'file': a cycle of cars (" + chain_text(chain, car_path) +
                                        "): a consist cannot include itself or a file that includes it");
      continue;
    }
    // The includers stay in the chain: a car file that includes or extends one of them is a cycle.
    std::vector<fs::path> car_chain = chain;
    auto car_root = parse_with_extends(car_path, diag, file_pos, car_chain);
    if (!car_root) continue;
    AssemblySpec car;
    car.file = car_path.string();
    read_assembly(std::move(car_root), car_chain, origin, LoadOptions{}, car, diag, &as);
    const CarNaming naming{name ? name->get() : std::string(), prefix ? prefix->get() : std::string(), as.truck_names};
    rename(car, naming);
    std::set<std::string> own;
    for (const auto& n : as.own) own.insert(naming(n));
    take_own(car, own, spec);
    append_level(car, out.level);
    for (const auto& lib : car.plugin_libraries)
      if (std::find(spec.plugin_libraries.begin(), spec.plugin_libraries.end(), lib) == spec.plugin_libraries.end())
        spec.plugin_libraries.push_back(lib);
    for (const auto& [dof, x] : car.initial_state) {
      spec.initial_state[dof] = x;
      spec.initial_state_pos[dof] = car.initial_state_pos[dof];
    }
    for (const auto& tn : as.truck_names) out.truck_names.push_back(name ? name->get() + "_" + tn : prefix->get() + tn);
  }
  return out;
}

}  // namespace loader_detail
}  // namespace railcar
