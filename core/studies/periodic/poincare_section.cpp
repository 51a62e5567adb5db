#include "core/studies/periodic/poincare_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/studies/periodic/shooting.hpp"

namespace railcar::periodic {

MotionClass classify_motion(PeriodicSystem& sys, double p, std::vector<double> x, const SectionOptions& o) {
  MotionClass c;
  c.kind = "failed";
  c.lyapunov = NAN;
  const std::vector<double> s = sys.scale();
  const int n = sys.dimension();
  if (o.window < 2 || o.max_order < 1) {
    c.reason = "the section needs a window of at least 2 points and a largest period of at least 1";
    return c;
  }
  sys.fix_discretisation(p);
  if (o.settle_periods > 0 && !integrate_periods(sys, p, o.settle_periods, x)) {
    c.reason = "the time integration before the section failed";
    return c;
  }
  const int count = o.window + o.max_order;
  std::vector<std::vector<double>> section(count);
  section[0] = x;
  for (int i = 1; i < count; ++i) {
    section[i] = section[i - 1];
    if (!integrate_periods(sys, p, 1, section[i])) {
      c.reason = "the time integration failed at section point " + std::to_string(i);
      return c;
    }
  }
  c.integrated = true;
  c.last = section.back();
  // d_k over the last `window` pairs (n + k within the samples).
  c.distance.assign(o.max_order, 0.0);
  for (int k = 1; k <= o.max_order; ++k)
    for (int m = count - o.window - k; m + k < count; ++m)  // m >= 0: count - window = max_order >= k
      c.distance[k - 1] = std::max(c.distance[k - 1], scaled_distance(section[m + k], section[m], s));
  const std::vector<int> lateral = sys.lateral_components();
  if (!lateral.empty()) {
    std::vector<char> is_lateral(n, 0);
    for (int i : lateral) is_lateral[i] = 1;
    c.distance_rest.assign(o.max_order, 0.0);
    c.distance_lateral.assign(o.max_order, 0.0);
    for (int k = 1; k <= o.max_order; ++k)
      for (int m = count - o.window - k; m + k < count; ++m)
        for (int i = 0; i < n; ++i) {
          double& d = is_lateral[i] ? c.distance_lateral[k - 1] : c.distance_rest[k - 1];
          d = std::max(d, std::abs(section[m + k][i] - section[m][i]) / s[i]);
        }
  }
  for (int k = 1; k <= static_cast<int>(c.distance_rest.size()) && c.rest_order == 0; ++k)
    if (c.distance_rest[k - 1] < o.tolerance) c.rest_order = k;
  for (int k = 1; k <= o.max_order && c.order == 0; ++k)
    if (c.distance[k - 1] < o.tolerance) c.order = k;
  // The section's extent and what does not repeat from one period to the next.
  const int first = count - o.window;
  std::vector<double> change(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double lo = section[first][i], hi = lo;
    for (int m = first; m < count; ++m) {
      lo = std::min(lo, section[m][i]), hi = std::max(hi, section[m][i]);
      if (m > first) change[i] = std::max(change[i], std::abs(section[m][i] - section[m - 1][i]) / s[i]);
    }
    c.spread = std::max(c.spread, (hi - lo) / s[i]);
  }
  if (c.order > 0) {
    c.kind = "period-" + std::to_string(c.order);
    return c;
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return change[a] > change[b]; });
  for (int r = 0; r < std::min(5, n); ++r) c.carriers.push_back({order[r], sys.component_name(order[r]), change[order[r]]});
  if (o.lyapunov_periods <= 0) {
    c.kind = "not periodic";
    return c;
  }
  // Benettin's estimate: y a separation of lyapunov_size (scaled max norm)
  // from x, along the last period's change (the direction the motion wanders
  // in; any direction with a component along the most unstable one will do).
  std::vector<double> a = c.last, dir(n);
  const std::vector<double>& prev = section[count - 2];
  double size = scaled_distance(a, prev, s);
  for (int i = 0; i < n; ++i) dir[i] = size > 0 ? (a[i] - prev[i]) / size : s[i];
  double sum = 0;
  for (int m = 0; m < o.lyapunov_periods; ++m) {
    std::vector<double> b(n);
    for (int i = 0; i < n; ++i) b[i] = a[i] + o.lyapunov_size * dir[i];
    if (!integrate_periods(sys, p, 1, a) || !integrate_periods(sys, p, 1, b)) {
      c.reason = "the time integration failed in the Lyapunov estimate";
      c.kind = "not periodic";
      return c;
    }
    const double d = scaled_distance(b, a, s);
    if (!(d > 0)) {  // the two starts met (a stable section point to round-off)
      sum += std::log(1e-300);
      break;
    }
    sum += std::log(d / o.lyapunov_size);
    for (int i = 0; i < n; ++i) dir[i] = (b[i] - a[i]) / d;
  }
  const double N = o.lyapunov_periods;
  c.lyapunov = sum / N;
  c.lyapunov_bound = 3 * std::log(N) / N;
  // Below -bound a separation shrinks faster than any polynomial: the motion
  // contracts onto something the window had not yet reached (a slow transient).
  c.kind = c.lyapunov > c.lyapunov_bound ? "chaotic" : c.lyapunov < -c.lyapunov_bound ? "contracting" : "quasi-periodic";
  return c;
}

std::string describe(const MotionClass& c) {
  if (!c.integrated) return "failed: " + c.reason;
  char buf[256];
  std::string out = c.kind + ":";
  out += " d_k (k = 1..";
  out += std::to_string(c.distance.size()) + ")";
  for (double d : c.distance) {
    std::snprintf(buf, sizeof buf, " %.2g", d);
    out += buf;
  }
  if (!c.distance_rest.empty()) {
    std::snprintf(buf, sizeof buf, "; d_1 lateral/yaw %.2g, the rest %.2g (the rest %s)", c.distance_lateral[0],
                  c.distance_rest[0],
                  c.rest_order ? ("repeats every " + std::to_string(c.rest_order) + " periods").c_str() : "does not repeat");
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "; section spread %.3g", c.spread);
  out += buf;
  if (c.order == 0 && std::isfinite(c.lyapunov)) {
    std::snprintf(buf, sizeof buf, "; largest Lyapunov exponent %.3g per period (chaotic above %.3g)", c.lyapunov,
                  c.lyapunov_bound);
    out += buf;
  }
  if (!c.carriers.empty()) {
    out += "; not repeating:";
    for (size_t i = 0; i < c.carriers.size() && i < 3; ++i) {
      std::snprintf(buf, sizeof buf, " %s %.3g", c.carriers[i].name.c_str(), c.carriers[i].change);
      if (i) out += ",";
      out += buf;
    }
  }
  return out;
}

}  // namespace railcar::periodic
