#include "core/studies/periodic/shooting.hpp"

#include <algorithm>
#include <atomic>
#include <iterator>
#include <cmath>
#include <stdexcept>

namespace railcar::periodic {

namespace {
std::atomic<long> g_integrations{0};
std::atomic<long> g_monodromy_integrations{0};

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

std::vector<char> integrate_each(PeriodicSystem& sys, const std::vector<double>& ps, int periods,
                                 std::vector<std::vector<double>>& xs) {
  std::vector<char> ok;
  sys.advance_each(ps, periods, xs, ok);
  g_integrations += static_cast<long>(xs.size()) * periods;
  return ok;
}

long period_integrations() { return g_integrations.load(); }

long monodromy_integrations() { return g_monodromy_integrations.load(); }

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
  const long before = period_integrations();
  struct Count {  // counted whether the columns' integrations succeed or throw
    long before;
    ~Count() { g_monodromy_integrations += period_integrations() - before; }
  } count{before};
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

/// Newton's step in the scaled unknowns (u = x / s: the components' units do
/// not weigh the solve) from x, whose image is phi, with the monodromy `chord`:
/// (M - I) du = -(phi - x), each held memory's row du_k = 0.
Eigen::VectorXd newton_direction(const PeriodicSystem& sys, const Eigen::MatrixXd& chord, const std::vector<double>& x,
                                 const std::vector<double>& phi, const std::vector<double>& s) {
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd J = chord;
  Eigen::VectorXd F(n);
  for (int i = 0; i < n; ++i) {
    F(i) = (phi[i] - x[i]) / s[i];
    for (int j = 0; j < n; ++j) J(i, j) *= s[j] / s[i];
    J(i, i) -= 1.0;
  }
  const std::vector<int> held = held_memories(sys, x, phi);
  hold_rows(J, held);
  for (int k : held) F(k) = 0.0;
  return Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).solve(-F);
}

/// Broyden's update of the monodromy `chord`, in the scaled unknowns: the
/// secant pair (xa - x_old, pa - phi_old) of a step, a tried step that did not
/// help included (what it failed by is what the chord got wrong).
void broyden_update(Eigen::MatrixXd& chord, const std::vector<double>& x_old, const std::vector<double>& phi_old,
                    const std::vector<double>& xa, const std::vector<double>& pa, const std::vector<double>& s) {
  const int n = static_cast<int>(x_old.size());
  if (pa.size() != static_cast<size_t>(n)) return;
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

}  // namespace

std::vector<double> secant_guess(const std::vector<double>& x, double p_x, const std::vector<double>& x_before,
                                 double p_before, double p, const std::vector<int>& held) {
  std::vector<double> guess = x;
  if (!x_before.empty() && p_x != p_before) {
    const double a = (p - p_x) / (p_x - p_before);
    for (size_t i = 0; i < guess.size(); ++i) guess[i] += a * (x[i] - x_before[i]);
    for (int k : held) guess[k] = x[k];
  }
  return guess;
}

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
  ++orbit.settles;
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
    r_prev = r;
    const Eigen::VectorXd du = newton_direction(sys, chord, x, phi, s);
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
      broyden_update(chord, x_old, phi_old, improved ? x : xt, improved ? phi : pt, s);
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

std::vector<Orbit> shoot_block(PeriodicSystem& sys, const std::vector<double>& ps,
                               std::vector<std::vector<double>> x0s, const ShootingOptions& o,
                               const std::vector<char>& at_solution) {
  if (!o.broyden || o.method != ShootingMethod::newton)
    throw std::invalid_argument("shoot_block: Newton with the Broyden chord only");
  const int n = sys.dimension();
  const size_t W = ps.size();
  const std::vector<double> s = sys.scale();
  // Each point's state in shoot()'s loop, and what it is waiting for.
  struct Point {
    std::vector<double> x, phi, x_old, phi_old, xt, pt;
    double r = 0, r_prev = 0, lambda = 1;
    Eigen::MatrixXd chord;
    Eigen::VectorXd du;
    int stalls = 0, it = 0;
    bool finished = false, trying = false, improved = false;
  };
  std::vector<Orbit> orbits(W);
  std::vector<Point> pts(W);
  for (size_t i = 0; i < W; ++i) orbits[i].p = ps[i], pts[i].x = std::move(x0s[i]);
  // One integration of `periods` periods of the points `who` together: from
  // each one's state that `from` picks, into that `into` picks; false where it failed.
  auto batch = [&](const std::vector<size_t>& who, int periods, auto from, auto into) {
    std::vector<double> pb;
    std::vector<std::vector<double>> xb;
    for (size_t i : who) pb.push_back(ps[i]), xb.push_back(from(pts[i]));
    const std::vector<char> ok = integrate_each(sys, pb, periods, xb);
    std::vector<char> good(W, 0);
    for (size_t c = 0; c < who.size(); ++c) into(pts[who[c]]) = std::move(xb[c]), good[who[c]] = ok[c];
    return good;
  };
  auto unfinished = [&](auto&& pred) {
    std::vector<size_t> who;
    for (size_t i = 0; i < W; ++i)
      if (!pts[i].finished && pred(pts[i])) who.push_back(i);
    return who;
  };
  auto all = [](const Point&) { return true; };
  auto fail = [&](size_t i, const std::string& why) {
    orbits[i].reason = why;
    pts[i].finished = true;
  };
  // start_orbit: the settle, then the image of each start.
  if (o.settle_periods > 0) {
    const std::vector<size_t> who = unfinished(all);
    const std::vector<char> ok =
        batch(who, o.settle_periods * o.periods, [](Point& q) { return q.x; }, [](Point& q) -> auto& { return q.x; });
    for (size_t i : who)
      if (!ok[i]) fail(i, "the time integration before shooting failed");
  }
  // The image of each point's x into its phi, and r; the points whose integration failed are finished (`why`).
  auto images = [&](const std::vector<size_t>& who, const std::string& why) {
    const std::vector<char> ok = batch(who, o.periods, [](Point& q) { return q.x; }, [](Point& q) -> auto& { return q.phi; });
    for (size_t i : who) {
      if (!ok[i]) fail(i, why);
      else pts[i].r = scaled_distance(pts[i].phi, pts[i].x, s);
    }
  };
  images(unfinished(all), "the integration over one period failed");
  for (Point& q : pts) {
    if (o.initial_monodromy) q.chord = *o.initial_monodromy;
    q.r_prev = o.initial_monodromy ? 2 * q.r : 0;  // the given one is tried first
  }
  for (;;) {
    // Each point's step, as shoot()'s: converged or out of steps, a fresh
    // monodromy where the chord has stalled, Newton's direction.
    for (size_t i = 0; i < W; ++i) {
      Point& q = pts[i];
      if (q.finished) continue;
      if (iteration_ends(orbits[i], q.it, q.r, q.x, o, "Newton")) {
        q.finished = true;
        if (!(q.r < o.tolerance)) continue;
        Orbit& orbit = orbits[i];
        orbit.x = q.x;
        orbit.held = held_memories(sys, q.x, q.phi);
        orbit.converged = true;
        if (!at_solution[i]) {
          orbit.monodromy = q.chord;
          continue;
        }
        orbit.monodromy_at_x = true;
        sys.fix_discretisation(ps[i]);
        try {
          orbit.monodromy = monodromy(sys, ps[i], q.x, q.phi, o);
        } catch (const std::runtime_error& e) {
          orbit.converged = false;
          orbit.reason = e.what();
        }
        continue;
      }
      if (!(q.chord.size() && q.stalls < o.broyden_stalls)) {
        sys.fix_discretisation(ps[i]);
        try {
          q.chord = monodromy(sys, ps[i], q.x, q.phi, o);
        } catch (const std::runtime_error& e) {
          orbits[i].x = q.x;
          fail(i, e.what());
          continue;
        }
        ++orbits[i].jacobians;
        q.stalls = 0;
      }
      q.r_prev = q.r;
      q.du = newton_direction(sys, q.chord, q.x, q.phi, s);
      q.x_old = q.x, q.phi_old = q.phi;
      q.xt.assign(n, 0.0);
      q.lambda = 1.0, q.trying = true, q.improved = false;
    }
    if (unfinished(all).empty()) break;
    // The trial steps, all together: a full step (no line search with
    // Broyden), halved only where the integration failed, as in shoot().
    for (std::vector<size_t> who; !(who = unfinished([](const Point& q) { return q.trying; })).empty();) {
      for (size_t i : who) {
        Point& q = pts[i];
        for (int k = 0; k < n; ++k) q.xt[k] = q.x[k] + q.lambda * q.du(k) * s[k];
      }
      const std::vector<char> ok = batch(who, o.periods, [](Point& q) { return q.xt; }, [](Point& q) -> auto& { return q.pt; });
      for (size_t i : who) {
        Point& q = pts[i];
        if (!ok[i]) {
          q.lambda *= 0.5;
          q.trying = q.lambda >= 1.0 / 32;
          continue;
        }
        q.trying = false;
        const double rt = scaled_distance(q.pt, q.xt, s);
        if (rt < q.r) q.x = q.xt, q.phi = q.pt, q.r = rt, q.improved = true;
      }
    }
    // Where Newton's direction did not help: the dynamics bring the state
    // nearer the (stable) orbit (settle_between_steps), all such points together.
    const std::vector<size_t> stuck = unfinished([](const Point& q) { return !q.improved; });
    if (!stuck.empty()) {
      const std::vector<char> ok = batch(stuck, o.fallback_periods * o.periods, [](Point& q) { return q.phi; },
                                         [](Point& q) -> auto& { return q.x; });
      std::vector<size_t> settled;
      for (size_t i : stuck) ++orbits[i].settles;
      for (size_t i : stuck) {
        if (!ok[i]) fail(i, "the time integration between Newton steps failed");
        else settled.push_back(i);
      }
      images(settled, "the integration over one period failed");
    }
    for (size_t i : unfinished(all)) {
      Point& q = pts[i];
      q.stalls = q.r <= 0.5 * q.r_prev ? 0 : q.stalls + 1;
      broyden_update(q.chord, q.x_old, q.phi_old, q.improved ? q.x : q.xt, q.improved ? q.phi : q.pt, s);
      ++q.it;
    }
  }
  return orbits;
}

}  // namespace railcar::periodic
