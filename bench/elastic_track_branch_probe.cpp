// Where the elastic wheel law's contact branches (tread, flange, field side)
// appear and vanish across the table, and how deep each penetrates there, at
// the car's rest height with the track in series and on a rigid track
// (docs/lateral.md, "The track in series", "One rail per wheel"; issue #25/#28).
// A branch that enters the table (its gap function gains a minimum with a
// Hertz ellipse) already penetrating carries its force from nothing: a jump in
// the wheel's force as the wheelset moves laterally, which a Newton solve
// cannot cross. With one rail per contact point the flange met a rail that
// the tread's load had not pushed down, so it entered up to the tread's track
// deflection (7 mm) deep; with one rail per wheel it enters at the rigid
// track's depth plus the difference of the branches' Hertz approaches.
//   railcar_elastic_track_branch_probe CAR.toml [WHEEL]
// CAR a car on wheel_rail_elastic (assemblies/hopper_3d_elastic.toml), WHEEL
// one of its wheels (default its first). Prints, for the car as given and with
// its track keys 0, every lateral place (the left wheel's coordinates, roll 0,
// 0.01 mm apart) where a branch's validity changes, with the branch's vertical
// penetration dv into the undeflected rail there, dv - u into the rail as the
// law pushes it down under all the wheel's branches (0 on a rigid track), and
// the branch's elastic normal force (no damper: the rest).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "components/connectors/wheel_rail_elastic.hpp"
#include "core/analysis/static_equilibrium.hpp"
#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"

using namespace railcar;
using Law = WheelRailElastic;

namespace {

void scan(const Model& m, int i, const char* label) {
  const ConnectorBatch& b = m.batch(ConnectorType::wheel_rail_elastic);
  const double* p = b.p(i);
  const EquilibriumResult r = static_equilibrium(m);
  double d0 = NAN, load = NAN;
  for (const ConnectorRest& c : r.connectors)
    if (c.name == b.names[static_cast<size_t>(i)] && c.row == "vertical") d0 = c.deflection, load = c.force;
  const double h = p[Law::kH0] - d0;
  const double a_z = p[Law::kTrackK] > 0.0 ? 1.0 / p[Law::kTrackK] : 0.0;
  const double a_y = p[Law::kTrackLateralK] > 0.0 ? 1.0 / p[Law::kTrackLateralK] : 0.0;
  std::printf("# %s: %s, rest %s; wheel load %.1f N, axle centre %.4f mm below the crowns' touch\n", label,
              b.names[static_cast<size_t>(i)].c_str(), r.status.c_str(), load, 1e3 * d0);
  std::printf("#   y [mm]  branch  enters/leaves  dv [mm]  dv - u [mm]  theta [deg]  N [kN]\n");
  const char* names[] = {"flange", "tread", "field"};
  bool was[Law::kBranches] = {false, false, false};
  const double ymax = p[Law::kYMax];
  for (int n = 0;; ++n) {
    const double y = -ymax + 1e-5 * n;
    if (y > ymax) break;
    const Law::Cell q = Law::cell(p, y, 0.0);
    for (int k = 0; k < Law::kBranches; ++k) {
      const bool v = Law::valid(p, k, q);
      if (n > 0 && v != was[k]) {
        const Law::Cell at = v ? q : Law::cell(p, y - 1e-5, 0.0);  // the last place it was valid
        const double dv = -(Law::value(p, k, at, Law::kGap) + h), theta = Law::value(p, k, at, Law::kAngle);
        // The law's own split of the wheel's load at that place (its rail's give u under all branches).
        const Law::RailGive g = Law::rail_give(p, at, h, a_y, a_z);
        const double N = a_y == 0.0 && a_z == 0.0
                             ? (dv > 0.0 ? hertz_point_force(dv, theta, Law::value(p, k, at, Law::kApproach), true, 0.0,
                                                             0.0).normal
                                         : 0.0)
                             : g.elastic[k];
        std::printf("  %+8.3f  %-6s  %-6s  %+8.4f  %+8.4f  %7.2f  %8.2f\n", 1e3 * y, names[k], v ? "enters" : "leaves",
                    1e3 * dv, 1e3 * (dv - g.u), theta * 180.0 / M_PI, 1e-3 * N);
      }
      was[k] = v;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s CAR.toml [WHEEL]\n", argv[0]);
    return 2;
  }
  try {
    LoadResult lr = load_assembly(argv[1]);
    if (!lr.ok()) throw std::runtime_error(lr.diagnostics.text());
    Diagnostics diag;
    std::optional<Model> am = assemble(lr.spec, diag);
    if (!am) throw std::runtime_error(diag.text());
    const Model& m = *am;
    const ConnectorBatch& b = m.batch(ConnectorType::wheel_rail_elastic);
    if (b.count == 0) throw std::runtime_error("the car has no wheel_rail_elastic connector");
    int i = 0;
    if (argc == 3) {
      i = -1;
      for (int k = 0; k < b.count; ++k)
        if (b.names[static_cast<size_t>(k)] == argv[2]) i = k;
      if (i < 0) throw std::runtime_error(std::string("no wheel_rail_elastic connector '") + argv[2] + "'");
    }
    scan(m, i, "the car as given");
    Model rigid = m;
    ConnectorBatch& rb = rigid.batches[static_cast<int>(ConnectorType::wheel_rail_elastic)];
    for (int k = 0; k < rb.count; ++k)
      for (int key : {Law::kTrackK, Law::kTrackC, Law::kTrackLateralK, Law::kTrackLateralC}) rb.p(k)[key] = 0.0;
    scan(rigid, i, "its track keys 0 (a rigid track)");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
