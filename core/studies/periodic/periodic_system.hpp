// What the periodic-response engine (shooting.hpp, floquet.hpp,
// continuation.hpp) needs of a forced system: the state after whole periods of
// its forcing, from a given state, at a given parameter (the car's speed, an
// oscillator's forcing frequency). The car (car_period_map.hpp) answers it with
// the model's own RK4 integrator and kernel; the tests' oscillators with their
// own few lines. The engine never sees time, only this map.
#pragma once

#include <string>
#include <vector>

namespace railcar::periodic {

class PeriodicSystem {
 public:
  virtual ~PeriodicSystem() = default;
  /// Number of state components (everything that carries over from one period
  /// to the next: positions, rates and any memory such as slider states).
  virtual int dimension() const = 0;
  /// The forcing period at parameter p [s].
  virtual double period(double p) const = 0;
  /// x <- the state after `periods` forcing periods from x, at parameter p.
  /// False when the integration failed (non-finite or runaway state); x is then unspecified.
  virtual bool advance(double p, int periods, std::vector<double>& x) = 0;
  /// advance(ps[i], periods, xs[i]) for each i in turn, up to the first that
  /// fails: ok[i] its result (false past it, xs[i] unspecified there). The
  /// engine's batches of integrations that do not depend on each other (the
  /// monodromy's columns, a perturbation check's runs, Newton-Picard's
  /// directional derivatives) come here, so that a system may run them
  /// together (the car: in the lanes of its lane kernel, car_period_map.hpp)
  /// as long as every result, and what the system holds after the call (its
  /// discretisation), are those of advance() in turn.
  virtual void advance_all(const std::vector<double>& ps, int periods, std::vector<std::vector<double>>& xs,
                           std::vector<char>& ok) {
    ok.assign(xs.size(), 0);
    for (size_t i = 0; i < xs.size(); ++i)
      if (!(ok[i] = advance(ps[i], periods, xs[i]))) return;
  }
  /// Integrations at several parameters at once, each on its own (block
  /// shooting, shoot_block in shooting.hpp: one point of a speed grid per
  /// integration): xs[i] <- the state after `periods` periods from xs[i] at
  /// ps[i], with the discretisation fix_discretisation(ps[i]) holds, as
  /// fix_discretisation(ps[i]) then advance(ps[i], periods, xs[i]) would give
  /// it, for every i whatever the others' results (ok[i] its result, xs[i]
  /// unspecified where it failed). What the system holds after the call is
  /// unspecified: a caller fixes its discretisation again before advance().
  /// A system may run them together (the car: in lanes, each lane at its own
  /// speed) as long as every result is the one above.
  virtual void advance_each(const std::vector<double>& ps, int periods, std::vector<std::vector<double>>& xs,
                            std::vector<char>& ok) {
    ok.assign(xs.size(), 0);
    for (size_t i = 0; i < xs.size(); ++i) {
      fix_discretisation(ps[i]);
      ok[i] = advance(ps[i], periods, xs[i]);
    }
  }
  /// Keeps the discretisation chosen for parameter p (the car: its RK4 steps
  /// per period) until the next call, so that the map stays continuous in p
  /// while the engine differentiates and corrects about p. The engine calls it
  /// before it shoots at p and before each continuation step from p. A
  /// discretisation that followed p by itself would jump (the car's whole
  /// number of steps per period changes every 1e-4 s of period, about every
  /// 1e-3 m/s) and, with the contact and friction switches falling differently
  /// into the steps, its state after a period would jump by micrometres: more
  /// than the corrector's tolerance.
  virtual void fix_discretisation(double /*p*/) {}
  /// A typical size of each state component: finite-difference steps and the
  /// norms that judge convergence are relative to it (components of different
  /// units: m, rad, m/s, N).
  virtual std::vector<double> scale() const = 0;
  /// The components that are memories of elements that can hold (the car's
  /// friction-wedge sliders): while the element holds over the whole period,
  /// the period gives the component back bit for bit (ds/dt = 0 exactly), and
  /// any nearby value of it is another periodic response. The engine holds
  /// such a component where a period leaves it unchanged (held_memories,
  /// shooting.hpp) instead of solving for it.
  virtual std::vector<int> memory_components() const { return {}; }
  /// The components of the lateral plane (the car's lateral translations and
  /// yaws, and their rates), which a section may find wandering while the rest
  /// (vertical, roll, pitch, memories) repeats (poincare_section.hpp). None by default.
  virtual std::vector<int> lateral_components() const { return {}; }
  /// A name for state component i (consoles: which components do not repeat).
  virtual std::string component_name(int i) const { return "x[" + std::to_string(i) + "]"; }
};

}  // namespace railcar::periodic
