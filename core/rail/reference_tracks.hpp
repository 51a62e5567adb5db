// The listing's random track (RAILF1..RAILR2) and the Section 5.1 harmonic
// input, taken from the reference port (tests/reference/term_track) through an
// adapter so that the assembled car sees exactly the reference's rail inputs.
// With four axles (the listing's two two-axle trucks) they are the listing's
// four generators with its transport lags (the axle spacings), bit for bit;
// any other number of axles samples the same track at each axle's own distance
// (issue 13). Moving the RAIL port into core/rail is left to a later
// change (tests/reference is not ours to edit).
#pragma once

#include <memory>
#include <string>

#include "core/assembler/model.hpp"
#include "core/rail/rail_input.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {

/// The rail input named by spec.rail for this model; throws std::invalid_argument
/// (naming the problem) if the layout cannot carry it.
std::unique_ptr<RailInput> make_rail_input(const RailSpec& rail, const Model& m, double speed, double step);

/// The run's rail input: a plugin track generator if spec.rail.generator is set
/// (core/rail/profile_rail.hpp, with the solver's speed, step, duration and
/// numerics), otherwise the built-in `type` above.
std::unique_ptr<RailInput> make_rail_input(const AssemblySpec& spec, const Model& m);

}  // namespace railcar
