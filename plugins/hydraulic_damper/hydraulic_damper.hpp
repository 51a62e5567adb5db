// hydraulic_damper: a hydraulic damper with blow-off (docs/track-inputs.md, last
// section). Sign convention as railcar::viscous_damper_force: v = du_b/dt - du_a/dt
// [m/s]; F [N] has the sign of v (F = C v for a plain viscous damper). "Rebound"
// below is v >= 0: extension when a is below b; with a above b (the shipped
// trucks' convention, docs/assembly-format.md sign rule) v > 0 is compression.
//
//   rebound (v >= 0):      F =  C1r v                          for  C1r v <= Fbr
//                          F =  Fbr + C2r (v - Fbr / C1r)      beyond (blow-off)
//   compression (v < 0):   F = -(C1c |v|)                      for  C1c |v| <= Fbc
//                          F = -(Fbc + C2c (|v| - Fbc / C1c))  beyond
// Force is continuous at each blow-off velocity v_b = Fb / C1; the slope drops
// from C1 to C2 there (0 <= C2 <= C1). Symmetric when the compression values
// equal the rebound values (HydraulicDamperOptions::symmetric).
#pragma once

namespace railcar::hydraulic_damper {

struct HydraulicDamperOptions {
  double c1_rebound = 0;       // [N s/m] C1r > 0, slope below blow-off in rebound
  double c2_rebound = 0;       // [N s/m] C2r, 0 <= C2r <= C1r, slope beyond blow-off
  double blowoff_rebound = 0;  // [N] Fbr > 0, rebound force at which the valve opens
  double c1_compression = 0;   // [N s/m] C1c > 0
  double c2_compression = 0;   // [N s/m] 0 <= C2c <= C1c
  double blowoff_compression = 0;  // [N] Fbc > 0
  /// The same law both ways.
  static HydraulicDamperOptions symmetric(double c1, double c2, double blowoff) {
    return {c1, c2, blowoff, c1, c2, blowoff};
  }
};

/// The force law above; a pure function, no validation (see HydraulicDamper).
inline double hydraulic_damper_force(const HydraulicDamperOptions& p, double v) {
  if (v >= 0.0) {
    const double f = p.c1_rebound * v;
    return f <= p.blowoff_rebound ? f : p.blowoff_rebound + p.c2_rebound * (v - p.blowoff_rebound / p.c1_rebound);
  }
  const double u = -v;
  const double f = p.c1_compression * u;
  return -(f <= p.blowoff_compression
               ? f
               : p.blowoff_compression + p.c2_compression * (u - p.blowoff_compression / p.c1_compression));
}

class HydraulicDamper {
 public:
  /// Throws std::invalid_argument naming the first offending option.
  explicit HydraulicDamper(const HydraulicDamperOptions& o);
  double force(double v) const { return hydraulic_damper_force(o_, v); }
  const HydraulicDamperOptions& options() const { return o_; }

 private:
  HydraulicDamperOptions o_;
};

}  // namespace railcar::hydraulic_damper
