#include "core/studies/periodic/continuation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railcar::periodic {

const char* to_string(Event e) {
  switch (e) {
    case Event::none: return "";
    case Event::fold: return "fold";
    case Event::period_doubling: return "period_doubling";
    case Event::torus: return "torus";
  }
  return "?";
}

namespace {

/// One point's scaled Jacobian A = [F_x F_p] (n x n+1) and its monodromy,
/// and the memories held there (shooting.hpp): A's rows as differentiated,
/// hold_rows applied where it is solved with.
struct Linearisation {
  Eigen::MatrixXd A, M;
  std::vector<int> held;
};

Eigen::MatrixXd holding(Eigen::MatrixXd A, const std::vector<int>& held) {
  hold_rows(A, held);
  return A;
}

Linearisation linearise(PeriodicSystem& sys, double p, const std::vector<double>& x, const std::vector<double>& phi,
                        const ContinuationOptions& o, double parameter_scale,
                        const Eigen::MatrixXd* known_monodromy = nullptr) {
  const int n = sys.dimension();
  const std::vector<double> s = sys.scale();
  Linearisation l;
  l.held = held_memories(sys, x, phi);
  // The monodromy's columns (unless known) and the parameter's, made together
  // (difference_columns: the car's lanes), in that order.
  std::vector<int> js;
  std::vector<double> hs;
  if (!known_monodromy)
    for (int j = 0; j < n; ++j) js.push_back(j), hs.push_back(o.shooting.fd_step * s[j]);
  js.push_back(n), hs.push_back(o.shooting.fd_step * o.parameter_scale);
  const std::vector<std::vector<double>> c = difference_columns(sys, p, x, phi, js, hs, o.shooting, [n](int j) {
    return j == n ? std::string("the finite-difference step of the parameter")
                  : "a finite-difference step of state " + std::to_string(j);
  });
  if (known_monodromy) l.M = *known_monodromy;
  else {
    l.M.resize(n, n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) l.M(i, j) = c[j][i];
  }
  l.A.resize(n, n + 1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) l.A(i, j) = l.M(i, j) * s[j] / s[i];
    l.A(i, i) -= 1.0;
  }
  for (int i = 0; i < n; ++i) l.A(i, n) = c.back()[i] * parameter_scale / s[i];
  return l;
}

/// The unit null vector of A nearest `previous` (the minimum-norm t with
/// A t = 0, previous . t = 1, normalised): where the null space has more than
/// one dimension (a neutral multiplier), the one that carries on the branch.
Eigen::VectorXd tangent(const Eigen::MatrixXd& A, const Eigen::VectorXd& previous) {
  const int n = static_cast<int>(A.rows());
  Eigen::MatrixXd B(n + 1, n + 1);
  B.topRows(n) = A;
  B.row(n) = previous.transpose();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 1);
  rhs(n) = 1.0;
  Eigen::VectorXd t = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(B).solve(rhs);
  return t / t.norm();
}

std::vector<double> unscale(const Eigen::VectorXd& u, const std::vector<double>& s) {
  std::vector<double> x(s.size());
  for (size_t i = 0; i < s.size(); ++i) x[i] = u(static_cast<int>(i)) * s[i];
  return x;
}

}  // namespace

Floquet judged_floquet(PeriodicSystem& sys, double p, int periods, const std::vector<double>& x, const Eigen::MatrixXd& M,
                       const std::vector<int>& held, const GrowthOptions& o) {
  Floquet f = floquet(M, held);
  check_by_perturbation(sys, p, periods, x, M, held, f, o);
  return f;
}

ContinuationResult continue_branch(PeriodicSystem& sys, const Orbit& start, const ContinuationOptions& o) {
  ContinuationResult out;
  const long before = period_integrations();
  const int n = sys.dimension();
  const std::vector<double> s = sys.scale();
  const double direction = o.p_last >= o.p_first ? 1.0 : -1.0;
  const double lo = std::min(o.p_first, o.p_last), hi = std::max(o.p_first, o.p_last);
  auto finish = [&](const std::string& why) {
    out.stop = why;
    out.integrations = period_integrations() - before;
    return out;
  };

  // The first point and its linearisation.
  std::vector<double> x = start.x, phi = start.x;
  double p = start.p;
  sys.fix_discretisation(p);
  if (!integrate_periods(sys, p, o.shooting.periods, phi)) return finish("the first point's integration failed");
  Linearisation lin;
  try {
    lin = linearise(sys, p, x, phi, o, o.parameter_scale, start.monodromy.size() ? &start.monodromy : nullptr);
  } catch (const std::runtime_error& e) {
    return finish(e.what());
  }
  Eigen::VectorXd t_prev = Eigen::VectorXd::Zero(n + 1);
  t_prev(n) = direction;
  Eigen::VectorXd t = tangent(holding(lin.A, lin.held), t_prev);
  // The parameter's weight in the arclength (ps): as given, or from the first
  // tangent's slope, balancing its parts (ContinuationOptions::scale_from_slope).
  double ps = o.parameter_scale;
  if (o.scale_from_slope && std::abs(t(n)) > 0) {
    const double ratio = t.head(n).norm() / std::abs(t(n));  // |dx/dp| * ps
    if (std::isfinite(ratio) && ratio > 0) {
      ps /= ratio;
      lin.A.col(n) /= ratio;
      t(n) *= ratio;
      t /= t.norm();
    }
  }
  BranchPoint first;
  try {
    first.floquet = judged_floquet(sys, p, o.shooting.periods, x, lin.M, lin.held, o.growth);
  } catch (const std::runtime_error& e) {
    return finish(e.what());
  }
  first.p = p, first.x = x, first.dp_ds = t(n);
  out.points.push_back(first);

  Eigen::VectorXd u(n + 1);
  for (int i = 0; i < n; ++i) u(i) = x[i] / s[i];
  u(n) = p / ps;
  double ds = o.step;
  bool last = false;
  while (static_cast<int>(out.points.size()) < o.max_points && !last) {
    // Predictor, its parameter step capped, and landing on p_last at the end.
    double h = ds;
    if (std::abs(t(n)) * h * ps > o.max_parameter_step)
      h = o.max_parameter_step / (std::abs(t(n)) * ps);
    const double p_pred = (u(n) + h * t(n)) * ps;
    bool lands_on_end = false;
    if (p_pred > hi || p_pred < lo) {
      const double end = p_pred > hi ? hi : lo;
      if (std::abs(end - u(n) * ps) < 1e-9 * ps) {
        out.reached_end = true;
        return finish("left the range at p = " + std::to_string(end));
      }
      h = (end / ps - u(n)) / t(n);
      lands_on_end = true;
    }
    const Eigen::VectorXd u_pred = u + h * t;
    // Corrector: chord iterations with the previous point's A, then Newton with a fresh one.
    Eigen::MatrixXd A = lin.A;
    Eigen::VectorXd z = u_pred, G(n);
    bool converged = false, failed = false;
    int iterations = 0;
    std::vector<double> xz, pz;
    Eigen::VectorXd step_prev;
    // The corrector's bordering row: the arclength constraint t . (z - z_pred)
    // = 0; with the secant predictor, the first step (no secant yet) is taken
    // at the predicted parameter instead (natural-parameter shooting), so that
    // the second point does not depend on the first point's Jacobian either.
    Eigen::VectorXd row = t;
    if (o.secant_tangent && out.points.size() == 1) row = Eigen::VectorXd::Unit(n + 1, n);
    for (; iterations <= o.max_corrector; ++iterations) {
      xz = unscale(z.head(n), s);
      pz = xz;
      const double pz_p = z(n) * ps;
      if (!integrate_periods(sys, pz_p, o.shooting.periods, pz)) {
        failed = true;
        break;
      }
      for (int i = 0; i < n; ++i) G(i) = (pz[i] - xz[i]) / s[i];
      if (G.lpNorm<Eigen::Infinity>() < o.shooting.tolerance) {
        converged = true;
        break;
      }
      if (iterations == o.max_corrector) break;
      if (iterations == o.chord_iterations) {
        // The chord has not converged: a Jacobian at the current point (Newton from here on).
        try {
          A = linearise(sys, z(n) * ps, xz, pz, o, ps).A;
        } catch (const std::runtime_error&) {
          failed = true;
          break;
        }
      }
      // The memories stuck over this iterate's period keep their values (shooting.hpp).
      const std::vector<int> held = held_memories(sys, xz, pz);
      Eigen::MatrixXd B(n + 1, n + 1);
      B.topRows(n) = holding(A, held);
      B.row(n) = row.transpose();
      Eigen::VectorXd rhs(n + 1);
      rhs.head(n) = -G;
      rhs(n) = -row.dot(z - u_pred);
      // Minimum-norm (complete orthogonal decomposition), for any singularity the held rows leave.
      step_prev = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(B).solve(rhs);
      if (!step_prev.allFinite()) {
        failed = true;
        break;
      }
      z += step_prev;
    }
    if (!converged || failed) {
      ds = 0.5 * h;
      if (ds < o.min_step) return finish("the corrector did not converge at the smallest step (near p = " +
                                         std::to_string(u(n) * ps) + ")");
      continue;
    }
    // Accept: linearise at the new point (Floquet multipliers, the next tangent).
    const std::vector<double> xn = xz, phin = pz;
    const double pn = z(n) * ps;
    try {
      lin = linearise(sys, pn, xn, phin, o, ps);
    } catch (const std::runtime_error& e) {
      return finish(e.what());
    }
    const Eigen::VectorXd t_null = tangent(holding(lin.A, lin.held), t);
    Eigen::VectorXd t_new = t_null;
    if (o.secant_tangent && (z - u).norm() > 0) {
      // The predictor's direction: the secant through this point and the last
      // (oriented along the branch by construction). The fold test below stays
      // on the null vector's dp/ds, which changes sign at the fold itself.
      t_new = (z - u) / (z - u).norm();
    }
    sys.fix_discretisation(pn);  // for the next step (the point and its Jacobian are the previous discretisation's)
    BranchPoint bp;
    try {
      bp.floquet = judged_floquet(sys, pn, o.shooting.periods, xn, lin.M, lin.held, o.growth);
    } catch (const std::runtime_error& e) {
      return finish(e.what());
    }
    bp.p = pn, bp.x = xn, bp.dp_ds = t_null(n), bp.corrector = iterations;
    const BranchPoint& prev = out.points.back();
    if ((prev.dp_ds > 0) != (bp.dp_ds > 0)) {
      bp.event = Event::fold;
      // p(sigma) with p' linear from dp_ds(prev) to dp_ds(this) over the step: its vertex.
      const double t1 = prev.dp_ds * ps, t2 = bp.dp_ds * ps;
      const double sigma = t1 * h / (t1 - t2);
      bp.event_p = prev.p + 0.5 * t1 * sigma;
    } else if (prev.floquet.stable != bp.floquet.stable && prev.floquet.sign_plus_one != bp.floquet.sign_plus_one) {
      bp.event = Event::period_doubling;
      bp.event_p = 0.5 * (prev.p + pn);
    } else if (prev.floquet.stable != bp.floquet.stable) {
      bp.event = Event::torus;
      bp.event_p = 0.5 * (prev.p + pn);
    }
    out.points.push_back(bp);
    u = z, t = t_new;
    if (iterations <= 3) ds = std::min(o.max_step, 1.5 * h);
    else if (iterations >= 6) ds = std::max(o.min_step, 0.6 * h);
    else ds = h;
    last = lands_on_end;
  }
  out.reached_end = last;
  return finish(last ? "reached p = " + std::to_string(out.points.back().p)
                     : "stopped after " + std::to_string(o.max_points) + " points");
}

}  // namespace railcar::periodic
