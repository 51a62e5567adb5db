// Constants of the TERM listing.
#pragma once

namespace term {

/// FUNCT: GRAV = 9.8055D0 [m/s^2] (not the standard 9.80665).
inline constexpr double GRAV = 9.8055;

/// The 56 state variables of Table 2 / the listing's Y array, 0-based here:
/// index i holds Y(i+1).
inline constexpr int NSTATE = 56;

/// Seed of all four rail generators (MAIN: SEEDF1 = .08786786D0).
inline constexpr double LISTING_SEED = .08786786;

}  // namespace term
