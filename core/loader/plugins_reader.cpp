#include "core/loader/loader_detail.hpp"
#include "core/plugins/plugin_registry.hpp"

namespace railcar {
namespace loader_detail {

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
    try {
      spec.plugin_libraries.push_back(plugin_registry().load(str->get(), r.origin.dir_of(r.at(el).file)));
    } catch (const PluginError& e) {
      r.diag.error(r.at(el), "plugins", e.what());
    }
  }
}
}  // namespace loader_detail
}  // namespace railcar
