#include "core/integrator/rk4.hpp"

#include <algorithm>

#include "core/kernel/force_kernel.hpp"

namespace railcar {

void Rk4::step(const Model& m, Data& d, RailInput& rail, double& t, double* y, double h, bool first_call) {
  const int n = 2 * m.nq;
  if (first_call) {
    rail.update(t, true, d.rail_z.data(), d.rail_zd.data());
    std::fill(d.slip.begin(), d.slip.end(), 0.0);
    std::fill(d.qdd_prev.begin(), d.qdd_prev.end(), 0.0);
    std::fill(d.plugin_memory.begin(), d.plugin_memory.end(), 0.0);
  }
  // Distinct arrays (restrict): the stage updates vectorise. Same operations and
  // order as RK4SYS (eq. 4.3.1), except that x / 2 is computed as x * 0.5: the
  // same correctly rounded value for every double (a power-of-two scaling), without
  // the divisions, which cost more than the rest of each stage update.
  double* __restrict yt = ytemp.data();
  double* __restrict y_ = y;
  const double* __restrict a = k1.data();
  const double* __restrict b = k2.data();
  const double* __restrict c = k3.data();
  const double* __restrict e = k4.data();
  derivative(m, d, y_, k1.data());
  for (int i = 0; i < n; ++i) yt[i] = y_[i] + (h * a[i]) * 0.5;
  const double thalf = t + h * 0.5;
  rail.update(thalf, false, d.rail_z.data(), d.rail_zd.data());  // stage 2
  derivative(m, d, yt, k2.data());
  for (int i = 0; i < n; ++i) yt[i] = y_[i] + (h * b[i]) * 0.5;
  derivative(m, d, yt, k3.data());  // stage 3 reuses stage 2's rail
  for (int i = 0; i < n; ++i) yt[i] = y_[i] + (h * c[i]);
  t = t + h;
  rail.update(t, false, d.rail_z.data(), d.rail_zd.data());  // stage 4
  derivative(m, d, yt, k4.data());
  for (int i = 0; i < n; ++i) y_[i] = y_[i] + h * (a[i] + 2.0 * (b[i] + c[i]) + e[i]) / 6.0;
  commit_step(m, d, y);
}

}  // namespace railcar
