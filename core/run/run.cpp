#include "core/run/run.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/integrator/rk4.hpp"

namespace railcar {

std::vector<std::string> state_names(const Model& m) {
  std::vector<std::string> names = m.dof_names;
  for (const auto& n : m.dof_names) names.push_back(n + ".rate");
  return names;
}

std::vector<double> initial_state(const Model& m) {
  std::vector<double> y(2 * m.nq, 0.0);
  for (int k = 0; k < m.nq; ++k) y[k] = m.q0(k);
  return y;
}

double total_weight(const Model& m) {
  double w = 0.0;
  const std::string suffix = ".vertical";
  for (int k = 0; k < m.nq; ++k) {
    const std::string& n = m.dof_names[k];
    if (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      w -= m.gravity_force[k];
  }
  return w;
}

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::completed: return "completed";
    case RunStatus::failed: return "failed";
    case RunStatus::interrupted: return "interrupted";
  }
  return "?";
}

RunOutput run(const Model& m, RailInput& rail, const RunSettings& s, const StepObserver& observer) {
  const auto start = std::chrono::steady_clock::now();
  const int n = 2 * m.nq;
  RunOutput out;
  out.ymax.assign(n, 0.0);
  out.tmax.assign(n, 0.0);
  Data d(m);
  Rk4 rk4(n);
  const std::vector<double> y0 = initial_state(m);
  std::vector<double> y = y0;
  const std::vector<double>& wheel = d.force[static_cast<int>(ConnectorType::wheel_rail_contact)];
  out.wheel_force_max.assign(wheel.size(), -std::numeric_limits<double>::infinity());
  out.wheel_force_min.assign(wheel.size(), std::numeric_limits<double>::infinity());
  double t = 0.0, t_new = t + s.step;
  while (t_new <= s.duration) {
    rk4.step(m, d, rail, t, y.data(), s.step, out.steps == 0);
    ++out.steps;
    for (int i = 0; i < n; ++i)
      if (std::abs(y[i] - y0[i]) >= std::abs(out.ymax[i])) {
        out.ymax[i] = y[i] - y0[i];
        out.tmax[i] = t_new;
      }
    for (size_t w = 0; w < wheel.size(); ++w) {
      out.wheel_force_max[w] = std::max(out.wheel_force_max[w], wheel[w]);
      out.wheel_force_min[w] = std::min(out.wheel_force_min[w], wheel[w]);
    }
    if (s.on_step) s.on_step(t_new, y, d);
    if (observer && out.steps % s.every == 0) observer(t_new, y, d);
    t = t_new;  // the listing's XNEW = XTNEW
    t_new = t + s.step;
    if (s.stop && s.stop->load(std::memory_order_relaxed)) {
      out.status = RunStatus::interrupted;
      out.reason = "interrupted at t = " + std::to_string(t) + " s";
      break;
    }
  }
  out.t_end = t;
  out.y = y;
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace railcar
