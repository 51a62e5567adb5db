#include "term_random.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace railcar::term_random {

namespace {

// A literal written without a D exponent is REAL*4 in the listing.
constexpr double r4(float x) { return static_cast<double>(x); }

// SUBROUTINE RAN: SEED <- frac((pi + SEED)^5), the power by square and multiply.
double ran(double& seed) {
  const double PI = std::acos(-1.0);
  const double T = PI + seed;
  const double T2 = T * T;
  const double T4 = T2 * T2;
  const double XX = T4 * T;
  seed = XX - std::trunc(XX);
  return seed;
}

// SUBROUTINE GAUSS(SEED, 2, RN): each value the sum of 12 RAN values minus 6.
void gauss2(double& seed, double* v) {
  for (int j = 0; j < 2; ++j) {
    double A = 0.0;
    for (int i = 0; i < 12; ++i) A = A + ran(seed);
    v[j] = (A - 6.0) * 1.0 + 0.0;
  }
}

[[noreturn]] void bad(const std::string& option, const std::string& what) {
  throw std::invalid_argument("term_random: option '" + option + "' " + what);
}

}  // namespace

ShapeFilter::ShapeFilter(double V, int ITRACK, double DT, double A, double AMP, double WLENG) {
  using std::exp;
  const double TWOPI = r4(2.0f * std::acos(-1.0f));
  const double BOMEGC = r4(0.8246f);
  const double BOMEGR = r4(0.02061f);
  double BOMEGS = 0, AV = 0;
  if (ITRACK == 4) {
    BOMEGS = r4(1.13f);
    AV = r4(2.39E-5f);
  } else if (ITRACK == 5) {
    BOMEGS = r4(0.821f);
    AV = r4(9.35E-6f);
  } else if (ITRACK == 6) {
    BOMEGS = r4(0.438f);
    AV = r4(1.5E-6f);
  } else {
    bad("track_class", "must be 4, 5 or 6 (the listing's ITRACK), got " + std::to_string(ITRACK));
  }
  C1 = std::sqrt(TWOPI * AV * V) / std::sqrt(DT * r4(2.f));
  C2 = std::sqrt(TWOPI * AV * V) / (A * std::sqrt(DT * r4(2.f)));
  OMEGC = V * BOMEGC;
  OMEGR = V * BOMEGR;
  OMEGS = V * BOMEGS;
  OMEGD = (WLENG != r4(0.f)) ? V * TWOPI / WLENG : r4(0.f);

  P11 = exp(-OMEGR * DT);
  P12 = (exp(-OMEGR * DT) - exp(-OMEGC * DT)) / (OMEGC - OMEGR);
  P22 = exp(-OMEGC * DT);
  P33 = exp(-OMEGS * DT);
  P34 = (exp(-OMEGS * DT) - exp(-OMEGR * DT)) / (OMEGR - OMEGS);
  P35 = -OMEGC * exp(-OMEGS * DT) / ((OMEGR - OMEGS) * (OMEGC - OMEGS))
        - OMEGC * exp(-OMEGR * DT) / ((OMEGS - OMEGR) * (OMEGC - OMEGR))
        - OMEGC * exp(-OMEGC * DT) / ((OMEGS - OMEGC) * (OMEGR - OMEGC));
  P44 = exp(-OMEGR * DT);
  P45 = (exp(-OMEGR * DT) - exp(-OMEGC * DT)) * OMEGC / (OMEGR - OMEGC);
  P55 = exp(-OMEGC * DT);

  // Q = E*B; E12 uses OMEGS where the exact integral would use OMEGC: kept (listing).
  const double one = r4(1.f);
  const double E12 = (one - exp(-OMEGS * DT)) / (OMEGS * (OMEGR - OMEGS))
                     + (one - exp(-OMEGR * DT)) / (OMEGR * (OMEGS - OMEGR));
  const double E22 = (one - exp(-OMEGC * DT)) / OMEGC;
  const double E11 = (one - exp(-OMEGR * DT)) / OMEGR;
  const double E34 = (one - exp(-OMEGS * DT)) / (OMEGS * (OMEGR - OMEGS))
                     + (one - exp(-OMEGR * DT)) / (OMEGR * (OMEGS - OMEGR));
  const double E35 = -OMEGC * (one - exp(-OMEGS * DT)) / (OMEGS * (OMEGR - OMEGS) * (OMEGC - OMEGS))
                     - OMEGC * (one - exp(-OMEGR * DT)) / (OMEGR * (OMEGS - OMEGR) * (OMEGC - OMEGR))
                     - (one - exp(-OMEGC * DT)) / ((OMEGS - OMEGC) * (OMEGR - OMEGC));
  const double E44 = E11;
  const double E45 = -OMEGC * (one - exp(-OMEGR * DT)) / (OMEGR * (OMEGC - OMEGR))
                     - (one - exp(-OMEGC * DT)) / (OMEGR - OMEGC);
  const double E55 = E22;
  Q11 = E12 * C1 * OMEGC;
  Q21 = E22 * C1 * OMEGC;
  Q32 = (E34 + E35) * C2 * OMEGC;
  Q42 = (E44 + E45) * C2 * OMEGC;
  Q52 = E55 * C2 * OMEGC;
  A_ = A;
  AMP_ = AMP;
  DT_ = DT;
}

RailSample ShapeFilter::call(double& SEED) {
  NCALL_ = NCALL_ + 1;
  double RN[2];
  gauss2(SEED, RN);
  X1 = P11 * X1 + P12 * X2 + Q11 * RN[0];
  X2 = P22 * X2 + Q21 * RN[0];
  X3 = P33 * X3 + P34 * X4 + P35 * X5 + Q32 * RN[1];
  X4 = P44 * X4 + P45 * X5 + Q42 * RN[1];
  X5 = P55 * X5 + Q52 * RN[1];
  const double X1D = -OMEGR * X1 + X2;
  const double X3D = -OMEGS * X3 + X4;
  const double X1DD = (OMEGR * OMEGR) * X1 - (OMEGR + OMEGC) * X2 + C1 * OMEGC * RN[0];
  const double X3DD = (OMEGS * OMEGS) * X3 - (OMEGS + OMEGR) * X4 - OMEGC * X5 + C2 * OMEGC * RN[1];
  // FLOAT(NCALL-1) is REAL*4.
  const double phase = OMEGD * DT_ * static_cast<double>(static_cast<float>(NCALL_ - 1));
  const double YDISCR = AMP_ * std::sin(phase) / A_;
  const double YDSD = AMP_ * OMEGD * std::cos(phase) / A_;
  const double YDSDD = -(OMEGD * OMEGD) * YDISCR;
  RailSample s;
  s.YL = X1 - A_ * (X3 + YDISCR);
  s.YLD = X1D - A_ * (X3D + YDSD);
  s.YLDD = X1DD - A_ * (X3DD + YDSDD);
  s.YR = X1 + A_ * (X3 + YDISCR);
  s.YRD = X1D + A_ * (X3D + YDSD);
  s.YRDD = X1DD + A_ * (X3DD + YDSDD);
  return s;
}

namespace {
ShapeFilter checked_filter(const TermRandomOptions& o) {
  if (o.track_class < 4 || o.track_class > 6)
    bad("track_class", "must be 4, 5 or 6 (the listing's ITRACK), got " + std::to_string(o.track_class));
  // The listing's stated SEED range (RAN maps it into [0, 1)).
  if (!(o.seed > 1e-9 && o.seed < .999999999)) bad("seed", "must lie in (1e-9, .999999999)");
  if (!(o.semi_gauge > 0) || !std::isfinite(o.semi_gauge)) bad("semi_gauge", "must be > 0 m");
  if (!std::isfinite(o.sine_amplitude)) bad("sine_amplitude", "must be finite");
  if (!(o.sine_wavelength >= 0) || !std::isfinite(o.sine_wavelength))
    bad("sine_wavelength", "must be >= 0 m (0: no sine)");
  if (!(o.speed > 0) || !std::isfinite(o.speed)) bad("speed", "must be > 0 m/s");
  if (!(o.sample_interval > 0) || !std::isfinite(o.sample_interval)) bad("sample_interval", "must be > 0 s");
  if (!(o.length > 0) || !std::isfinite(o.length)) bad("length", "must be > 0 m");
  // 4e7 samples = 1.3 GB of tables: surely a mistake.
  if (o.length / (o.speed * o.sample_interval) > 4e7)
    bad("length", "needs more than 4e7 samples at ds = speed * sample_interval");
  return ShapeFilter(o.speed, o.track_class, o.sample_interval, o.semi_gauge, o.sine_amplitude,
                     o.sine_wavelength);
}
}  // namespace

TermRandomTrack::TermRandomTrack(const TermRandomOptions& o)
    : o_(o), ds_(o.speed * o.sample_interval), filter_(checked_filter(o)) {
  n_ = static_cast<std::size_t>(std::floor(o.length / ds_)) + 2;
  yl_.resize(n_);
  yr_.resize(n_);
  yld_.resize(n_);
  yrd_.resize(n_);
  double seed = o.seed;
  ShapeFilter f = filter_;  // filter_ keeps the initial state (for P and Q)
  for (std::size_t i = 0; i < n_; ++i) {
    const RailSample r = f.call(seed);
    yl_[i] = r.YL;
    yr_[i] = r.YR;
    yld_[i] = r.YLD;
    yrd_[i] = r.YRD;
  }
}

RailSample TermRandomTrack::sample(long k) const {
  if (k < 1 || k > samples())
    throw std::out_of_range("term_random: sample " + std::to_string(k) + " outside 1.." +
                            std::to_string(samples()) + " (raise option 'length')");
  const auto i = static_cast<std::size_t>(k - 1);
  RailSample r;
  r.YL = yl_[i];
  r.YR = yr_[i];
  r.YLD = yld_[i];
  r.YRD = yrd_[i];
  return r;
}

RailPoint TermRandomTrack::at(double s) const {
  if (!(s >= 0.0 && s <= last_s()))
    throw std::out_of_range("term_random: s = " + std::to_string(s) + " m outside [0, " +
                            std::to_string(last_s()) + "] m (raise option 'length')");
  const double u = s / ds_;
  auto j = static_cast<std::size_t>(u);
  if (j >= n_ - 1) j = n_ - 2;
  const double t = u - static_cast<double>(j);
  const double t2 = t * t, omt = 1.0 - t;
  const double h00 = (1.0 + 2.0 * t) * omt * omt, h10 = t * omt * omt, h01 = t2 * (3.0 - 2.0 * t),
               h11 = t2 * (t - 1.0);
  const double g00 = 6.0 * t2 - 6.0 * t, g10 = 3.0 * t2 - 4.0 * t + 1.0, g01 = -g00, g11 = 3.0 * t2 - 2.0 * t;
  const double h = ds_, iv = 1.0 / o_.speed;  // node slope dz/ds = (dz/dt) / V
  auto value = [&](const std::vector<double>& z, const std::vector<double>& d) {
    return h00 * z[j] + h10 * h * d[j] * iv + h01 * z[j + 1] + h11 * h * d[j + 1] * iv;
  };
  auto slope = [&](const std::vector<double>& z, const std::vector<double>& d) {
    return (g00 * z[j] + g01 * z[j + 1]) / h + (g10 * d[j] + g11 * d[j + 1]) * iv;
  };
  RailPoint p;
  p.left_z = value(yl_, yld_);
  p.left_slope = slope(yl_, yld_);
  p.right_z = value(yr_, yrd_);
  p.right_slope = slope(yr_, yrd_);
  return p;
}

}  // namespace railcar::term_random
