#include "core/plugins/plugin_registry.hpp"

#include "core/util/file_text.hpp"
#include "core/util/shown_text.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <fstream>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

#include "components/registry.hpp"
#include "components/schema/number_format.hpp"

namespace railcar {

namespace fs = std::filesystem;

/// One loaded library. `library` is declared first so that it is unloaded last,
/// after the manifest (whose strings and schemas the plugin built) is gone.
struct LoadedPlugin {
  boost::dll::shared_library library;
  std::string file;
  plugin::Manifest manifest;
  std::string label() const {
    return "plugin '" + manifest.plugin + "' " + manifest.version + " (" + file + ")";
  }
};

namespace {

/// A plugin's schema, checked once at load (all the loader relies on): at most
/// kMaxSchemaEntries keys, each a name of its own (not empty, not twice, not a
/// structural key of the table it will sit in), finite or infinite bounds but
/// no NaN, min <= max, and a default inside its own range (whole if integer).
void check_plugin_schema(const std::string& who, const ComponentSchema& schema,
                         const std::vector<std::string>& reserved) {
  const std::size_t entries = schema.parameters.size() + schema.choices.size() + schema.texts.size();
  if (entries > kMaxSchemaEntries)
    throw PluginError(who + ": declares " + std::to_string(entries) + " parameters, more than " +
                      std::to_string(kMaxSchemaEntries));
  std::set<std::string> keys;
  auto claim_key = [&](const std::string& key) {
    if (key.empty()) throw PluginError(who + ": a parameter without a key");
    if (std::find(reserved.begin(), reserved.end(), key) != reserved.end())
      throw PluginError(who + ": parameter key '" + key + "' is reserved (a structural key of its table)");
    if (!keys.insert(key).second) throw PluginError(who + ": parameter key '" + key + "' is declared twice");
  };
  for (const auto& p : schema.parameters) {
    claim_key(p.key);
    if (std::isnan(p.min) || std::isnan(p.max) || p.min > p.max)
      throw PluginError(who + ": parameter '" + p.key + "' has the range [" + exact(p.min) + ", " + exact(p.max) +
                        "] (NaN or min > max)");
    if (p.fallback && (!std::isfinite(*p.fallback) || !p.in_range(*p.fallback) ||
                       (p.integer && std::floor(*p.fallback) != *p.fallback)))
      throw PluginError(who + ": parameter '" + p.key + "' has the default " + exact(*p.fallback) +
                        ", outside its own range [" + exact(p.min) + ", " + exact(p.max) + "]" +
                        (p.integer ? " of whole numbers" : ""));
  }
  for (const auto& [key, words] : schema.choices) {
    claim_key(key);
    if (words.empty()) throw PluginError(who + ": choice '" + key + "' has no words");
  }
  for (const auto& t : schema.texts) claim_key(t.key);
}


/// Runs plugin code; any exception it throws becomes a PluginError naming `who`.
/// The message is copied inside the handler, while the library (which may own
/// the exception's type and text) is still loaded.
template <class F>
auto guarded(const std::string& who, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const PluginError&) {
    throw;
  } catch (const std::exception& e) {
    throw PluginError(who + ": " + e.what());
  } catch (...) {
    throw PluginError(who + ": threw an exception that is not a std::exception");
  }
}

std::string not_plain(const std::string& name) {
  return "track generator '" + shown_text(name) + "' is not a plain name: expected the name a plugin registers (letters, digits, '_', '-'), not a path";
}

bool looks_like_path(const std::string& s) {
  return s.find('/') != std::string::npos || (s.size() > 3 && s.ends_with(".so"));
}

}  // namespace

std::string PluginTrackGenerator::label() const {
  return "track generator '" + name + "' (" + plugin + ", " + library + ")";
}

std::shared_ptr<const RailProfile> PluginTrackGenerator::make(const ParameterValues& values,
                                                              const plugin::RunContext& run) const {
  std::unique_ptr<RailProfile> p = guarded(label(), [&] { return entry->make(values, run); });
  if (!p) throw PluginError(label() + ": made no profile");
  // The library stays loaded as long as the profile: its vtable and destructor live there.
  std::shared_ptr<const LoadedPlugin> keep = owner;
  return std::shared_ptr<const RailProfile>(p.release(), [keep](const RailProfile* q) { delete q; });
}

std::string PluginConnectorLaw::label() const {
  return "connector law '" + type + "' (" + plugin + ", " + library + ")";
}

std::string PluginConnectorLaw::check(const std::vector<double>& params) const {
  if (!law->check) return "";
  return guarded(label(), [&] { return law->check(params.data()); });
}

PluginRegistry::PluginRegistry(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {
  register_builtin_rails(*this);
}
PluginRegistry::~PluginRegistry() = default;

std::vector<fs::path> PluginRegistry::default_search_path() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("RAILCAR_PLUGIN_PATH")) {
    std::string s = env;
    size_t start = 0;
    while (start <= s.size()) {
      const size_t end = std::min(s.find(':', start), s.size());
      if (end > start) dirs.emplace_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  // Installed: <prefix>/bin/railcar next to <prefix>/<libdir>/railcar/plugins.
  std::error_code ec;
  const fs::path program = boost::dll::program_location(ec);
  if (!ec) dirs.push_back(program.parent_path().parent_path() / RAILCAR_PLUGIN_INSTALL_DIR);
  dirs.emplace_back(RAILCAR_PLUGIN_BUILD_DIR);
  return dirs;
}

fs::path PluginRegistry::locate(const std::string& name) const {
  for (const auto& dir : search_path_)
    for (const std::string& file : {name + ".so", "lib" + name + ".so"}) {
      std::error_code ec;
      if (fs::is_regular_file(dir / file, ec)) return dir / file;
    }
  return {};
}

namespace {

/// Why the dynamic loader refused `file`, in railcar's words: boost::dll's
/// text ends in an errno string ("Bad file descriptor") that is not the reason.
std::string load_failure(const std::string& file, const std::exception& e) {
  char magic[4] = {};
  std::ifstream in(file, std::ios::binary);
  if (!in.read(magic, sizeof magic) || std::string(magic, 4) != "\x7f" "ELF")
    return "not a shared library (no ELF header; a plugin is a .so built with RAILCAR_PLUGIN, docs/plugins.md)";
  // The loader's own reason (an undefined symbol, a wrong architecture), without the file name it repeats.
  std::string why = e.what();
  const std::string tag = "dlerror system message: ";
  const size_t at = why.find(tag);
  if (at == std::string::npos) return "the dynamic loader refused it";
  why = why.substr(at + tag.size());
  if (!why.empty() && why.back() == ')') why.pop_back();
  if (why.rfind(file + ": ", 0) == 0) why = why.substr(file.size() + 2);
  return "the dynamic loader refused it (" + why + ")";
}

}  // namespace

std::string PluginRegistry::load(const std::string& name_or_path, const fs::path& base_dir) {
  fs::path file;
  if (looks_like_path(name_or_path)) {
    file = fs::path(name_or_path);
    if (file.is_relative() && !base_dir.empty()) file = base_dir / file;
    // A FIFO or a device is named for what it is (dlopen of a FIFO would block).
    try {
      require_regular_file(file);
    } catch (const UnreadableFile& e) {
      throw PluginError("plugin library '" + file.string() + "': " + e.reason());
    }
  } else {
    file = locate(name_or_path);
    if (file.empty()) {
      std::string dirs;
      for (const auto& d : search_path_) dirs += (dirs.empty() ? "" : ", ") + d.string();
      throw PluginError("plugin library '" + name_or_path + "' not found: no " + name_or_path + ".so or lib" +
                        name_or_path + ".so in " + (dirs.empty() ? "an empty search path" : dirs) +
                        " (set RAILCAR_PLUGIN_PATH or give a path)");
    }
  }
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(file, ec);
  const std::string shown = (ec ? file : canonical).string();
  for (const auto& p : plugins_)
    if (p->file == shown) return shown;  // already loaded: nothing to do

  auto lp = std::make_shared<LoadedPlugin>();
  lp->file = shown;
  try {
    // Local visibility: the plugin's symbols never satisfy another library's
    // references; now: unresolved symbols fail here, not in the middle of a run.
    lp->library.load(fs::path(shown), boost::dll::load_mode::rtld_local | boost::dll::load_mode::rtld_now);
  } catch (const std::exception& e) {
    throw PluginError("plugin library '" + shown + "': cannot load: " + load_failure(shown, e));
  }
  // The ABI version first, before any plugin code runs.
  if (!lp->library.has(plugin::kAbiVersionAlias))
    throw PluginError("plugin library '" + shown + "': not a railcar plugin (it exports no '" +
                      plugin::kAbiVersionAlias + "'; build it with RAILCAR_PLUGIN, docs/plugins.md)");
  const std::uint32_t abi = lp->library.get_alias<const std::uint32_t>(plugin::kAbiVersionAlias);
  if (abi != plugin::kAbiVersion)
    throw PluginError("plugin library '" + shown + "': plugin ABI version " + std::to_string(abi) +
                      ", but this railcar needs ABI version " + std::to_string(plugin::kAbiVersion) +
                      " (rebuild the plugin against this railcar)");
  if (!lp->library.has(plugin::kManifestAlias))
    throw PluginError("plugin library '" + shown + "': exports no '" + plugin::kManifestAlias + "'");
  auto& manifest_fn = lp->library.get_alias<plugin::ManifestFunction>(plugin::kManifestAlias);
  lp->manifest = guarded("plugin library '" + shown + "': manifest", [&] { return manifest_fn(); });
  const plugin::Manifest& mf = lp->manifest;
  const std::string who = lp->label();

  // Check the whole manifest before registering any of it (all or nothing).
  std::set<std::string> own;
  auto claim = [&](const std::string& what, const std::string& name) {
    if (name.empty()) throw PluginError(who + ": a " + what + " without a name");
    if (!own.insert(name).second) throw PluginError(who + ": provides '" + name + "' twice");
    if (find_component(name))
      throw PluginError(who + ": " + what + " '" + name + "' collides with the built-in component type '" + name +
                        "' (components/registry.cpp)");
    if (const auto* g = find_generator(name))
      throw PluginError(who + ": " + what + " '" + name + "' collides with " + g->label());
    if (const auto* l = find_connector_law(name))
      throw PluginError(who + ": " + what + " '" + name + "' collides with " + l->label());
  };
  for (const auto& g : mf.track_generators) {
    claim("track generator", g.name);
    if (!g.make) throw PluginError(who + ": track generator '" + g.name + "' has no factory (make)");
    check_plugin_schema(who + ": track generator '" + g.name + "'", g.schema, {"generator", "start_distance"});
  }
  for (const auto& l : mf.connector_laws) {
    claim("connector law", l.name);
    if (!l.force) throw PluginError(who + ": connector law '" + l.name + "' has no force function");
    if (l.memory_slots < 0 || l.memory_slots > kMaxLawMemorySlots)
      throw PluginError(who + ": connector law '" + l.name + "' declares memory_slots = " +
                        std::to_string(l.memory_slots) + ", outside [0, " + std::to_string(kMaxLawMemorySlots) + "]");
    if (!l.schema.choices.empty() || !l.schema.texts.empty())
      throw PluginError(who + ": connector law '" + l.name + "': a law's parameters must be numbers (no choices or texts)");
    check_plugin_schema(who + ": connector law '" + l.name + "'", l.schema,
                        {"name", "type", "a", "b", "point", "direction", "rail"});
  }

  const std::string plugin_name = "plugin '" + mf.plugin + "' " + mf.version;
  for (const auto& g : mf.track_generators) {
    PluginTrackGenerator e{g.name, shown, plugin_name, g.version, g.schema, &g, lp};
    e.schema.type = g.name;
    e.schema.kind = ComponentKind::track_generator;
    generators_.push_back(std::move(e));
  }
  for (const auto& l : mf.connector_laws) {
    PluginConnectorLaw e{l.name, shown, plugin_name, l.version, l.schema, &l, lp};
    e.schema.type = l.name;
    e.schema.kind = ComponentKind::connector;
    e.schema.axes = ConnectorAxes::vertical_or_lateral;
    laws_.push_back(std::move(e));
  }
  plugins_.push_back(std::move(lp));
  return shown;
}

const PluginTrackGenerator* PluginRegistry::find_generator(const std::string& name) const {
  for (const auto& g : generators_)
    if (g.name == name) return &g;
  return nullptr;
}

const PluginConnectorLaw* PluginRegistry::find_connector_law(const std::string& type) const {
  for (const auto& l : laws_)
    if (l.type == type) return &l;
  return nullptr;
}

bool plain_plugin_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
}

const PluginTrackGenerator* PluginRegistry::generator(const std::string& name) {
  if (!plain_plugin_name(name)) throw PluginError(not_plain(name));
  if (const auto* g = find_generator(name)) return g;
  if (name.empty() || looks_like_path(name) || locate(name).empty()) return nullptr;
  load(name);
  return find_generator(name);
}

const PluginConnectorLaw* PluginRegistry::connector_law(const std::string& type) {
  if (!plain_plugin_name(type)) return nullptr;  // the loader's "unknown connector type", with its suggestions
  if (const auto* l = find_connector_law(type)) return l;
  if (type.empty() || looks_like_path(type) || locate(type).empty()) return nullptr;
  load(type);
  return find_connector_law(type);
}

std::vector<std::string> PluginRegistry::generator_names() const {
  std::vector<std::string> v;
  for (const auto& g : generators_) v.push_back(g.name);
  return v;
}

void PluginRegistry::add_rail(BuiltinRail rail) {
  if (rail.name.empty()) throw PluginError("a built-in rail without a name");
  if (!rail.make) throw PluginError("built-in rail '" + rail.name + "' has no factory (make)");
  if (find_rail(rail.name)) throw PluginError("built-in rail '" + rail.name + "' is registered twice");
  rails_.push_back(std::move(rail));
}

const BuiltinRail* PluginRegistry::find_rail(const std::string& type) const {
  for (const auto& r : rails_)
    if (r.name == type) return &r;
  return nullptr;
}

std::vector<std::string> PluginRegistry::rail_names() const {
  std::vector<std::string> v;
  for (const auto& r : rails_) v.push_back(r.name);
  return v;
}

std::vector<std::string> PluginRegistry::connector_law_names() const {
  std::vector<std::string> v;
  for (const auto& l : laws_) v.push_back(l.type);
  return v;
}

PluginRegistry& plugin_registry() {
  // Deliberately leaked: never destroyed, so no library is unloaded while
  // anything made from it may still be alive (static destruction order).
  static PluginRegistry* r = new PluginRegistry(PluginRegistry::default_search_path());
  return *r;
}

}  // namespace railcar
