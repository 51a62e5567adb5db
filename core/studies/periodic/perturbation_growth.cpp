#include "core/studies/periodic/perturbation_growth.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/studies/periodic/shooting.hpp"

namespace railcar::periodic {

namespace {
/// The second perturbation's size against the first's (the linearity test).
constexpr double kLinearityRatio = 1e-3;
/// Where the response is not linear in the perturbation's size: growing
/// means ten times its first half's largest distance in the second half.
constexpr double kClearGrowth = 10.0;
}  // namespace

void check_by_perturbation(PeriodicSystem& sys, double p, int k, const std::vector<double>& x, const Eigen::MatrixXd& M,
                           const std::vector<int>& held, Floquet& f, const GrowthOptions& o) {
  if (f.stable || M.size() == 0) return;
  const int n = static_cast<int>(M.rows());
  const std::vector<double> s = sys.scale();
  std::vector<int> kept;
  for (int i = 0; i < n; ++i)
    if (std::find(held.begin(), held.end(), i) == held.end()) kept.push_back(i);
  const int m = static_cast<int>(kept.size());
  Eigen::MatrixXd R(m, m);  // the restricted monodromy in scaled coordinates (u = x / s)
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) R(i, j) = M(kept[i], kept[j]) * s[kept[j]] / s[kept[i]];
  Eigen::EigenSolver<Eigen::MatrixXd> es(R, true);
  std::vector<int> order(m);
  for (int i = 0; i < m; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(es.eigenvalues()(a)) > std::abs(es.eigenvalues()(b)); });
  std::vector<Eigen::VectorXd> directions;
  for (int i : order) {
    if (std::abs(es.eigenvalues()(i)) <= 1.0 + kUnitCircleMargin) break;
    if (static_cast<int>(directions.size()) >= o.max_directions) break;
    if (es.eigenvalues()(i).imag() < 0) continue;  // its pair's parts are taken once
    directions.push_back(es.eigenvectors().col(i).real());
    if (es.eigenvalues()(i).imag() > 0) directions.push_back(es.eigenvectors().col(i).imag());
  }
  // The unperturbed orbit, followed alongside: the perturbation is measured
  // against it, not against x (which is periodic only to the shooting's
  // tolerance). Each direction d gets a perturbation of size a and one of
  // size a * kLinearityRatio: the largest distance to the orbit over the
  // first half of the periods (the perturbation's own size included) and over
  // the second. The orbit and the perturbed runs are integrated together, a
  // period at a time (integrate_all: the car's lanes), the orbit first.
  struct Follow {
    int direction;
    double first, second;
    std::vector<double> y;
  };
  std::vector<Follow> runs;
  std::vector<int> used;  // the directions followed
  for (int c = 0; c < static_cast<int>(directions.size()); ++c) {
    const Eigen::VectorXd& d = directions[c];
    const double size = d.lpNorm<Eigen::Infinity>();
    if (!(size > 0)) continue;
    used.push_back(c);
    for (const double a : {o.amplitude, o.amplitude * kLinearityRatio}) {
      std::vector<double> y = x;
      for (int i = 0; i < m; ++i) y[kept[i]] += a * d(i) / size * s[kept[i]];
      runs.push_back({c, a, 0.0, std::move(y)});
    }
  }
  std::vector<double> reference = x;
  std::vector<char> live(runs.size(), 1);
  const int half = o.periods / 2;
  for (int j = 1; j <= o.periods; ++j) {
    std::vector<std::vector<double>> xs{reference};
    std::vector<size_t> lane;  // xs[1 + i] is runs[lane[i]]
    for (size_t r = 0; r < runs.size(); ++r)
      if (live[r]) xs.push_back(runs[r].y), lane.push_back(r);
    const std::vector<char> ok = integrate_all(sys, std::vector<double>(xs.size(), p), k, xs);
    if (!ok[0]) throw std::runtime_error("the integration of the orbit failed");
    if (std::find(ok.begin(), ok.end(), 0) != ok.end()) {
      // A perturbed run failed: as one after the other, the orbit's own failure
      // later on is the one reported (it is integrated first, and whole).
      reference = xs[0];
      for (int i = j + 1; i <= o.periods; ++i)
        if (!integrate_periods(sys, p, k, reference)) throw std::runtime_error("the integration of the orbit failed");
      throw std::runtime_error("the integration of a perturbed orbit failed");
    }
    reference = std::move(xs[0]);
    for (size_t i = 0; i < lane.size(); ++i) {
      Follow& r = runs[lane[i]];
      r.y = std::move(xs[1 + i]);
      const double e = scaled_distance(r.y, reference, s);
      if (!std::isfinite(e)) {
        r.second = 1e300;
        live[lane[i]] = 0;
        continue;
      }
      double& part = j <= half ? r.first : r.second;
      part = std::max(part, e);
    }
  }
  double worst = 0;
  bool growing = false;
  for (size_t u = 0; u < used.size(); ++u) {
    const Follow& big = runs[2 * u];
    const Follow& small = runs[2 * u + 1];
    const double first = big.first, second = big.second, second_small = small.second;
    const double g = std::pow(second / first, 1.0 / (o.periods - half));
    worst = std::max(worst, g);
    // Linear at this size: the small perturbation's second half in proportion (within a factor of 2).
    const double ratio = second_small > 0 ? second / second_small * kLinearityRatio : 0.0;
    const bool linear = ratio > 0.5 && ratio < 2.0;
    if (linear ? g > 1.0 + o.margin : second > kClearGrowth * first) growing = true;
  }
  f.growth = worst;
  f.stable = !growing;
}

}  // namespace railcar::periodic
