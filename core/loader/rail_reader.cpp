#include "components/schema/number_format.hpp"
#include "components/schema/physical_bounds.hpp"
#include "core/loader/loader_detail.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/util/comma_list.hpp"

namespace railcar {
namespace loader_detail {

namespace {

/// The plugin track generator named by `g`, or null (reported).
const PluginTrackGenerator* find_generator(FileReader& r, const toml::node& g, const std::string& subject,
                                           std::string& name_out) {
  const auto name = r.word(g, subject, "generator");
  if (!name) return nullptr;
  name_out = *name;
  try {
    if (const PluginTrackGenerator* gen = plugin_registry().generator(*name)) return gen;
  } catch (const PluginError& e) {
    r.diag.error(r.at(g), subject, e.what());
    return nullptr;
  }
  r.diag.error(r.at(g), subject, "unknown track generator '" + *name + "': no loaded plugin provides it and no " +
                                     *name + ".so is on the plugin search path" +
                                     suggestion(*name, plugin_registry().generator_names()));
  return nullptr;
}

/// The error for `[rail] type = "NAME"` that the rail registry does not have:
/// its built-in rails, and the generators of the plugins loaded so far, which
/// the other key selects.
std::string unknown_rail_type(const std::string& name) {
  const std::vector<std::string> generators = plugin_registry().generator_names();
  return "key 'type': '" + name + "' is not one of " + comma_list(plugin_registry().rail_names()) +
         " (plugin track generators: generator = \"NAME\"" +
         (generators.empty() ? std::string() : "; loaded: " + comma_list(generators)) + ")";
}

/// `[[rail.overlay]]`: each a generator and its parameters, added on top of the track.
void read_overlays(FileReader& r, const toml::table& t, AssemblySpec& spec) {
  const auto* node = t.get("overlay");
  if (!node) return;
  const auto* arr = node->as_array();
  if (!arr || !arr->is_array_of_tables()) {
    r.diag.error(r.at(*node), "rail", "key 'overlay': expected an array of tables [[rail.overlay]], each with a "
                                      "`generator` and its parameters");
    return;
  }
  for (size_t i = 0; i < arr->size(); ++i) {
    const toml::table& e = *arr->get(i)->as_table();
    const std::string subject = "rail.overlay[" + std::to_string(i + 1) + "]";
    const auto* g = e.get("generator");
    if (!g) {
      r.diag.error(pos_of(e.source(), r.file), subject, "missing key 'generator' (a track generator, e.g. \"defect\")");
      continue;
    }
    RailOverlaySpec o;
    o.entry = find_generator(r, *g, subject, o.generator);
    if (!o.entry) continue;
    o.pos = r.at(*g);
    std::vector<std::string> allowed = {"generator"};
    FileReader::add_schema_keys(o.entry->schema, allowed);
    r.check_keys(e, subject, allowed);
    r.schema_values(e, o.entry->schema, subject, o.pos, o.values);
    spec.rail.overlays.push_back(std::move(o));
  }
}

}  // namespace

void read_rail(FileReader& r, const toml::table& root, AssemblySpec& spec) {
  const auto* t = root.get_as<toml::table>("rail");
  if (!t) return;
  read_overlays(r, *t, spec);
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
    std::vector<std::string> allowed = {"generator", "start_distance", "overlay"};
    FileReader::add_schema_keys(gen->schema, allowed);
    r.check_keys(*t, "rail", allowed);
    if (const auto* n = t->get("start_distance"))
      if (auto v = r.number(*n, "rail", "start_distance")) spec.rail.start_distance = *v;
    r.schema_values(*t, gen->schema, "rail", r.at(*g), spec.rail.generator_values);
    return;
  }
  r.check_keys(*t, "rail", {"type", "generator", "track_class", "seed", "amplitude", "period", "overlay"});
  if (const auto* n = t->get("type"))
    if (auto w = r.word(*n, "rail", "type")) {
      spec.rail.type_pos = r.at(*n);
      if (!plugin_registry().find_rail(*w))
        r.diag.error(r.at(*n), "rail", unknown_rail_type(*w));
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
      r.diag.error(r.at(*n), "rail", std::string("key '") + key + "': value " + exact(*v) + " out of range [" + exact(lo) +
                                         ", " + exact(hi) + "] m");
    else
      out = *v;
  };
  bounded("amplitude", 0.0, bounds::kMaxClearance, spec.rail.amplitude);
  bounded("period", 0.1, bounds::kMaxLength, spec.rail.period);
}
}  // namespace loader_detail
}  // namespace railcar
