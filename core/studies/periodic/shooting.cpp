#include "core/studies/periodic/shooting.hpp"

#include <algorithm>
#include <atomic>
#include <iterator>
#include <cmath>
#include <stdexcept>

namespace railcar::periodic {

namespace {
std::atomic<long> g_integrations{0};

}  // namespace

bool integrate_periods(PeriodicSystem& sys, double p, int periods, std::vector<double>& x) {
  g_integrations += periods;
  return sys.advance(p, periods, x);
}

std::vector<char> integrate_all(PeriodicSystem& sys, const std::vector<double>& ps, int periods,
                                std::vector<std::vector<double>>& xs) {
  std::vector<char> ok;
  sys.advance_all(ps, periods, xs, ok);
  // As integrate_periods in turn: up to and including the first that failed.
  size_t made = 0;
  while (made < xs.size() && ok[made]) ++made;
  g_integrations += static_cast<long>(std::min(made + 1, xs.size())) * periods;
  return ok;
}

long period_integrations() { return g_integrations.load(); }

double scaled_distance(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& s) {
  double r = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double e = std::abs(a[i] - b[i]) / s[i];
    if (!(e <= r)) r = e;  // NaN propagates
  }
  return r;
}

std::vector<int> held_memories(const PeriodicSystem& sys, const std::vector<double>& x, const std::vector<double>& phi_x) {
  std::vector<int> held;
  for (int k : sys.memory_components())
    if (phi_x[k] == x[k]) held.push_back(k);
  return held;
}

void hold_rows(Eigen::MatrixXd& J, const std::vector<int>& held) {
  for (int k : held) {
    J.row(k).setZero();
    J(k, k) = 1.0;
  }
}

std::vector<std::vector<double>> difference_columns(PeriodicSystem& sys, double p, const std::vector<double>& x,
                                                    const std::vector<double>& phi_x, const std::vector<int>& js,
                                                    const std::vector<double>& hs, const ShootingOptions& o,
                                                    const std::function<std::string(int)>& what) {
  const int n = sys.dimension();
  const int sides = o.central_differences ? 2 : 1;
  // The points stepped by +h (and -h) along each j: state component j, or the
  // parameter (j == n); in the order one column after the other steps them.
  std::vector<std::vector<double>> xs;
  std::vector<double> ps;
  for (size_t c = 0; c < js.size(); ++c)
    for (int side = 0; side < sides; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      xs.push_back(x);
      ps.push_back(p);
      if (js[c] == n) ps.back() = p + sign * hs[c];
      else xs.back()[js[c]] += sign * hs[c];
    }
  const std::vector<char> ok = integrate_all(sys, ps, o.periods, xs);
  std::vector<std::vector<double>> columns(js.size());
  for (size_t c = 0; c < js.size(); ++c) {
    for (int side = 0; side < sides; ++side)
      if (!ok[c * sides + side]) throw std::runtime_error("the integration failed on " + what(js[c]));
    const std::vector<double>& xp = xs[c * sides];
    const std::vector<double>& base = o.central_differences ? xs[c * sides + 1] : phi_x;
    const double width = o.central_differences ? 2 * hs[c] : hs[c];
    std::vector<double>& column = columns[c];
    column.resize(n);
    for (int i = 0; i < n; ++i) column[i] = (xp[i] - base[i]) / width;
  }
  return columns;
}

std::vector<double> difference_column(PeriodicSystem& sys, double p, const std::vector<double>& x,
                                      const std::vector<double>& phi_x, int j, double h, const ShootingOptions& o,
                                      const std::string& what) {
  return difference_columns(sys, p, x, phi_x, {j}, {h}, o, [&](int) { return what; })[0];
}

Eigen::MatrixXd monodromy(PeriodicSystem& sys, double p, const std::vector<double>& x,
                          const std::vector<double>& phi_x, const ShootingOptions& o) {
  const int n = sys.dimension();
  const std::vector<double> s = sys.scale();
  std::vector<int> js(n);
  std::vector<double> hs(n);
  for (int j = 0; j < n; ++j) js[j] = j, hs[j] = o.fd_step * s[j];
  const std::vector<std::vector<double>> c = difference_columns(
      sys, p, x, phi_x, js, hs, o, [](int j) { return "a finite-difference step of state " + std::to_string(j); });
  Eigen::MatrixXd M(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M(i, j) = c[j][i];
  return M;
}

bool shooting_method_named(const std::string& name, ShootingMethod& method) {
  for (int i = 0; i < static_cast<int>(std::size(kShootingMethodNames)); ++i)
    if (name == kShootingMethodNames[i]) {
      method = static_cast<ShootingMethod>(i);
      return true;
    }
  return false;
}

namespace {

/// phi = the image of x over one period, r their scaled distance; false (and why) if the integration failed.
bool image_of(PeriodicSystem& sys, double p, const std::vector<double>& x, std::vector<double>& phi, double& r,
              const ShootingOptions& o, Orbit& orbit) {
  phi = x;
  if (!integrate_periods(sys, p, o.periods, phi)) {
    orbit.reason = "the integration over one period failed";
    return false;
  }
  r = scaled_distance(phi, x, sys.scale());
  return true;
}

}  // namespace

bool start_orbit(PeriodicSystem& sys, double p, std::vector<double>& x, std::vector<double>& phi, double& r,
                 const ShootingOptions& o, Orbit& orbit) {
  if (o.settle_periods > 0 && !integrate_periods(sys, p, o.settle_periods * o.periods, x)) {
    orbit.reason = "the time integration before shooting failed";
    return false;
  }
  return image_of(sys, p, x, phi, r, o, orbit);
}

bool settle_between_steps(PeriodicSystem& sys, double p, std::vector<double>& x, std::vector<double>& phi, double& r,
                          const ShootingOptions& o, Orbit& orbit, const std::string& method) {
  x = phi;
  if (!integrate_periods(sys, p, o.fallback_periods * o.periods, x)) {
    orbit.reason = "the time integration between " + method + " steps failed";
    return false;
  }
  return image_of(sys, p, x, phi, r, o, orbit);
}

bool iteration_ends(Orbit& orbit, int it, double r, const std::vector<double>& x, const ShootingOptions& o,
                    const std::string& method) {
  orbit.iterations = it;
  orbit.residual = r;
  if (r < o.tolerance) return true;
  if (it == o.max_iterations) {
    orbit.reason = "no convergence in " + std::to_string(o.max_iterations) + " " + method + " steps (residual " +
                   std::to_string(r) + ")";
    orbit.x = x;
    return true;
  }
  return false;
}

Orbit shoot(PeriodicSystem& sys, double p, std::vector<double> x, const ShootingOptions& o) {
  if (o.method == ShootingMethod::newton_picard) return shoot_newton_picard(sys, p, std::move(x), o);
  Orbit orbit;
  orbit.p = p;
  const int n = sys.dimension();
  const std::vector<double> s = sys.scale();
  sys.fix_discretisation(p);
  std::vector<double> phi;
  double r = 0;
  if (!start_orbit(sys, p, x, phi, r, o, orbit)) return orbit;
  Eigen::MatrixXd chord = o.initial_monodromy ? *o.initial_monodromy : Eigen::MatrixXd();
  double r_prev = o.initial_monodromy ? 2 * r : 0;  // the given one is tried first
  int stalls = 0;  // Broyden: steps in a row that did not reduce the residual enough
  for (int it = 0;; ++it) {
    if (iteration_ends(orbit, it, r, x, o, "Newton")) {
      if (r < o.tolerance) break;
      return orbit;
    }
    const bool keep = o.broyden ? chord.size() && stalls < o.broyden_stalls : chord.size() && r <= 0.5 * r_prev;
    if (!keep) {
      try {
        chord = monodromy(sys, p, x, phi, o);
      } catch (const std::runtime_error& e) {
        orbit.reason = e.what();
        orbit.x = x;
        return orbit;
      }
      ++orbit.jacobians;
      stalls = 0;
    }
    Eigen::MatrixXd J = chord;
    r_prev = r;
    // Scaled unknowns (u = x / s): the components' units do not weigh the solve.
    Eigen::VectorXd F(n);
    for (int i = 0; i < n; ++i) {
      F(i) = (phi[i] - x[i]) / s[i];
      for (int j = 0; j < n; ++j) J(i, j) *= s[j] / s[i];
      J(i, i) -= 1.0;
    }
    const std::vector<int> held = held_memories(sys, x, phi);
    hold_rows(J, held);
    for (int k : held) F(k) = 0.0;
    const Eigen::VectorXd du = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).solve(-F);
    bool improved = false;
    const std::vector<double> x_old = x, phi_old = phi;
    std::vector<double> xt(n), pt;
    for (double lambda = 1.0; lambda >= 1.0 / 32; lambda *= 0.5) {
      for (int i = 0; i < n; ++i) xt[i] = x[i] + lambda * du(i) * s[i];
      pt = xt;
      if (!integrate_periods(sys, p, o.periods, pt)) continue;
      const double rt = scaled_distance(pt, xt, s);
      if (rt < r) {
        x = xt, phi = pt, r = rt, improved = true;
        break;
      }
      if (o.broyden) break;  // no line search: the secant pair updates the chord instead
    }
    if (!improved) {
      // Newton's direction does not help from here: let the dynamics bring the
      // state nearer the (stable) orbit, then try again.
      if (!settle_between_steps(sys, p, x, phi, r, o, orbit, "Newton")) return orbit;
    }
    if (o.broyden) {
      stalls = r <= 0.5 * r_prev ? 0 : stalls + 1;
      // Broyden's update of the monodromy, in the scaled unknowns: the secant
      // pair (x - x_old, phi - phi_old) of this step, a tried step that did
      // not help included (what it failed by is what the chord got wrong).
      const std::vector<double>& xa = improved ? x : xt;
      const std::vector<double>& pa = improved ? phi : pt;
      if (pa.size() == static_cast<size_t>(n)) {
        Eigen::VectorXd dx(n), dphi(n);
        for (int i = 0; i < n; ++i) dx(i) = (xa[i] - x_old[i]) / s[i], dphi(i) = (pa[i] - phi_old[i]) / s[i];
        const double dd = dx.squaredNorm();
        if (dd > 0 && dphi.allFinite()) {
          Eigen::MatrixXd Ms = chord;
          for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) Ms(i, j) *= s[j] / s[i];
          Ms += (dphi - Ms * dx) * dx.transpose() / dd;
          for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) chord(i, j) = Ms(i, j) * s[i] / s[j];
        }
      }
    }
  }
  orbit.x = x;
  orbit.held = held_memories(sys, x, phi);
  orbit.converged = true;
  if (!o.monodromy_at_solution) {
    orbit.monodromy = chord;
    return orbit;
  }
  orbit.monodromy_at_x = true;
  try {
    orbit.monodromy = monodromy(sys, p, x, phi, o);
  } catch (const std::runtime_error& e) {
    orbit.converged = false;
    orbit.reason = e.what();
  }
  return orbit;
}

}  // namespace railcar::periodic
