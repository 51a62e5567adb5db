#include <algorithm>
#include <map>
#include <set>

#include "core/loader/loader_detail.hpp"
#include "core/loader/set_override.hpp"

namespace railcar {
namespace loader_detail {

void read_trucks(FileReader& car, const toml::table& root, const std::vector<fs::path>& chain, SetOverrides& sets,
                 AssemblySpec& spec) {
  Diagnostics& diag = car.diag;
  // Each [[truck]] reads its sub-assembly file with its own offset and suffix.
  std::map<std::string, SourcePos> seen;  // truck name -> its name key
  const toml::table* shared = nullptr;
  if (const auto* n = root.get("truck_parameters")) {
    shared = n->as_table();
    if (!shared) diag.error(car.at(*n), "", "key 'truck_parameters': expected a table [truck_parameters] (NAME = value)");
  }
  std::set<std::string> used_shared;  // names some truck file declares
  std::vector<std::string> declared_anywhere;
  auto declares = [&](const toml::table& truck_root, const std::string& key) {
    const auto* declared = truck_root.get_as<toml::table>("parameters");
    if (declared)
      for (auto&& [k, v] : *declared) declared_anywhere.emplace_back(k.str());
    return declared && declared->get(key);
  };
  if (const auto* trucks = root.get_as<toml::array>("truck")) {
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
      if (!car.check_name(*t->get("name"), name->get(), "truck")) continue;
      // A second truck of the same name would duplicate every body of the first (the same truck-file lines).
      if (const auto [it, fresh] = seen.emplace(name->get(), car.at(*name)); !fresh) {
        diag.error(car.at(*name), subject, "duplicate truck name (first at " + it->second.file + ":" +
                                               std::to_string(it->second.line) + ")");
        continue;
      }
      // The truck frame's origin in the car frame: required (a truck left out
      // of place would silently sit at the car centre).
      Eigen::Vector3d offset = Eigen::Vector3d::Zero();
      if (const auto* p = t->get("position")) {
        if (auto v = car.vector3(*p, subject, "position")) offset = *v, offset.x() = car.along(offset.x());
      } else {
        diag.error(pos_of(t->source(), spec.file), subject,
                   "missing required key 'position' ([x, y, z] in metres: the truck centre in the car frame)");
      }
      // Relative to the file that holds this [[truck]] (a base reached through `extends`, or the car file).
      const std::string holder = file->source().path ? *file->source().path : car.file;
      const fs::path truck_path = car.origin.dir_of(holder) / file->get();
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
      FileReader truck{truck_path.string(), {}, diag, car.origin};
      truck.expand_repeats(*troot);  // first: --set reaches the entries the blocks make
      sets.apply_to_truck(*troot, name->get());
      // [truck_parameters]: the car's values for every truck (a truck's own `parameters` win).
      if (shared)
        for (auto&& [k, v] : *shared)
          if (declares(*troot, std::string(k.str())))
            if (auto x = car.number(v, "truck_parameters", std::string(k.str()))) {
              truck.params[std::string(k.str())] = *x;
              truck.param_pos[std::string(k.str())] = car.at(v);
              used_shared.insert(std::string(k.str()));
            }
      if (const auto* n = t->get("parameters"); n && !n->is_table())
        diag.error(car.at(*n), subject, "key 'parameters': expected a table { NAME = value }");
      if (const auto* over = t->get_as<toml::table>("parameters"))
        for (auto&& [k, v] : *over)
          if (auto x = car.number(v, subject, std::string(k.str()))) {
            truck.params[std::string(k.str())] = *x;
            truck.param_pos[std::string(k.str())] = car.at(v);
          }
      truck.check_keys(*troot, "", {"truck", "parameters", "body", "connector", "constraint", "repeat"});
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
  if (shared)
    for (auto&& [k, v] : *shared)
      if (!used_shared.count(std::string(k.str())))
        diag.error(pos_of(k.source(), spec.file), "truck_parameters",
                   "parameter '" + std::string(k.str()) + "' is declared in no truck file of this car" +
                       suggestion(std::string(k.str()), declared_anywhere));
}

}  // namespace loader_detail
}  // namespace railcar
