#include <algorithm>

#include "components/schema/number_format.hpp"
#include "core/loader/loader_detail.hpp"

namespace railcar {
namespace loader_detail {

/// `[options] set = { "TYPE.KEY" = value }`: KEY (a parameter, a choice or a text of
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
        r.diag.error(r.at(v), "options", "key '" + full + "': value " + exact(*number) + " out of range " +
                                             range_text(p->min, p->max, p->unit));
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
    } else if (const auto t = std::find_if(schema.texts.begin(), schema.texts.end(),
                                           [&](const TextSpec& x) { return x.key == key; });
               t != schema.texts.end()) {
      // A text (the worn-wheel overlays' wheel_profile): a path is relative to
      // the file holding the key, as in a component's own table.
      word = r.word(v, "options", full);
      if (!word) continue;
      const std::string holder = r.at(v).file;
      if (t->is_path && fs::path(*word).is_relative() && holder.rfind("--", 0) != 0)
        word = (r.origin.dir_of(holder) / *word).string();
      else if (t->is_path && holder.rfind("--", 0) == 0) {
        const std::string problem = command_line_path_problem(full, *word, r.origin.dir_of(r.file));
        if (!problem.empty()) {
          r.diag.error(r.at(v), "options", problem);
          continue;
        }
      }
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
std::string command_line_path_problem(const std::string& key, const std::string& path, const fs::path& car_dir) {
  std::error_code ec;
  if (fs::exists(path, ec)) return "";
  std::string m = "key '" + key + "': no file '" + path + "': a path given on the command line is relative to the "
                  "working directory (" + fs::current_path(ec).string() + "), not to the car file";
  const fs::path beside = car_dir / path;
  if (fs::path(path).is_relative() && fs::exists(beside, ec)) m += " (the car file's folder has it: " + beside.string() + ")";
  return m;
}

}  // namespace loader_detail
}  // namespace railcar
