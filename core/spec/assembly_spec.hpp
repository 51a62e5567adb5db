// An assembly as read from TOML, validated against the component schemas, with
// the source position of every node kept for later messages (the assembler
// reports unknown names at the position of the reference). Truck sub-assemblies
// are already expanded: their bodies are named `<body>_<truck>` and their
// positions are in the car frame.
#pragma once

#include <Eigen/Dense>
#include <map>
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
  SourcePos a_pos, b_pos;
  // Constraints (sideframe_on_wheelsets).
  std::string sideframe;
  std::vector<std::string> wheelsets;
  SourcePos refs_pos;
  const std::string& type() const { return entry->schema->type; }
};

struct SolverSpec {
  std::string numerics = "exact";  // "exact" | "listing"
  double gravity = 9.80665;        // [m/s^2]; the listing's GRAV is 9.8055
  double step = 1e-4;              // [s]
  double duration = 5.0;           // [s]
  double speed = 7.0;              // [m/s]
};

struct RailSpec {
  std::string type = "flat";  // "listing_random" | "harmonic" | "flat"
  int track_class = 4;
  double seed = .08786786;
  double amplitude = 0.0127, period = 23.7744;  // harmonic [m]
};

struct AssemblySpec {
  std::string file;
  std::string description;
  std::vector<ComponentSpec> bodies, connectors, constraints;
  SolverSpec solver;
  RailSpec rail;
  std::map<std::string, double> initial_state;  // DOF name -> position [m or rad]
  std::map<std::string, SourcePos> initial_state_pos;
};

}  // namespace railcar
