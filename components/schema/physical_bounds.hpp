// Physical bounds of assembly numbers (docs/robustness.md): what a freight car
// can be, with a wide margin, so that a typo (1e300, a misplaced exponent) is an
// error at load time instead of a NaN at run time. The schemas use them as
// their ranges (one declaration drives validation and docs/components.md); the
// loader uses the position and initial-state bounds for keys without a schema.
#pragma once

namespace railcar::bounds {

// Strictly positive quantities (masses, inertias, stiffnesses, lengths) have a
// tiny positive lower bound: zero is as wrong as a negative value (a massless
// body has no acceleration; a spring of zero stiffness does nothing).
inline constexpr double kMinPositive = 1e-6;

inline constexpr double kMaxMass = 1e7;          // [kg] 10 000 t; a loaded freight car is < 2e5 kg
inline constexpr double kMaxInertia = 1e9;       // [kg m^2] the listing's carbody pitch is 1.7e6
inline constexpr double kMaxStiffness = 1e12;    // [N/m] 1000x the listing's rigid friction spring (1e9)
inline constexpr double kMaxDamping = 1e10;      // [N s/m] the listing's largest (Stucki C1) is 3.5e6
inline constexpr double kMaxForce = 1e9;         // [N] 100x the weight of a 100 t car
inline constexpr double kMaxLength = 1e3;        // [m] lengths, positions, heights: a car is < 100 m
inline constexpr double kMaxClearance = 1.0;     // [m] clearances and gaps: real ones are mm to cm
inline constexpr double kMaxAngleClearance = 0.5;  // [rad] angular clearances (a warp stop's): real ones are tens of mrad
inline constexpr double kMaxVelocity = 100.0;    // [m/s] velocity breakpoints
inline constexpr double kMaxRigidity = 1e13;     // [N m^2] EI, GJ of a carbody (listing 3e8, 2e8)
inline constexpr double kMaxModalDamping = 1e10; // [N s/m, N m s/rad] modal dampings
inline constexpr double kMaxFactor = 100.0;      // [1] load factors
inline constexpr double kMaxInitialOffset = 1.0; // [m or rad] an initial state further from 0 is a typo
inline constexpr double kMaxParameter = 1e12;    // [any] a [parameters] entry (SI), like the largest bound above

}  // namespace railcar::bounds
