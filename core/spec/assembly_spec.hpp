// An assembly as read from TOML, validated against the component schemas, with
// the source position of every node kept for later messages (the assembler
// reports unknown names at the position of the reference). Truck sub-assemblies
// are already expanded: their bodies are named `<body>_<truck>` and their
// positions are in the car frame.
#pragma once

#include <Eigen/Dense>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/registry.hpp"
#include "core/spec/diagnostics.hpp"

namespace railcar {

struct ComponentSpec {
  std::string name;
  const RegistryEntry* entry = nullptr;  // never null in a spec that loaded without errors
  SourcePos pos;                         // the component's table
  ParameterValues values;                // defaults filled in
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // bodies: position; connectors: point [m]
  // Connectors: bodies a and b ("ground" for a fixed point), axis, rail side.
  std::string a, b, direction, rail;
  SourcePos a_pos, b_pos, direction_pos;
  // Constraints (sideframe_on_wheelsets).
  std::string sideframe;
  std::vector<std::string> wheelsets;
  SourcePos refs_pos;                    // the sideframe's name
  std::vector<SourcePos> wheelsets_pos;  // each wheelset's name
  // Bodies: named points (`points = { name = [x, y, z] }`), car frame [m], in name order.
  std::vector<std::pair<std::string, Eigen::Vector3d>> points;
  const std::string& type() const { return entry->schema->type; }
};

struct PluginConnectorLaw;    // core/plugins/plugin_registry.hpp
struct PluginTrackGenerator;  // core/plugins/plugin_registry.hpp

/// A [[connector]] whose type is a plugin connector law (core/plugins/plugin_connectors.hpp).
struct PluginConnectorSpec {
  ComponentSpec base;  // as a built-in connector's, but entry == nullptr
  const PluginConnectorLaw* law = nullptr;
  std::vector<double> params;  // in the law's schema order, defaults filled in
};

struct SolverSpec {
  std::string numerics = "exact";  // "exact" | "listing"
  double gravity = 9.80665;        // [m/s^2]; the listing's GRAV is 9.8055
  double step = 1e-4;              // [s]
  double duration = 5.0;           // [s]
  double speed = 7.0;              // [m/s]
  /// Where `railcar run` starts: "initial_state" (the file's [initial_state],
  /// the listing's Y0) or "rest" (static equilibrium, core/analysis/rest_start.hpp).
  /// The loader resolves an absent key: "initial_state" if the file has that table, else "rest".
  std::string start;
};

/// A `[[rail.overlay]]` entry: a plugin track generator whose profile is added
/// to the run's track, whatever that is (docs/track-inputs.md, "Discrete defects").
struct RailOverlaySpec {
  std::string generator;
  const PluginTrackGenerator* entry = nullptr;
  ParameterValues values;  // validated by its schema, defaults filled in
  SourcePos pos;           // of its `generator` key
};

struct RailSpec {
  std::string type = "flat";  // a built-in rail of the rail registry (core/plugins/builtin_rail.hpp)
  SourcePos type_pos;         // of the `type` key (file empty: not given)
  int track_class = 4;
  double seed = .08786786;
  double amplitude = 0.0127, period = 23.7744;  // harmonic [m]
  // `generator = "NAME"`: a plugin track generator instead of `type`
  // (core/rail/profile_rail.hpp); its parameters are the table's other keys.
  std::string generator;  // empty: none
  const PluginTrackGenerator* generator_entry = nullptr;
  ParameterValues generator_values;  // validated by its schema, defaults filled in
  SourcePos generator_pos;           // of the `generator` key, for run-time errors
  // s_0 [m]: the lead axle's distance along the profile at t = 0; default
  // x_lead - x_rear, so that the rear axle starts at s = 0.
  std::optional<double> start_distance;
  /// Profiles added on top of the track above (the `defect` plugin's defects, or any generator).
  std::vector<RailOverlaySpec> overlays;
};

struct AssemblySpec {
  std::string file;
  std::string description;
  std::vector<ComponentSpec> bodies, connectors, constraints;
  std::vector<PluginConnectorSpec> plugin_connectors;  // core/plugins/plugin_connectors.hpp
  std::vector<std::string> plugin_libraries;           // files loaded for [plugins] load
  SolverSpec solver;
  RailSpec rail;
  std::map<std::string, double> initial_state;  // DOF name -> position [m or rad]
  std::map<std::string, SourcePos> initial_state_pos;
};

/// The bodies with the given role (components/bodies/body_role.hpp), in file order.
inline std::vector<std::string> body_names_with_role(const AssemblySpec& spec, const std::string& role) {
  std::vector<std::string> names;
  for (const ComponentSpec& b : spec.bodies) {
    const auto r = b.values.words.find("role");
    if (r != b.values.words.end() && r->second == role) names.push_back(b.name);
  }
  return names;
}

/// The bodies with role "carbody", in file order: what the metrics and frequency-response measure.
inline std::vector<std::string> carbody_names(const AssemblySpec& spec) { return body_names_with_role(spec, "carbody"); }

}  // namespace railcar
