// The rail inputs railcar provides in-process (`[rail] type = "NAME"`: flat,
// listing_random, harmonic). They register in the same registry as the track
// generators of loaded plugins (core/plugins/plugin_registry.hpp), which every
// `[rail]` is resolved through: the loader finds the type there, the run makes
// its rail input from the entry found (core/rail/reference_tracks.cpp), and the
// known types in an error are the registry's. What a rail needs of the car and
// the run it reads from RailRun, and what the host must know of it (it needs an
// axle; its rails are level) it declares here, so that no caller tests a type
// by its name.
//
// In-process only: none of this crosses a plugin library's boundary, so the
// plugin ABI (include/railcar/plugin.hpp, kAbiVersion) is untouched. RailRun
// extends the ABI's RunContext by what only the host has (the channel count,
// the listing's axle layout) without changing it.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "railcar/plugin.hpp"

namespace railcar {

class RailInput;  // core/rail/rail_input.hpp
struct RailSpec;  // core/spec/assembly_spec.hpp

/// What a built-in rail knows of the run it makes a rail input for: the
/// generator inputs a plugin gets (speed V, step H, duration T, start distance
/// s_0, the axles' car-frame x, front first) and the rail channels (2 per axle).
struct RailRun : plugin::RunContext {
  int rail_channels = 0;
  /// The listing's axle layout, LS = the lead truck's wheelbase and LCEN = the
  /// truck centre spacing [m]: four axles of which the fourth stands LS + LCEN
  /// behind the lead (two trucks of one wheelbase; 1e-9 m), as the listing's
  /// four rail generators and their transport lags assume. nullopt for any
  /// other layout (another number of axles, trucks of two wheelbases).
  struct ListingTrucks {
    double axle_spacing, truck_centres;
  };
  std::optional<ListingTrucks> listing_trucks() const;
};

/// One built-in rail input.
struct BuiltinRail {
  std::string name;  // the word in `[rail] type = "NAME"`
  /// Declared for the host: a rail that acts through wheels needs an axle on
  /// it (the car is refused without one); level rails (flat) are no track to
  /// rest on at the start (docs/track-inputs.md, "A rest start").
  bool needs_axles = true;
  bool level = false;
  /// The rail input for the [rail] table's built-in keys (track_class, seed,
  /// amplitude, period) and the run; throws std::invalid_argument.
  std::unique_ptr<RailInput> (*make)(const RailSpec& rail, const RailRun& run) = nullptr;
};

class PluginRegistry;
/// Registers the built-in rails in `registry`, in the order messages list them
/// (core/plugins/builtin_rails.cpp); every PluginRegistry calls it when it is made.
void register_builtin_rails(PluginRegistry& registry);

/// What the process-wide registry's entry for `rail` declares (plugin
/// generators act through wheels and are not level; an unknown type is taken
/// as needing axles, not level).
bool rail_needs_axles(const RailSpec& rail);
bool rail_is_level(const RailSpec& rail);

}  // namespace railcar
