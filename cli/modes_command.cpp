#include "cli/modes_command.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/car_arguments.hpp"
#include "core/analysis/linearisation_report.hpp"
#include "core/analysis/modes.hpp"

namespace railcar {

namespace {

struct Parsed {
  CarArguments car;
  FrictionLinearisation friction = ModalOptions{}.friction;  // sliding (core/analysis/modes.hpp says why)
  bool friction_given = false;
  double amplitude = 0.0;  // 0: about rest
  bool damping = true;
};

Parsed parse(const std::vector<std::string>& args) {
  Parsed p;
  p.car = read_car_arguments(args, [&](const std::string& a, const std::function<std::string()>& next) {
    if (a == "--friction") {
      const std::string f = next();
      if (f == "locked") p.friction = FrictionLinearisation::locked;
      else if (f == "sliding") p.friction = FrictionLinearisation::sliding;
      else throw ArgumentError("--friction: expected locked or sliding, got '" + f + "'");
      p.friction_given = true;
    } else if (a == "--amplitude") {
      const std::string x = next();
      p.amplitude = amplitude_value(x);
      if (std::isnan(p.amplitude)) throw ArgumentError(std::string(kAmplitudeExpected) + ", got '" + x + "'");
    } else if (a == "--undamped") {
      p.damping = false;
    } else {
      return false;
    }
    return true;
  });
  if (p.friction_given && p.amplitude > 0.0)
    throw ArgumentError("--friction and --amplitude exclude each other: at an amplitude each wedge sticks or slips as "
                        "its describing function says");
  return p;
}

}  // namespace

double amplitude_value(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(x) || x < kMinAmplitude || x > kMaxAmplitude) return NAN;
  return x;
}

int modes_command(const std::vector<std::string>& args) {
  const char* usage = "usage: railcar modes ASSEMBLY.toml [--friction sliding|locked | --amplitude X] [--numerics listing|exact] [--set PATH=VALUE]... "
                      "[--undamped]\n";
  return car_command(usage, [&] {
    const Parsed p = parse(args);
    const auto model = load_car(p.car);
    if (!model) return 2;  // bad input (docs/cli.md exit statuses)
    const Model& m = model->model;
    std::printf("railcar modes: %s, %d DOFs (%d independent), %s numerics\n", p.car.file.c_str(), m.nq, m.ni,
                m.numerics == Numerics::listing ? "listing" : "exact");
    ModalOptions o;
    o.friction = p.friction;
    o.damping = p.damping;
    o.amplitude = p.amplitude;
    const ModalResult r = modal_analysis(m, o);
    const EquilibriumResult& eq = r.equilibrium;
    std::printf("static equilibrium: %s (%d iterations, residual %.3g)\n", eq.status.c_str(), eq.iterations,
                eq.residual);
    if (!eq.found) return 3;
    // The rest height of the first body of each role down to the rail, by its declared vertical translation.
    for (const char* role : {"carbody", "bolster", "wheelset"}) {
      const std::vector<std::string> bodies = body_names_with_role(model->spec, role);
      const int k = bodies.empty() ? -1 : m.body_dof(bodies.front(), DofKind::translation(Axis::z));
      if (k >= 0) std::printf("  %-30s %+.6f m\n", m.dof_names[k].c_str(), eq.q[k]);
    }
    for (const auto& h : eq.held)
      std::printf("  %s held at its clearance edge by %.0f N of friction (breakaway %.0f N)\n",
                  h.clearance_element.c_str(), h.friction_force, h.capacity);
    std::fputs(linearisation_header(m, o).c_str(), stdout);
    std::fputs(linearisation_point(m, r).c_str(), stdout);
    if (p.amplitude > 0.0)
      std::printf("modes (describing functions at X = %.4g m%s):\n", p.amplitude, p.damping ? "" : ", undamped");
    else
      std::printf("modes (friction %s%s):\n", p.friction == FrictionLinearisation::locked ? "locked" : "sliding",
                  p.damping ? "" : ", undamped");
    std::fputs(modes_report(r).c_str(), stdout);
    return 0;
  });
}

}  // namespace railcar
