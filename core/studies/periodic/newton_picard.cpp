#include "core/studies/periodic/newton_picard.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/studies/periodic/shooting.hpp"

namespace railcar::periodic {

namespace {

/// Orthonormal columns spanning A's, by Householder QR; columns whose R
/// diagonal is below 1e-8 of the largest (dependent ones) are dropped.
Eigen::MatrixXd orthonormal(const Eigen::MatrixXd& A) {
  if (A.cols() == 0) return A;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(1e-8);
  const int r = static_cast<int>(qr.rank());
  return (qr.householderQ() * Eigen::MatrixXd::Identity(A.rows(), r)).eval();
}

void zero_rows(Eigen::MatrixXd& A, const std::vector<int>& held) {
  for (int k : held)
    if (k < A.rows()) A.row(k).setZero();
}

/// M V (scaled) by forward differences along V's columns: one period
/// integration each, made together (integrate_all: the car's lanes). Each
/// step puts its column's largest component at fd_step of its scale, as a
/// column of the full monodromy (shooting.hpp): a unit vector's components
/// are of order 1 / sqrt(n), and a step of fd_step along it would move each
/// component by less than the map's roughness on the car (1e-3 of the scales).
Eigen::MatrixXd products(PeriodicSystem& sys, double p, const std::vector<double>& x, const std::vector<double>& phi_x,
                         const Eigen::MatrixXd& V, const std::vector<double>& s, const ShootingOptions& o) {
  const int n = static_cast<int>(x.size()), m = static_cast<int>(V.cols());
  std::vector<std::vector<double>> xs(m, x);
  std::vector<double> steps(m);
  for (int j = 0; j < m; ++j) {
    steps[j] = o.fd_step / std::max(V.col(j).lpNorm<Eigen::Infinity>(), 1e-300);
    for (int i = 0; i < n; ++i) xs[j][i] += steps[j] * V(i, j) * s[i];
  }
  const std::vector<char> ok = integrate_all(sys, std::vector<double>(m, p), o.periods, xs);
  Eigen::MatrixXd W(n, m);
  for (int j = 0; j < m; ++j) {
    if (!ok[j]) throw std::runtime_error("the integration failed on a directional derivative of the dominant subspace");
    for (int i = 0; i < n; ++i) W(i, j) = (xs[j][i] - phi_x[i]) / (steps[j] * s[i]);
  }
  return W;
}

/// A real basis (orthonormal, in the columns' space of `vectors`) of the
/// eigenvectors of `ev` with the `count` largest moduli (a complex pair's two
/// parts together), and how many of them are above the threshold.
Eigen::MatrixXd leading_real_basis(const Eigen::VectorXcd& ev, const Eigen::MatrixXcd& vectors, double threshold,
                                   int guard, int* dominant) {
  std::vector<int> order(ev.size());
  for (int i = 0; i < ev.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(ev(a)) > std::abs(ev(b)); });
  int above = 0;
  for (int i : order)
    if (std::abs(ev(i)) > threshold) ++above;
  if (dominant) *dominant = above;
  const int want = std::min<int>(static_cast<int>(ev.size()), above + guard);
  Eigen::MatrixXd B(vectors.rows(), 2 * want);
  int cols = 0;
  for (int k = 0; k < want; ++k) {
    const int i = order[k];
    B.col(cols++) = vectors.col(i).real();
    if (std::abs(ev(i).imag()) > 0) B.col(cols++) = vectors.col(i).imag();  // the pair's other member adds nothing new
  }
  return orthonormal(B.leftCols(cols));
}

}  // namespace

DominantSubspace subspace_from_monodromy(const Eigen::MatrixXd& M, const std::vector<double>& s,
                                         const std::vector<int>& held, double threshold, int guard) {
  const int n = static_cast<int>(M.rows());
  Eigen::MatrixXd Ms(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) Ms(i, j) = M(i, j) * s[j] / s[i];
  // The restricted map: the held rows and columns out (their multipliers are exactly 1, floquet.hpp).
  zero_rows(Ms, held);
  for (int k : held) Ms.col(k).setZero();
  Eigen::EigenSolver<Eigen::MatrixXd> es(Ms, true);
  DominantSubspace sub;
  sub.V = leading_real_basis(es.eigenvalues(), es.eigenvectors(), threshold, guard, nullptr);
  zero_rows(sub.V, held);
  sub.V = orthonormal(sub.V);
  sub.W = Ms * sub.V;
  return sub;
}

std::vector<std::complex<double>> ritz_values(const DominantSubspace& sub) {
  if (sub.V.cols() == 0) return {};
  const Eigen::MatrixXd S = sub.V.transpose() * sub.W;
  Eigen::EigenSolver<Eigen::MatrixXd> es(S, false);
  std::vector<std::complex<double>> mu(es.eigenvalues().data(), es.eigenvalues().data() + S.rows());
  std::sort(mu.begin(), mu.end(), [](const auto& a, const auto& b) { return std::abs(a) > std::abs(b); });
  return mu;
}

void refresh_subspace(PeriodicSystem& sys, double p, const std::vector<double>& x, const std::vector<double>& phi_x,
                      const std::vector<int>& held, const ShootingOptions& o, DominantSubspace& sub, int max_sweeps) {
  const int n = sys.dimension();
  const std::vector<double> s = sys.scale();
  if (sub.V.rows() != n || sub.V.cols() == 0) {
    // No basis to iterate: the guard's worth of coordinate directions of the largest residual components.
    sub.V = Eigen::MatrixXd::Identity(n, std::min(n, 2 * o.picard_guard + 2));
  }
  zero_rows(sub.V, held);
  sub.V = orthonormal(sub.V);
  std::vector<std::complex<double>> previous;
  for (int sweep = 0;; ++sweep) {
    const int m = sub.dimension();
    sub.W = products(sys, p, x, phi_x, sub.V, s, o);
    sub.products += m;
    zero_rows(sub.W, held);
    const Eigen::MatrixXd S = sub.V.transpose() * sub.W;
    Eigen::EigenSolver<Eigen::MatrixXd> es(S, true);
    int dominant = 0;
    // The Ritz vectors of the dominant values and the guard, in the coordinates of V.
    const Eigen::MatrixXd Y = leading_real_basis(es.eigenvalues(), es.eigenvectors(), o.picard_threshold,
                                                 o.picard_guard, &dominant);
    std::vector<std::complex<double>> mu = ritz_values(sub);
    mu.resize(std::min<size_t>(mu.size(), static_cast<size_t>(dominant)));
    bool settled = previous.size() == mu.size();
    for (size_t i = 0; settled && i < mu.size(); ++i)
      if (std::abs(std::abs(mu[i]) - std::abs(previous[i])) > o.picard_ritz_tolerance) settled = false;
    const Eigen::MatrixXd E = sub.W - sub.V * S;  // span V's invariance residual: what it misses of its image
    if (E.colwise().norm().maxCoeff() < o.picard_ritz_tolerance) settled = true;
    // Enough room: every Ritz value above the threshold and the guard below it.
    const bool room = m >= std::min(n - static_cast<int>(held.size()), dominant + o.picard_guard);
    if ((settled && room) || sweep + 1 >= max_sweeps) {
      // Keep the dominant Ritz directions and the guard (W follows V linearly: W Y).
      if (room && Y.cols() < m) {
        sub.V = sub.V * Y;
        sub.W = sub.W * Y;
      }
      return;
    }
    previous = mu;
    // One subspace-iteration step: span M V, grown by what (I - V V^T) W adds beyond V where the basis is short.
    Eigen::MatrixXd next;
    if (room) {
      next = sub.W * Y;
    } else {
      Eigen::MatrixXd A(n, m + std::min(m, o.picard_guard + 2));
      A.leftCols(m) = sub.W;
      // The largest missed directions.
      std::vector<int> order(m);
      for (int j = 0; j < m; ++j) order[j] = j;
      std::sort(order.begin(), order.end(), [&](int a, int b) { return E.col(a).norm() > E.col(b).norm(); });
      for (int k = 0; k < A.cols() - m; ++k) A.col(m + k) = E.col(order[k]);
      next = A;
    }
    zero_rows(next, held);
    sub.V = orthonormal(next);
  }
}

Eigen::MatrixXd dominant_monodromy(const DominantSubspace& sub, const std::vector<double>& s) {
  const int n = static_cast<int>(sub.V.rows());
  Eigen::MatrixXd M = sub.V * (sub.V.transpose() * sub.W) * sub.V.transpose();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) *= s[i] / s[j];
  return M;
}

Floquet judged_dominant(PeriodicSystem& sys, double p, int periods, const std::vector<double>& x,
                        const DominantSubspace& sub, const std::vector<int>& held, const GrowthOptions& o) {
  Floquet f = floquet_dominant(ritz_values(sub), static_cast<int>(held.size()));
  check_by_perturbation(sys, p, periods, x, dominant_monodromy(sub, sys.scale()), held, f, o);
  return f;
}

Orbit shoot_newton_picard(PeriodicSystem& sys, double p, std::vector<double> x, const ShootingOptions& o) {
  Orbit orbit;
  orbit.p = p;
  const int n = sys.dimension();
  const std::vector<double> s = sys.scale();
  sys.fix_discretisation(p);
  std::vector<double> phi;
  double r = 0;
  if (!start_orbit(sys, p, x, phi, r, o, orbit)) return orbit;
  DominantSubspace& sub = orbit.subspace;
  try {
    if (o.initial_subspace && o.initial_subspace->V.rows() == n) {
      sub = *o.initial_subspace;
      sub.products = 0;
    } else {
      const std::vector<int> held = held_memories(sys, x, phi);
      if (o.initial_monodromy) {
        sub = subspace_from_monodromy(*o.initial_monodromy, s, held, o.picard_threshold, o.picard_guard);
      } else {
        sub = subspace_from_monodromy(monodromy(sys, p, x, phi, o), s, held, o.picard_threshold, o.picard_guard);
        sub.products = n;
      }
    }
  } catch (const std::runtime_error& e) {
    orbit.reason = e.what();
    return orbit;
  }
  int slow = 0;  // steps in a row contracting by less than picard_contraction
  bool refreshed_here = false;  // the basis was made at the current iterate
  for (int it = 0;; ++it) {
    if (iteration_ends(orbit, it, r, x, o, "Newton-Picard")) {
      if (r < o.tolerance) break;
      return orbit;
    }
    const std::vector<int> held = held_memories(sys, x, phi);
    if (slow >= 2 && !refreshed_here) {
      try {
        refresh_subspace(sys, p, x, phi, held, o, sub, 2);
      } catch (const std::runtime_error& e) {
        orbit.reason = e.what();
        orbit.x = x;
        return orbit;
      }
      ++orbit.jacobians;
      slow = 0;
      refreshed_here = true;
    }
    // The step: Picard on the complement, Newton on span V.
    Eigen::VectorXd F(n);
    for (int i = 0; i < n; ++i) F(i) = (phi[i] - x[i]) / s[i];
    for (int k : held) F(k) = 0.0;
    Eigen::VectorXd du = F;
    const int m = sub.dimension();
    if (m > 0) {
      const Eigen::VectorXd a = sub.V.transpose() * F;
      Eigen::MatrixXd S = sub.V.transpose() * sub.W;
      S -= Eigen::MatrixXd::Identity(m, m);
      const Eigen::VectorXd dxi = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(S).solve(-a);
      du = F - sub.V * a + sub.V * dxi;
    }
    for (int k : held) du(k) = 0.0;
    std::vector<double> xt(n), pt;
    for (int i = 0; i < n; ++i) xt[i] = x[i] + du(i) * s[i];
    pt = xt;
    const bool ok = integrate_periods(sys, p, o.periods, pt);
    const double rt = ok ? scaled_distance(pt, xt, s) : INFINITY;
    if (rt < r) {
      slow = rt > o.picard_contraction * r ? slow + 1 : 0;
      x = xt, phi = pt, r = rt;
      refreshed_here = false;
      continue;
    }
    // No better: let the dynamics bring the state nearer the (stable) orbit, and refresh the basis there.
    if (!settle_between_steps(sys, p, x, phi, r, o, orbit, "Newton-Picard")) return orbit;
    slow = 2;
    refreshed_here = false;
  }
  orbit.x = x;
  orbit.held = held_memories(sys, x, phi);
  orbit.converged = true;
  if (o.monodromy_at_solution) {
    try {
      refresh_subspace(sys, p, x, phi, orbit.held, o, sub, o.picard_sweeps);
    } catch (const std::runtime_error& e) {
      orbit.converged = false;
      orbit.reason = e.what();
      return orbit;
    }
    orbit.monodromy_at_x = true;
  }
  orbit.monodromy = dominant_monodromy(sub, s);
  return orbit;
}

}  // namespace railcar::periodic
