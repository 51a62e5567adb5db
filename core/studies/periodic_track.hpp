// The periodic track of a case (issue #27): one period of its `harmonic`
// generator's input (docs/track-inputs.md), repeated without end
// (core/rail/periodic_profile.hpp), for the stepped speed sweep
// (core/studies/stepped_sweep.hpp) and the periodic response (`railcar
// periodic`). The period is the joint spacing `rail_length` for twist_roll
// and pitch_bounce (either shape), `period` / 2 for section_5_1 (the
// rectified sine |sin(2 pi s / period)|); the window repeated is one whole
// period past the lead-in, the amplitude ramp and (twist_roll, section_5_1)
// the right rail's lag, where both rails have their full joints.
#pragma once

#include "core/studies/stepped_sweep.hpp"
#include "core/assembler/model.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {

/// Throws BadInput (core/util/exit_codes.hpp) naming the problem: a track that
/// is not the `harmonic` generator, one with [[rail.overlay]] profiles (not
/// periodic), or too few `cycles` to hold one full period past the ramp.
PeriodicTrack periodic_track(const AssemblySpec& spec, const Model& m);

}  // namespace railcar
