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
  derivative(m, d, y, k1.data());
  for (int i = 0; i < n; ++i) ytemp[i] = y[i] + (h * k1[i]) / 2.0;
  const double thalf = t + (h / 2.0);
  rail.update(thalf, false, d.rail_z.data(), d.rail_zd.data());  // stage 2
  derivative(m, d, ytemp.data(), k2.data());
  for (int i = 0; i < n; ++i) ytemp[i] = y[i] + (h * k2[i]) / 2.0;
  derivative(m, d, ytemp.data(), k3.data());  // stage 3 reuses stage 2's rail
  for (int i = 0; i < n; ++i) ytemp[i] = y[i] + (h * k3[i]);
  t = t + h;
  rail.update(t, false, d.rail_z.data(), d.rail_zd.data());  // stage 4
  derivative(m, d, ytemp.data(), k4.data());
  for (int i = 0; i < n; ++i) y[i] = y[i] + h * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]) / 6.0;
  commit_step(m, d, y);
}

}  // namespace railcar
