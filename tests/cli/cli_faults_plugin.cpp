// A plugin that fails on purpose mid-run, for the command line's failure
// messages and exit codes (tests/cli/safety_test.cpp, docs/cli.md):
// - connector law `throwing_law`: throws once |rate| >= `rate` (so not at
//   rest, in the static equilibrium; the step-stability probe at 1e-6 m/s
//   reaches it only for a `rate` that small);
// - connector law `nan_law`: returns NaN once |rate| >= `rate`;
// - track generator `bad_rail`: the rails are flat up to `from` m, then
//   `height` m (NaN if height < 0), or `at` throws if `throws` = 1 (a
//   std::runtime_error: the case fails) or 2 (what is not a std::exception:
//   an internal error, tests/mpi's mpi_sweep_internal).
#include <cmath>
#include <limits>
#include <stdexcept>

#include "railcar/plugin.hpp"

namespace {

using namespace railcar;

double throwing(const double* p, double, double rate, double*) {
  if (std::abs(rate) >= p[0]) throw std::runtime_error("law exploded on purpose");
  return 0.0;
}

double nan_force(const double* p, double, double rate, double*) {
  return std::abs(rate) >= p[0] ? std::numeric_limits<double>::quiet_NaN() : 0.0;
}

struct NotAnException {};

class BadRail : public RailProfile {
 public:
  BadRail(double from, double height, int throws) : from_(from), height_(height), throws_(throws) {}
  RailPoint at(double s) const override {
    if (s < from_) return {};
    if (throws_ == 1) throw std::runtime_error("rail profile exploded on purpose");
    if (throws_ == 2) throw NotAnException{};
    const double z = height_ < 0 ? std::numeric_limits<double>::quiet_NaN() : height_;
    return {z, 0.0, z, 0.0};
  }

 private:
  double from_, height_;
  int throws_;
};

std::unique_ptr<RailProfile> make(const ParameterValues& v, const plugin::RunContext&) {
  return std::make_unique<BadRail>(v.at("from"), v.at("height"), static_cast<int>(v.at("throws")));
}

plugin::ConnectorLaw law(const char* name, double (*force)(const double*, double, double, double*)) {
  plugin::ConnectorLaw l;
  l.name = name;
  l.version = "0.1";
  l.schema = {name, ComponentKind::connector, "fails on purpose (tests/cli)",
              {with_default("rate", "m/s", 1e-3, 0.0, 1e3, "the relative rate from which it fails")}};
  l.memory_slots = 0;
  l.force = force;
  return l;
}

plugin::Manifest manifest() {
  plugin::TrackGenerator g;
  g.name = "bad_rail";
  g.version = "0.1";
  g.schema = {"", ComponentKind::track_generator, "flat, then an impossible height (tests/cli)",
              {with_default("from", "m", 1.0, 0.0, 1e6, "where the rails go wrong"),
               with_default("height", "m", 1e6, -1.0, 1e7, "the height from there (< 0: NaN)"),
               integer_with_default("throws", 0, 0, 2, "1: at() throws from there instead; 2: throws what is not a std::exception")}};
  g.make = &make;
  return {"cli_faults", "0.1", {g}, {law("throwing_law", &throwing), law("nan_law", &nan_force)}};
}

}  // namespace

RAILCAR_PLUGIN(manifest)
