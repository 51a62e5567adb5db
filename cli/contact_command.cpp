// railcar contact WHEEL RAIL [--out DIR] [--plot]: the contact geometry of a
// profile pair (core/contact, docs/lateral.md) and its equivalent conicity
// against amplitude. Prints the conicity table; with --out, writes
// DIR/contact.csv (the contact functions against y) and DIR/conicity.csv, and
// with --plot DIR/conicity.png through gnuplot, all staged and swapped in at
// the end (core/output/staged_output.hpp) as run's outputs are.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "core/util/child_process.hpp"
#include "cli/commands.hpp"
#include "core/util/exit_codes.hpp"
#include "core/output/staged_output.hpp"
#include "core/contact/contact_geometry.hpp"
#include "core/contact/equivalent_conicity.hpp"
#include "core/contact/profile.hpp"

namespace railcar {

namespace {

struct ContactOptions {
  std::string wheel, rail, out;
  bool plot = false;
  double gauge_mm = 1435.1, back_to_back_mm = 1346.2, radius_mm = 457.2, cant = 40, y_max_mm = 12, step_mm = 0.1;
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

int contact_main(const ContactOptions& o) {
  using namespace contact;
  Profile wheel, rail;
  try {
    wheel = read_profile(o.wheel);
    rail = read_profile(o.rail);
  } catch (const BadProfile& e) {
    throw DiagnosedInput(std::string(e.what()) + "\n");
  }
  if (wheel.kind != ProfileKind::wheel) throw BadInput("WHEEL: '" + o.wheel + "' is a rail profile (# kind: rail)");
  if (rail.kind != ProfileKind::rail) throw BadInput("RAIL: '" + o.rail + "' is a wheel profile (# kind: wheel)");
  const double cant = o.cant > 0 ? std::atan(1.0 / o.cant) : 0.0;
  ContactSetup setup;
  try {
    if (rail.knife_edge()) {
      // No gauge face: the tape lines stand over the knife edges, gauge apart.
      setup.nominal_radius = o.radius_mm * 1e-3;
      setup.rail_half_distance = setup.tape_line_half_distance = 0.5 * o.gauge_mm * 1e-3;
      setup.rail_cant = cant;
    } else {
      setup = placement_from_gauge(wheel, rail, o.gauge_mm * 1e-3, o.back_to_back_mm * 1e-3, 0.0159,
                                   o.radius_mm * 1e-3, cant);
    }
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("--gauge/--back-to-back: ") + e.what());
  }
  std::unique_ptr<StagedOutput> staged;
  if (!o.out.empty()) staged = std::make_unique<StagedOutput>(o.out);  // fails before computing
  ContactTable table = [&] {
    try {
      return tabulate_contact(wheel, rail, setup, {o.y_max_mm * 1e-3, o.step_mm * 1e-3});
    } catch (const std::domain_error& e) {
      throw BadInput("no contact between '" + o.wheel + "' and '" + o.rail + "' as placed: " + e.what());
    }
  }();
  const std::vector<ConicityPoint> curve = conicity_curve(table, 0.5e-3 <= table.y_max() ? 0.5e-3 : table.y_max());
  std::printf("wheel %s on rail %s: contact tabulated for |y| <= %.1f mm", wheel.name.c_str(), rail.name.c_str(),
              table.y_max() * 1e3);
  const std::vector<double> jumps = table.contact_jumps();
  if (!jumps.empty()) {
    std::printf("; contact jumps at y =");
    for (double j : jumps) std::printf(" %.2f", j * 1e3);
    std::printf(" mm");
  }
  std::printf("\namplitude [mm]  equivalent conicity\n");
  for (const ConicityPoint& p : curve) std::printf("%14.1f  %.4f\n", p.amplitude * 1e3, p.conicity);
  if (!staged) return kExitCompleted;
  std::ostringstream c;
  c << "y [m],roll [rad],rise [m],radius difference [m],left lateral [m],left radius [m],left angle [rad],"
       "left wheel curvature [1/m],left rail curvature [1/m],left second gap [m],right lateral [m],right radius [m],"
       "right angle [rad],right wheel curvature [1/m],right rail curvature [1/m],right second gap [m]\n";
  for (const ContactState& s : table.rows()) {
    c << num(s.y) << ',' << num(s.roll) << ',' << num(s.rise) << ',' << num(s.radius_difference());
    for (const WheelContact* w : {&s.left, &s.right})
      c << ',' << num(w->contact.lateral) << ',' << num(w->contact.rolling_radius) << ','
        << num(w->contact.contact_angle) << ',' << num(w->contact.wheel_curvature) << ','
        << (std::isinf(w->contact.rail_curvature) ? std::string("inf") : num(w->contact.rail_curvature)) << ','
        << (w->has_second ? num(w->second.gap) : std::string(""));
    c << '\n';
  }
  staged->write("contact.csv", c.str());
  std::ostringstream k;
  k << "amplitude [m],equivalent conicity [1]\n";
  for (const ConicityPoint& p : curve) k << num(p.amplitude) << ',' << num(p.conicity) << '\n';
  staged->write("conicity.csv", k.str());
  if (o.plot) {
    if (run_child({"gnuplot", "--version"}, {}, "/dev/null", "/dev/null") != 0)
      throw BadInput("--plot: gnuplot not found: install it (Debian: apt-get install gnuplot-nox; scripts/setup.sh does)");
    std::ostringstream g;
    g << "set terminal png size 800,500\nset output 'conicity.png'\nset datafile separator ','\n"
         "set xlabel 'amplitude [mm]'\nset ylabel 'equivalent conicity'\nset grid\n"
         "set title 'Equivalent conicity (harmonic linearisation of dr)'\n"
         "plot 'conicity.csv' every ::1 using ($1*1000):2 with lines lw 2 title 'wheel on rail'\n";
    staged->write("conicity.gp", g.str());
    if (run_child({"gnuplot", "conicity.gp"}, staged->staging(), "/dev/null", staged->path("gnuplot.err")) != 0)
      throw BadInput("--plot: gnuplot failed on conicity.png");
    // gnuplot's input and messages are not outputs: only the figure stays.
    std::error_code ec;
    std::filesystem::remove(staged->path("conicity.gp"), ec);
    std::filesystem::remove(staged->path("gnuplot.err"), ec);
  }
  return staged->commit() ? kExitCompleted : kExitBadInput;
}

}  // namespace

void add_contact_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<ContactOptions>();
  CLI::App* c = app.add_subcommand("contact", "Wheel/rail contact geometry of a profile pair and its equivalent conicity");
  c->add_option("WHEEL", o->wheel, "wheel profile file (assemblies/profiles/*.csv, docs/lateral.md)")->required();
  c->add_option("RAIL", o->rail, "rail profile file")->required();
  c->add_option("--out", o->out, "write contact.csv and conicity.csv into this folder");
  c->add_flag("--plot", o->plot, "also write conicity.png (needs --out and gnuplot)");
  c->add_option("--gauge", o->gauge_mm, "track gauge [mm] between gauge faces 15.9 mm below the crown")
      ->check(CLI::Range(1000.0, 2000.0));
  c->add_option("--back-to-back", o->back_to_back_mm, "wheels' back-to-back distance [mm]")
      ->check(CLI::Range(900.0, 1900.0));
  c->add_option("--radius", o->radius_mm, "rolling radius at the tape line [mm]")->check(CLI::Range(200.0, 700.0));
  c->add_option("--cant", o->cant, "rail cant 1:N (0: none)")->check(CLI::Range(0.0, 1000.0));
  c->add_option("--y-max", o->y_max_mm, "table range |y| [mm]")->check(CLI::Range(0.5, 30.0));
  c->add_option("--step", o->step_mm, "table resolution [mm]")->check(CLI::Range(0.01, 1.0));
  c->callback([o, &action] {
    if (o->plot && o->out.empty()) throw CLI::ValidationError("--plot", "needs --out (the folder for conicity.png)");
    action = [o] { return contact_main(*o); };
  });
}

}  // namespace railcar
