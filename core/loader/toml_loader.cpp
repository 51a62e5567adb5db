#include "core/loader/toml_loader.hpp"

#include <algorithm>

#include "components/schema/number_format.hpp"
#include "components/schema/physical_bounds.hpp"
#include "core/loader/loader_detail.hpp"
#include "core/loader/set_override.hpp"
#include "core/plugins/plugin_registry.hpp"

namespace railcar {

using namespace loader_detail;

namespace {

/// [car] description, or a consist's [consist] description ([car] is then its [[car]] list).
void read_description(FileReader& car, const toml::table& root, AssemblySpec& spec) {
  const char* section = is_consist(root) ? "consist" : "car";
  if (const auto* n = root.get("consist"); n && !is_consist(root))
    car.diag.error(car.at(*n), "", "key 'consist': [consist] describes a file of [[car]] entries and this file has "
                                   "none; a car's description is [car] description = \"...\"");
  if (const auto* d = root.get_as<toml::table>(section)) {
    car.check_keys(*d, section, {"description"});
    if (const auto* n = d->get("description")) {
      if (const auto* s = n->as_string()) spec.description = s->get();
      else car.diag.error(car.at(*n), section, "key 'description': expected a string");
    }
  }
}

}  // namespace

namespace loader_detail {

/// Everything after parsing: the --track and --set overrides, then every table.
void read_assembly(std::optional<toml::table> root, const std::vector<fs::path>& chain, const Origin& origin,
                   const LoadOptions& options, AssemblySpec& spec, Diagnostics& diag, IncludedCar* as) {
  if (!root) return;
  apply_track_options(*root, options, diag);
  FileReader car{spec.file, {}, diag, origin};
  if (as) car.params = as->params, car.param_pos = as->param_pos, car.car_shift = as->shift;  // the entry's parameters win
  car.expand_repeats(*root);  // first: --set reaches the entries the blocks make
  SetOverrides sets(options.sets, diag, options.unsets);
  sets.apply_to_car(*root);

  const bool consist = is_consist(*root);
  car.check_keys(*root, "", {"car", "consist", "parameters", "solver", "rail", "options", "initial_state", "body",
                             "truck", "connector", "constraint", "repeat", "truck_parameters", "extends", "plugins"});
  // A section of the wrong TOML type would otherwise be skipped in silence.
  for (const char* key : {"parameters", "solver", "rail", "options", "initial_state", "plugins", "consist"})
    if (const auto* n = root->get(key); n && !n->is_table())
      diag.error(car.at(*n), "", std::string("key '") + key + "': expected a table [" + key + "]");
  if (const auto* n = root->get("car"); n && !consist && !n->is_table())
    diag.error(car.at(*n), "", "key 'car': expected a table [car] (the car's description) or an array of tables "
                               "[[car]] (the cars of a consist: file, name, position)");
  if (const auto* n = root->get("truck"); n && !(n->is_array() && n->as_array()->is_array_of_tables()))
    diag.error(car.at(*n), "truck", "expected an array of tables [[truck]]");
  car.read_parameters(*root);
  if (as)  // an override the car file does not declare: at the override's key in the consist
    for (const auto& [name, where] : as->param_pos)
      if (!root->get_as<toml::table>("parameters") || !root->get_as<toml::table>("parameters")->get(name))
        diag.error(where, as->subject, "parameter '" + name + "' is not declared in " + spec.file +
                                           suggestion(name, declared_parameters(*root)));
  read_plugins(car, *root, spec);  // first: plugins provide types used below
  read_description(car, *root, spec);
  read_solver(car, *root, spec);
  read_rail(car, *root, spec);
  // A consist's cars: their own entries before the consist's, their trucks' after (the order a
  // consist written out car by car has: carbodies, then trucks).
  IncludedTrucks included = read_cars(car, *root, chain, origin, spec);
  car.components(*root, spec, Eigen::Vector3d::Zero(), "");
  if (as) as->own = all_names(spec);
  append_level(included.level, spec);

  read_trucks(car, *root, chain, sets, spec);
  if (as) {
    as->truck_names = included.truck_names;
    if (const auto* trucks = root->get_as<toml::array>("truck"))
      for (const auto& el : *trucks)
        if (const auto* t = el.as_table())
          if (const auto* n = t->get_as<std::string>("name")) as->truck_names.push_back(n->get());
  }

  if (const auto* init = root->get_as<toml::table>("initial_state"))
    for (auto&& [k, v] : *init)
      if (auto x = car.number(v, "initial_state", std::string(k.str()))) {
        if (std::abs(*x) > bounds::kMaxInitialOffset) {
          diag.error(car.at(v), "initial_state", "key '" + std::string(k.str()) + "': value " + exact(*x) +
                                                     " is beyond the bound |q0| <= " + exact(bounds::kMaxInitialOffset) +
                                                     " (m or rad) of an initial position");
          continue;
        }
        spec.initial_state[std::string(k.str())] = *x;
        spec.initial_state_pos[std::string(k.str())] = pos_of(k.source(), spec.file);
      }

  // [solver] start: the file's choice, else the initial state where one is given (in the file
  // or in an included car), else rest.
  if (spec.solver.start.empty())
    spec.solver.start = root->get("initial_state") || !spec.initial_state.empty() ? "initial_state" : "rest";

  // options.set: one key on every component of a type (the corrected-physics overlays).
  if (const auto* opts = root->get_as<toml::table>("options")) {
    if (const auto* n = opts->get("set"); n && !n->is_table())
      diag.error(car.at(*n), "options", "key 'set': expected a table { \"TYPE.KEY\" = value }");
    if (const auto* set = opts->get_as<toml::table>("set")) apply_type_settings(car, *set, spec);
  }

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
  if (diag.ok()) check_connectivity(spec, diag);
  if (diag.ok() && spec.bodies.empty())
    diag.error({spec.file, 1, 1}, "", "no bodies: the assembly has no [[body]] and no [[truck]] (an empty file?)");
}

}  // namespace loader_detail

LoadResult load_assembly(const fs::path& car_file, const LoadOptions& options) {
  LoadResult out;
  out.spec.file = car_file.string();
  std::vector<fs::path> chain;  // the car file and its bases: no truck file may be one of them
  const Origin origin;
  ReadFiles read;
  auto root = parse_with_extends(car_file, out.diagnostics, {}, chain);
  read_assembly(std::move(root), chain, origin, options, out.spec, out.diagnostics);
  out.source_files = std::move(read.files);
  return out;
}

LoadResult load_assembly_text(std::string_view text, std::string shown_name, const LoadOptions& options,
                              const fs::path& base_dir) {
  LoadResult out;
  out.spec.file = shown_name;
  std::vector<fs::path> chain;  // the text's bases
  const Origin origin{std::move(shown_name), base_dir};
  ReadFiles read;  // the text's bases and truck files (the text itself is no file)
  auto root = parse_text_with_extends(text, origin, out.diagnostics, chain);
  read_assembly(std::move(root), chain, origin, options, out.spec, out.diagnostics);
  out.source_files = std::move(read.files);
  return out;
}

}  // namespace railcar
