// Diagnostic of the periodic responses' stability on a car (docs/periodic.md,
// "Stability near stick-slip"): at one speed, the orbit by shooting, then its
// largest judged Floquet multiplier from forward and central differences at
// several steps, and the growth per period of finite perturbations of the
// orbit (along the differences' most unstable direction and at random),
// integrated period by period with the model's own integrator.
//   railcar_periodic_stability_probe CAR.toml SPEED [AMPLITUDE [KEY=VALUE ...]]
// With RAILCAR_PROBE_GROWTH_ONLY set, only the perturbations, each against the
// unperturbed orbit followed alongside (as check_by_perturbation measures).
// With RAILCAR_PROBE_RESIDUAL=N, no shooting: after N periods of time
// integration from rest, the residual |phi(x) - x| / scale of each of the
// next 8 periods, its largest components and their kind (DOF, rate, slider
// memory, lagged acceleration, plugin memory): why a first shooting fails.
// With RAILCAR_PROBE_PERIODS=K, the orbit of K input periods by shooting after
// RAILCAR_PROBE_SETTLE (200) periods from rest, measured over its K periods,
// then followed in time from it: the Poincare section's classification
// (poincare_section.hpp) at once and after 200 more periods, whether the time
// domain stays on the orbit the shooting found (docs/periodic.md).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "core/case/case_options.hpp"
#include "core/case/case_run.hpp"
#include "core/studies/periodic/car_period_map.hpp"
#include "core/studies/periodic/floquet.hpp"
#include "core/studies/periodic/poincare_section.hpp"
#include "core/studies/periodic/shooting.hpp"

using namespace railcar;
using namespace railcar::periodic;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s CAR.toml SPEED [AMPLITUDE] [KEY=VALUE ...]\n", argv[0]);
    return 2;
  }
  CaseOptions c;
  c.file = argv[1];
  const double v = std::stod(argv[2]);
  const std::string amp = argc > 3 ? argv[3] : "0.0127";
  c.load.track = "harmonic";
  c.load.track_params = {"input=twist_roll", "amplitude=" + amp};
  for (int i = 4; i < argc; ++i) c.load.sets.push_back(argv[i]);
  LoadedCase lc = load_case(c);
  const Model& m = *lc.model;
  CarPeriodMap map(lc.spec, m, case_metrics_options(lc.spec, m, AarCase::none, 0.0));
  if (const char* settle = std::getenv("RAILCAR_PROBE_RESIDUAL")) {
    const int ni = m.ni, ns = static_cast<int>(map.memory_components().size()), nl = static_cast<int>(m.kernel.lag_cols.size());
    auto kind = [&](int i) {
      return i < ni ? "dof" : i < 2 * ni ? "rate" : i < 2 * ni + ns ? "slider memory" : i < 2 * ni + ns + nl ? "lagged acc" : "plugin";
    };
    const std::vector<double> sc = map.scale();
    std::vector<double> x = map.rest_state();
    integrate_periods(map, v, std::atoi(settle), x);
    for (int p = 0; p < 8; ++p) {
      std::vector<double> y = x;
      integrate_periods(map, v, 1, y);
      std::vector<std::pair<double, int>> r;
      for (int i = 0; i < map.dimension(); ++i) r.push_back({std::abs(y[i] - x[i]) / sc[i], i});
      std::sort(r.rbegin(), r.rend());
      std::printf("period %d after %s: residual %.4g;", p + 1, settle, r[0].first);
      for (int k = 0; k < 5; ++k) std::printf(" %d (%s) %.3g", r[k].second, kind(r[k].second), r[k].first);
      double dof = 0;  // positions only: whether the motion repeats where the rates do not
      for (int i = 0; i < ni; ++i) dof = std::max(dof, std::abs(y[i] - x[i]) / sc[i]);
      std::printf("; positions %.3g\n", dof);
      x = y;
    }
    return 0;
  }
  if (const char* kp = std::getenv("RAILCAR_PROBE_PERIODS")) {
    ShootingOptions ko;
    ko.tolerance = 2e-3, ko.fd_step = 1e-2, ko.periods = std::atoi(kp);
    const char* st = std::getenv("RAILCAR_PROBE_SETTLE");
    ko.settle_periods = st ? std::atoi(st) : 200;
    const Orbit o = shoot(map, v, map.rest_state(), ko);
    std::printf("speed %g, %d periods: converged %d residual %.3g held %zu iterations %d %s\n", v, ko.periods,
                o.converged, o.residual, o.held.size(), o.iterations, o.reason.c_str());
    if (!o.converged) return 1;
    const Floquet f = floquet(o.monodromy, o.held);
    const PeriodMeasures pm = map.measure(v, o.x, ko.periods);
    std::printf("max |mu| (differences) %.4f; over its %d periods roll p-p %.4f deg, wheel min/st %.4f, sb contact %.3f\n",
                f.max_modulus, ko.periods, pm.roll_p2p_deg, pm.wheel_load_ratio_min, pm.sidebearer_contact_fraction);
    for (int settle : {0, 200}) {
      SectionOptions sec;
      sec.settle_periods = settle;
      const MotionClass c = classify_motion(map, v, o.x, sec);
      std::printf("from the orbit, %d periods, then the section: %s\n", settle, describe(c).c_str());
    }
    return 0;
  }
  ShootingOptions so;
  so.tolerance = 2e-3, so.fd_step = 1e-2, so.settle_periods = 60;
  Orbit o = shoot(map, v, map.rest_state(), so);
  std::printf("speed %g: converged %d residual %.3g held %zu, n %d\n", v, o.converged, o.residual, o.held.size(),
              map.dimension());
  if (!o.converged) return 1;
  const std::vector<double> s = map.scale();
  const int n = map.dimension();
  std::vector<double> phi = o.x;
  integrate_periods(map, v, 1, phi);
  // Multipliers against the difference step.
  Eigen::VectorXd worst;
  const bool growth_only = std::getenv("RAILCAR_PROBE_GROWTH_ONLY") != nullptr;
  if (growth_only) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(o.monodromy);
    int k = 0;
    for (int i = 1; i < n; ++i)
      if (std::abs(es.eigenvalues()(i)) > std::abs(es.eigenvalues()(k))) k = i;
    worst = es.eigenvectors().col(k).real();
    std::vector<double> ref = o.x, y = o.x;
    Eigen::VectorXd w(n);
    for (int i = 0; i < n; ++i) w(i) = worst(i) / s[i];
    for (int kk : o.held) w(kk) = 0;
    for (int i = 0; i < n; ++i) y[i] += 1e-3 * w(i) / w.lpNorm<Eigen::Infinity>() * s[i];
    for (int j = 1; j <= 36; ++j) {
      integrate_periods(map, v, 1, ref);
      integrate_periods(map, v, 1, y);
      int arg = 0;
      double dmax = 0;
      for (int i = 0; i < n; ++i)
        if (std::abs(y[i] - ref[i]) / s[i] > dmax) dmax = std::abs(y[i] - ref[i]) / s[i], arg = i;
      std::printf("period %2d: distance %.4g (component %d), orbit drift %.4g\n", j, dmax, arg, scaled_distance(ref, o.x, s));
    }
    return 0;
  }
  for (double h : {1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5, 1e-6}) {
    ShootingOptions fo = so;
    fo.fd_step = h;
    const Eigen::MatrixXd Mf = monodromy(map, v, o.x, phi, fo);
    fo.fd_step = -h;
    const Eigen::MatrixXd Mb = monodromy(map, v, o.x, phi, fo);
    const Eigen::MatrixXd Mc = 0.5 * (Mf + Mb);
    const Floquet ff = floquet(Mf, o.held), fc = floquet(Mc, o.held);
    std::printf("fd %-7g forward max|mu| %8.4f  central %8.4f  (backward %8.4f)\n", h, ff.max_modulus, fc.max_modulus,
                floquet(Mb, o.held).max_modulus);
    if (h == 1e-2) {
      Eigen::EigenSolver<Eigen::MatrixXd> es(Mf);
      int k = 0;
      for (int i = 1; i < n; ++i)
        if (std::abs(es.eigenvalues()(i)) > std::abs(es.eigenvalues()(k))) k = i;
      worst = es.eigenvectors().col(k).real();
    }
  }
  // Finite perturbations: the distance to the orbit (scaled, max norm) per period.
  auto growth = [&](Eigen::VectorXd dir, double a, const char* what) {
    for (int k : o.held) dir(k) = 0;  // the held memories stay (another stuck force is another orbit)
    std::vector<double> x = o.x;
    const double nrm = dir.lpNorm<Eigen::Infinity>();
    for (int i = 0; i < n; ++i) x[i] += a * dir(i) / nrm * s[i];
    const double d0 = scaled_distance(x, o.x, s);
    std::printf("  %-8s a %-6g:", what, a);
    double d = d0;
    for (int k = 1; k <= 24; ++k) {
      integrate_periods(map, v, 1, x);
      d = scaled_distance(x, o.x, s);
      if (k % 4 == 0) std::printf(" %8.3g", d);
    }
    std::printf("   per period %.3f\n", std::pow(d / d0, 1.0 / 24));
  };
  // The worst eigenvector is in the differences' coordinates (M acts on x, not x / s).
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i) w(i) = worst(i) / s[i];
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  for (double a : {1e-3, 1e-2, 1e-1, 1.0}) {
    growth(w, a, "worst");
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i) r(i) = g(rng);
    growth(r, a, "random");
  }
  return 0;
}
