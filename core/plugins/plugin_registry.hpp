// The host side of railcar plugins (docs/plugins.md): finds plugin libraries by
// name along a search path, loads them with local symbol visibility, checks
// their ABI version before calling anything else, reads their manifests and
// registers the track generators and connector laws they provide, refusing a
// name that a built-in component or another plugin already has.
//
// It is also the one registry of rail inputs: the built-in rails (`[rail]
// type`, core/plugins/builtin_rail.hpp) are registered in every registry when
// it is made, beside the generators of the plugins it loads (`[rail]
// generator`). The two keys name two sets, so `type = "harmonic"` (the
// built-in Section 5.1 input) and `generator = "harmonic"` (the plugin) stay
// what they were.
//
// Lifetime: a registry keeps every library it loaded until it is destroyed,
// and the process-wide registry (plugin_registry()) is never destroyed, so a
// library stays loaded for the life of the process: schemas, law function
// pointers and profiles made by its generators never dangle. Profiles also hold
// their library themselves (it is bound into their deleter), so a profile made
// through a local registry outlives that registry safely.
//
// Every error is a PluginError naming the library file (and the plugin and the
// name involved); exceptions thrown by plugin code are caught while the library
// is loaded and turned into PluginErrors.
#pragma once

#include <deque>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/plugins/builtin_rail.hpp"
#include "railcar/plugin.hpp"

namespace railcar {

struct PluginError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LoadedPlugin;  // one loaded library and its manifest (plugin_registry.cpp)

/// A track generator provided by a loaded plugin.
struct PluginTrackGenerator {
  std::string name;
  std::string library;  // the file it came from
  std::string plugin;   // the plugin's own name and version, for messages
  std::string version;  // the generator's version
  ComponentSchema schema;  // type = name, kind = track_generator
  /// "track generator 'NAME' (plugin PLUGIN, LIBRARY)", for messages.
  std::string label() const;
  /// Calls the generator's factory; an exception from the plugin (or a null
  /// profile) becomes a PluginError naming it. The profile keeps the library loaded.
  std::shared_ptr<const RailProfile> make(const ParameterValues& values, const plugin::RunContext& run) const;

  const plugin::TrackGenerator* entry = nullptr;
  std::shared_ptr<const LoadedPlugin> owner;
};

/// A connector law provided by a loaded plugin (see core/plugins/plugin_connectors.hpp).
struct PluginConnectorLaw {
  std::string type;     // the TOML connector type
  std::string library;
  std::string plugin;
  std::string version;
  ComponentSchema schema;  // type, kind = connector, axes = vertical_or_lateral
  /// "connector law 'TYPE' (plugin PLUGIN, LIBRARY)", for messages.
  std::string label() const;
  /// The law's own check across parameters (schema order): "" if fine or if it
  /// has none; an exception from the plugin becomes a PluginError.
  std::string check(const std::vector<double>& params) const;

  const plugin::ConnectorLaw* law = nullptr;  // force, memory_slots; valid while `owner` lives
  std::shared_ptr<const LoadedPlugin> owner;
};

/// Bounds on what a plugin declares, checked at load (docs/plugins.md): a
/// connector law's memory per connector (the run allocates it for every
/// connector of the law) and the keys of any schema.
inline constexpr int kMaxLawMemorySlots = 64;
inline constexpr std::size_t kMaxSchemaEntries = 64;

class PluginRegistry {
 public:
  /// `search_path`: folders searched in order for a library given by name.
  explicit PluginRegistry(std::vector<std::filesystem::path> search_path);
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// The default search path: the folders in RAILCAR_PLUGIN_PATH (':'-separated,
  /// in order; the user's choice wins), then the installed plugin folder
  /// (<prefix>/lib/railcar/plugins, found from the running program's location
  /// <prefix>/bin), then the build tree's plugin folder.
  static std::vector<std::filesystem::path> default_search_path();
  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

  /// Loads a library and registers what it provides; throws PluginError.
  /// `name_or_path`: a path if it contains '/' or ends in ".so" (relative paths
  /// are relative to `base_dir`), otherwise a name, found as NAME.so or
  /// libNAME.so in the first search-path folder that has one. Loading a file
  /// that is already loaded does nothing. Returns the file loaded.
  std::string load(const std::string& name_or_path, const std::filesystem::path& base_dir = {});

  /// What loaded plugins provide; nullptr if none provides `name` (loads nothing).
  const PluginTrackGenerator* find_generator(const std::string& name) const;
  const PluginConnectorLaw* find_connector_law(const std::string& type) const;
  /// The same, but if no loaded plugin provides `name` and a library named
  /// `name` is on the search path, loads it first (so `--track fra_psd` needs
  /// no explicit load). nullptr if there is no such library or it does not
  /// provide `name`; throws PluginError if the library fails to load.
  /// A name never resolves to a path ("../x", "a/b"): a generator's name that is
  /// not plain (plain_plugin_name) throws PluginError, a law's type gives nullptr.
  const PluginTrackGenerator* generator(const std::string& name);
  const PluginConnectorLaw* connector_law(const std::string& type);

  std::vector<std::string> generator_names() const;
  std::vector<std::string> connector_law_names() const;

  /// Registers a rail input railcar provides in-process (`[rail] type = NAME`);
  /// throws PluginError for an empty name, no factory or a name registered
  /// already. The registry's constructor registers the built-in rails.
  void add_rail(BuiltinRail rail);
  /// The rail `[rail] type = NAME` names; nullptr if none (loads nothing).
  const BuiltinRail* find_rail(const std::string& type) const;
  /// Their names, in registration order (for messages).
  std::vector<std::string> rail_names() const;

 private:
  std::filesystem::path locate(const std::string& name) const;  // empty if not found
  std::vector<std::filesystem::path> search_path_;
  std::vector<std::shared_ptr<const LoadedPlugin>> plugins_;
  std::deque<PluginTrackGenerator> generators_;  // deque: stable addresses
  std::deque<PluginConnectorLaw> laws_;
  std::deque<BuiltinRail> rails_;
};

/// A name a plugin may register and a file or option may give: letters, digits,
/// '_' and '-' only, not empty. Anything else ('/', "..", a NUL) names no
/// generator or law, and is refused before it can be read as a path.
bool plain_plugin_name(const std::string& name);


/// The process-wide registry, with the default search path; never destroyed
/// (libraries stay loaded for the process lifetime).
PluginRegistry& plugin_registry();

}  // namespace railcar
