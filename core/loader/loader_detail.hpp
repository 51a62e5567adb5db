// The loader's parts (internal to core/loader): the value readers of one file
// (file_reader.cpp), component tables (component_reader.cpp), `extends`
// (extends.cpp), [solver], [rail] and [plugins] (solver_reader.cpp,
// rail_reader.cpp, plugins_reader.cpp), the --track options (track_options.cpp),
// [options] set (type_settings.cpp), [[truck]] expansion (truck_reader.cpp) and
// [[repeat]] blocks (repeat_blocks.cpp), a consist's [[car]] files (car_reader.cpp);
// toml_loader.cpp puts them together.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include <toml++/toml.h>

#include "core/loader/toml_loader.hpp"
#include "core/plugins/plugin_connectors.hpp"

namespace railcar {

class SetOverrides;

namespace loader_detail {

namespace fs = std::filesystem;
using Params = std::map<std::string, double>;

/// 2^53: the largest integer below which every integer is exactly a double.
inline constexpr std::int64_t kMaxExactInteger = std::int64_t{1} << 53;

/// Where relative paths of a file are resolved: the holding file's folder, or
/// for TOML given as text (load_assembly_text) its base folder.
struct Origin {
  std::string text_name;  // the shown name of the text, empty when loading a file
  fs::path text_dir;      // folder for paths in the text ("" = the working directory)
  fs::path dir_of(const std::string& holder) const {
    if (!text_name.empty() && holder == text_name) return text_dir;
    return fs::path(holder).parent_path();
  }
};

/// A path text given on the command line (an `options.set` value by `--set`:
/// its holder starts with "--") is relative to the working directory, as every
/// command-line path is (docs/lateral.md). One that names no file there is
/// refused at the option: "" if it is there, else the message, which says
/// where the car file's folder (`car_dir`) has the file if it does (the path
/// as a car file would resolve it).
std::string command_line_path_problem(const std::string& key, const std::string& path, const fs::path& car_dir);

/// The node's own file when TOML++ knows it (nodes merged from an `extends` base).
SourcePos pos_of(const toml::source_region& r, const std::string& file);

/// " (did you mean 'x'?)" for a close match (at most 2 edits), else "".
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates);

/// One file being read: its path (as given in messages), its parameters, the diagnostics sink.
struct FileReader {
  std::string file;
  Params params;
  Diagnostics& diag;
  const Origin& origin;
  /// Where each parameter was given (its value's position): a value that
  /// came from the command line is named in a range error at its use.
  std::map<std::string, SourcePos> param_pos = {};
  /// Parameters whose value was refused (reported once, at the value): a use
  /// of one is no second error (not a false "unknown parameter").
  std::set<std::string> refused_params = {};
  /// Set by number() when the value came from a `--set` parameter, else empty:
  /// " (MC = -5 from --set:1:15)".
  std::string command_line_note = {};

  /// The car's place along its consist (a [[car]]'s `position`, 0 for a car on its own): added
  /// to every x of the file as written, in decimal (decimal_sum.hpp).
  double car_shift = 0.0;
  /// x moved along the consist by car_shift.
  double along(double x) const;
  /// A position of this file in the car frame: moved by a truck's `offset`, then along the consist.
  Eigen::Vector3d placed(const Eigen::Vector3d& v, const Eigen::Vector3d& offset) const;

  /// Where each node made by a [[repeat]] block was written (a TOML++ copy loses it).
  std::unordered_map<const toml::node*, toml::source_region> written_at = {};

  /// Where `n` was written: its own source, or its template's for a repeated entry.
  toml::source_region source_of(const toml::node& n) const;
  SourcePos at(const toml::node& n) const { return pos_of(source_of(n), file); }

  /// A number, or "$name" / "-$name" of a [parameters] entry.
  std::optional<double> number(const toml::node& n, const std::string& subject, const std::string& key);
  /// A TOML integer or float (n.is_number()): finite, and an integer within +-2^53.
  std::optional<double> toml_number(const toml::node& n, const std::string& subject, const std::string& key);
  std::optional<std::string> word(const toml::node& n, const std::string& subject, const std::string& key);
  std::optional<Eigen::Vector3d> vector3(const toml::node& n, const std::string& subject, const std::string& key);
  /// Reads `[parameters]` of this file into params (existing entries, i.e. overrides, win).
  void read_parameters(const toml::table& root);
  void check_keys(const toml::table& t, const std::string& subject, const std::vector<std::string>& allowed);
  /// A component or truck name: not empty, only letters, digits, '_' and '-'
  /// (names become CSV column headers), and '.' for connectors and constraints
  /// (a body's or truck's name makes DOF names `<body>.<dof>`); a body may not
  /// be called "ground" (the fixed frame a connector's a or b may name).
  bool check_name(const toml::node& n, const std::string& name, const std::string& kind_word);

  static void add_schema_keys(const ComponentSchema& schema, std::vector<std::string>& allowed);
  /// The one validation of schema values, for components, plugin connector laws
  /// and track generators alike: required keys present, numbers in range (and
  /// whole where the schema says so), choices among their words, texts strings
  /// (paths relative to the file holding the key); then the defaults.
  void schema_values(const toml::table& t, const ComponentSchema& schema, const std::string& subject,
                     const SourcePos& table_pos, ParameterValues& out);

  /// Reads one [[body]], [[connector]] or [[constraint]] table. `offset` moves
  /// positions from the truck frame to the car frame; `suffix` renames.
  std::optional<ComponentSpec> component(const toml::table& t, ComponentKind kind, const Eigen::Vector3d& offset,
                                         const std::string& suffix, const PluginConnectorLaw** law_out = nullptr);
  /// A validated connector of a plugin law: its parameters in schema order, then the law's own check.
  void plugin_connector(ComponentSpec c, const PluginConnectorLaw& law, AssemblySpec& spec);
  /// Replaces `root`'s [[repeat]] blocks by the entries they make, in the
  /// [[body]], [[connector]] and [[constraint]] arrays at the blocks' places
  /// (repeat_blocks.cpp). Before --set applies, so that it reaches them.
  void expand_repeats(toml::table& root);
  /// Reads the [[body]], [[connector]] and [[constraint]] arrays of `root`.
  void components(const toml::table& root, AssemblySpec& spec, const Eigen::Vector3d& offset,
                  const std::string& suffix);
};

/// Parses the file at `path` (shown as `shown`); a problem is reported at
/// `referenced_at` (the key naming the file), or at shown:1:1.
std::optional<toml::table> parse(const fs::path& path, const std::string& shown, Diagnostics& diag,
                                 const SourcePos& referenced_at);

/// While one is alive, parse() appends every file it reads on this thread to
/// `files` (LoadResult::source_files: what the assembly is made from).
struct ReadFiles {
  ReadFiles();
  ~ReadFiles();
  ReadFiles(const ReadFiles&) = delete;
  ReadFiles& operator=(const ReadFiles&) = delete;
  std::vector<std::string> files;

 private:
  ReadFiles* outer_;
};

/// The file's identity for cycle checks: the same file by any path.
fs::path identity(const fs::path& p);

/// " -> " joined file names of a chain ending in `last`, for cycle messages.
std::string chain_text(const std::vector<fs::path>& chain, const fs::path& last);

/// The most files an `extends` chain may hold, the car file included
/// (docs/assembly-format.md): a longer chain is a mistake, not a design.
inline constexpr std::size_t kMaxExtendsChain = 100;

/// Parses `path`, following a chain of `extends` (relative to each file).
/// `chain` receives the files of the chain (identities): a file that extends
/// one of them is a cycle, reported before it is read again.
std::optional<toml::table> parse_with_extends(const fs::path& path, Diagnostics& diag, const SourcePos& at,
                                              std::vector<fs::path>& chain);
/// The same for TOML text: its `extends` is relative to origin.text_dir.
std::optional<toml::table> parse_text_with_extends(std::string_view text, const Origin& origin, Diagnostics& diag,
                                                   std::vector<fs::path>& chain);

void read_solver(FileReader& r, const toml::table& root, AssemblySpec& spec);
void read_rail(FileReader& r, const toml::table& root, AssemblySpec& spec);
/// `[plugins] load = [...]`: libraries loaded before any type is resolved.
void read_plugins(FileReader& r, const toml::table& root, AssemblySpec& spec);

/// --track NAME and --track-param key=value, written into the [rail] table.
void apply_track_options(toml::table& root, const LoadOptions& o, Diagnostics& diag);

/// `[options] set = { "TYPE.KEY" = value }` on every component of built-in type TYPE.
void apply_type_settings(FileReader& r, const toml::table& set, AssemblySpec& spec);

/// Each [[truck]] of `root`: its sub-assembly file read with its own offset and suffix.
void read_trucks(FileReader& car, const toml::table& root, const std::vector<fs::path>& chain, SetOverrides& sets,
                 AssemblySpec& spec);

void check_unique_names(AssemblySpec& spec, Diagnostics& diag);

/// A consist: a file whose `car` is an array of tables [[car]] (included car files), not the [car] table.
bool is_consist(const toml::table& root);

/// The [parameters] names of a file, for suggestions.
std::vector<std::string> declared_parameters(const toml::table& root);

/// Every component name of `spec` (bodies, connectors, constraints, plugin connectors).
std::set<std::string> all_names(const AssemblySpec& spec);

/// A car file read for a consist's [[car]] entry (car_reader.cpp): what the
/// entry gives it, and what its reading leaves for the renaming.
struct IncludedCar {
  std::string subject;                       // "car 'front'", for messages
  double shift = 0.0;                        // its place along the consist (FileReader::car_shift)
  Params params;                             // the entry's `parameters` (they win over the file's)
  std::map<std::string, SourcePos> param_pos;
  std::set<std::string> own;                 // names of the file's own entries (and its cars'), before its trucks'
  std::vector<std::string> truck_names;      // its trucks' names (and its cars' trucks', renamed)
};

/// The included cars' truck-level entries, appended after the consist's own
/// entries, and their trucks' (renamed) names.
struct IncludedTrucks {
  AssemblySpec level;
  std::vector<std::string> truck_names;
};

/// How --set and messages address a consist's [[car]]: its `name`, or its
/// `prefix` without the trailing '_' (prefix = "front_" is `car.front`); none
/// if it has neither as a string.
std::optional<std::string> car_address(const toml::table& car);

/// Every [[car]] of a consist `root`: each file read as a standalone car (its
/// `extends`, [[repeat]], [truck_parameters], trucks, [options]), its names
/// given the car's name and its positions moved by the car's position. Its
/// own entries are appended to `spec`; its trucks' are returned.
IncludedTrucks read_cars(FileReader& consist, const toml::table& root, const std::vector<fs::path>& chain,
                         const Origin& origin, AssemblySpec& spec);

/// Appends every component list of `from` to `to`.
void append_level(AssemblySpec& from, AssemblySpec& to);

/// Reads a parsed car file (after its `extends`) into `spec`: the --track and
/// --set overrides, then every table. `as`: the file is a consist's car.
void read_assembly(std::optional<toml::table> root, const std::vector<fs::path>& chain, const Origin& origin,
                   const LoadOptions& options, AssemblySpec& spec, Diagnostics& diag, IncludedCar* as = nullptr);

/// A body nothing connects; a lateral connector on bodies without a lateral freedom (connectivity.cpp).
void check_connectivity(const AssemblySpec& spec, Diagnostics& diag);

}  // namespace loader_detail
}  // namespace railcar
