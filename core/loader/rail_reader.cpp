#include "components/schema/number_format.hpp"
#include "components/schema/physical_bounds.hpp"
#include "core/loader/loader_detail.hpp"
#include "core/plugins/plugin_registry.hpp"

namespace railcar {
namespace loader_detail {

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
      spec.rail.type_pos = r.at(*n);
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
