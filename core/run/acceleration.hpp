// The accelerations of a run at an output step: ydot = f(t, y) evaluated at the
// step's accepted state, on a copy of the evaluation data, so that the run's
// own Data (slider memories, the listing lag, forces) and so its bits are
// untouched. With the rails as the step left them (RK4's stage 4, at t) and the
// committed memories, this is exactly the k1 that the next RK4 step computes
// (core/integrator/rk4.cpp): the acceleration the integrator itself uses at
// that state, not a difference of velocities.
#pragma once

#include <vector>

#include "core/assembler/model.hpp"

namespace railcar {

class AccelerationProbe {
 public:
  /// ydot at (y, d): positions' rates in [0, nq), accelerations in [nq, 2 nq).
  const std::vector<double>& operator()(const Model& m, const Data& d, const std::vector<double>& y);

 private:
  Data scratch_;
  std::vector<double> ydot_;
};

}  // namespace railcar
