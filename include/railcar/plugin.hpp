// The railcar plugin ABI: everything a plugin library needs (with
// railcar/parameter_spec.hpp and railcar/rail_profile.hpp, which it includes).
//
// A plugin is a shared library (a CMake MODULE) built with the same compiler
// and standard library as railcar and with -fvisibility=hidden. It exports two
// symbols under fixed Boost.DLL aliases, written by RAILCAR_PLUGIN below:
//  - `railcar_plugin_abi_version`: a std::uint32_t, the kAbiVersion the plugin
//    was compiled against. The host reads it before it calls anything else and
//    refuses a library whose version differs from its own.
//  - `railcar_plugin_manifest`: a function returning the Manifest, the list of
//    track generators and connector laws the library provides, each with a
//    name, a version and a parameter schema (the same ComponentSchema as the
//    built-in components, so TOML validation and error messages work alike).
// The C++ types below cross the library boundary by value, which is why the
// toolchain must match and why any change to them (or to the two headers
// above) needs a new kAbiVersion.
//
// Exceptions thrown by a plugin's functions are caught by the host and reported
// as errors naming the plugin. A connector law's `force` must not throw (it runs
// in the force kernel's loop).
#pragma once

#include <boost/config.hpp>
#include <boost/dll/alias.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "railcar/parameter_spec.hpp"
#include "railcar/rail_profile.hpp"

namespace railcar::plugin {

/// Version 1: the first plugin ABI (railcar 0.1).
/// Version 2: RailProfile::sample, all axles in one call (a new virtual function).
/// Version 3: ConnectorLaw::tangent and ConnectorLaw::clearance (a plugin law
/// declares its stiffness and damping and its contact gate, as built-in laws do).
/// Version 4: RailPoint's lateral fields (left_y, left_y_slope, right_y,
/// right_y_slope): a larger RailPoint, so a version-3 plugin is refused.
/// Version 5: RailProfile::sample_lanes, every lane of a lane run in one call
/// (a new virtual function: RailProfile's table of virtual functions changed,
/// so a version-4 plugin is refused and must be rebuilt; a rebuilt one needs
/// no change, it gets the default, which calls each lane's `sample`).
/// Version 6: RailProfile::sample_lane_rows, the lanes' samples written as
/// rows of lanes (RailRows; another virtual function, so a version-5 plugin
/// is refused and must be rebuilt; a rebuilt one needs no change, it gets the
/// default, which declines, and the host calls sample_lanes as before).
inline constexpr std::uint32_t kAbiVersion = 6;

/// The alias names (fixed: the host looks them up by these strings).
inline constexpr const char* kAbiVersionAlias = "railcar_plugin_abi_version";
inline constexpr const char* kManifestAlias = "railcar_plugin_manifest";

/// What a track generator knows of the run it makes a profile for. Axle i
/// stands at distance s_i(t) = start_distance + speed t - (axle_x[0] - axle_x[i])
/// along the track: start_distance is the lead axle's distance at t = 0 and the
/// others trail it by their spacing (core/rail/profile_rail.hpp).
struct RunContext {
  double speed = 0;           // V [m/s], > 0
  double step = 0;            // H [s], the integrator's step (the listing samples its rail at H / 2)
  double duration = 0;        // T [s]
  double start_distance = 0;  // s_0 [m]
  std::vector<double> axle_x; // car-frame x of each axle [m], front (largest x) first
  /// The range of s the run samples [m]: the rear axle at t = 0 to the lead axle at t = T.
  double first_s() const { return axle_x.empty() ? start_distance : start_distance - (axle_x.front() - axle_x.back()); }
  double last_s() const { return start_distance + speed * duration; }
};

/// A track-input generator: makes the run's RailProfile from its validated
/// parameter values (defaults filled in; numbers in `values.numbers`, choices
/// and texts in `values.words`, path texts already resolved).
struct TrackGenerator {
  std::string name;     // the name in `[rail] generator = "..."` and `--track`
  std::string version;  // of this generator, e.g. "1.0"
  ComponentSchema schema;  // the host sets type = name and kind = track_generator
  std::unique_ptr<RailProfile> (*make)(const ParameterValues& values, const RunContext& run) = nullptr;
};

/// A connector law: the force of one relative coordinate. `force` gets the
/// instance's parameters in schema order (schema.parameters; numbers only), the
/// relative coordinate delta = u_b - u_a along the connector's axis [m] and its
/// rate [m/s] (the built-in connectors' convention: the force acts +F on body a
/// and -F on body b, so a viscous damper is F = C rate), and the instance's
/// `memory_slots` doubles of memory (zero at the start of a run); it returns F [N].
struct ConnectorLaw {
  std::string name;     // the TOML connector type
  std::string version;
  ComponentSchema schema;  // parameters only; the host sets type, kind = connector, axes = vertical_or_lateral
  int memory_slots = 0;
  double (*force)(const double* params, double delta, double rate, double* memory) = nullptr;
  /// Optional check across parameters (in schema order) that ranges cannot
  /// express; returns "" when they are fine, otherwise the problem.
  std::string (*check)(const double* params) = nullptr;
  /// Optional (ABI 3): the law's tangent stiffness dF/d delta [N/m] and damping
  /// dF/d rate [N s/m] where it is steepest, for the RK4 stable-step estimate
  /// (core/analysis/step_stability.hpp). Without it the host differentiates
  /// `force` about delta = 0, rate = 0, which misses a law that stiffens away
  /// from zero (a stop, a hardening spring).
  void (*tangent)(const double* params, double* stiffness, double* damping) = nullptr;
  /// Optional (ABI 3): for a gap element or contact (a stop, a bumper), the
  /// clearance left at delta [m]: > 0 open by that much, <= 0 in contact. The
  /// static equilibrium reports it, and the linearisation (modes, frequency
  /// response) leaves the element out where it is open at rest, as it does the
  /// built-in sidebearers and contacts. nullptr: the law always acts.
  double (*clearance)(const double* params, double delta) = nullptr;
};

struct Manifest {
  std::string plugin;   // the plugin's name, for messages
  std::string version;  // the plugin's version
  std::vector<TrackGenerator> track_generators;
  std::vector<ConnectorLaw> connector_laws;
};

using ManifestFunction = Manifest();

}  // namespace railcar::plugin

/// Exports the ABI version and `manifest_function` (a function `Manifest()`
/// visible at global scope, e.g. in an anonymous namespace) under the fixed
/// aliases. Use once, at global scope, in one source file of the plugin.
#define RAILCAR_PLUGIN(manifest_function)                                                       \
  namespace railcar_plugin_exports {                                                            \
  inline const std::uint32_t abi_version = ::railcar::plugin::kAbiVersion;                      \
  inline ::railcar::plugin::Manifest exported_manifest() { return manifest_function(); }        \
  }                                                                                             \
  BOOST_DLL_ALIAS(::railcar_plugin_exports::abi_version, railcar_plugin_abi_version)            \
  BOOST_DLL_ALIAS(::railcar_plugin_exports::exported_manifest, railcar_plugin_manifest)
