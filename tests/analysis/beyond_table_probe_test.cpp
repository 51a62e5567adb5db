// The run's wheel-climb flag at every step (core/assembler/wheel_forces.hpp
// BeyondTableProbe, the law's `beyond_table` hook prepared once) against the
// flag of the law's full evaluation at the same state (law_wheels, what the
// L and V samples, the curving report and the history channels read), on the
// shipped cars with the profile law: the 3-D hopper (four wheelsets) and the
// sprung AAR-1B wheelset; and with the elastic wheel law, hopper_3d_elastic
// (each wheel's own instance and hook, paired by axle: wheel_forces.cpp). The state grid moves each wheelset's lateral, yaw
// and roll DOFs (roll reaches the law only through its rows' coordinate terms,
// which both paths read; on these cars the law acts at the wheelset centre, so
// its rows are -lateral and -yaw alone and roll moves neither), on centred rails, with the lateral rail channels
// apart (gauge widening) and offset, on a run's track curve (Data::track_curve)
// and on a constant curve (set_track_curve). The law-level grid is
// WheelRailProfile.TheBeyondTableHookIsTheFullEvaluationsFlagOnTheGrid.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/assembler/metric_sources.hpp"
#include "core/assembler/wheel_forces.hpp"
#include "tests/analysis/test_util.hpp"

namespace railcar {
namespace {

/// The probe and law_wheels of every profile wheelset of m on the grid; the
/// count of states at which some wheel is past its table (the grid reaches it).
int agree_on_the_grid(const Model& m, bool track_curve) {
  int past = 0;
  const std::vector<WheelsetSource> sets = wheelset_sources(m);
  EXPECT_FALSE(sets.empty());
  for (const WheelsetSource& w : sets) {
    const BeyondTableProbe probe(m, w);
    EXPECT_TRUE(probe.declared()) << w.name;
    const int lateral = m.dof(w.body + ".lateral"), yaw = m.dof(w.body + ".yaw"), roll = m.dof(w.body + ".roll");
    EXPECT_GE(lateral, 0) << w.body;
    EXPECT_GE(yaw, 0) << w.body;
    EXPECT_GE(roll, 0) << w.body;
    if (lateral < 0 || yaw < 0 || roll < 0) return past;
    Data d(m);
    EXPECT_EQ(d.rail_y.size(), static_cast<size_t>(m.rail_channels)) << "the profile law reads the lateral rails";
    if (track_curve) d.track_curve.assign(2 * static_cast<size_t>(m.rail_channels), 0.0);
    const double rails[][2] = {{0.0, 0.0}, {-0.003, 0.003}, {0.002, -0.002}, {0.004, 0.006}};
    for (const auto& r : rails) {
      for (size_t c = 0; c + 1 < d.rail_y.size(); c += 2) {
        d.rail_y[c] = r[0], d.rail_y[c + 1] = r[1];
        d.rail_yd[c] = 0.1 * r[0], d.rail_yd[c + 1] = -0.2 * r[1];
        if (track_curve) {
          double* k = d.track_curve.data() + 2 * c;
          k[0] = 1.0 / 175.0, k[1] = 0.004, k[2] = 0.008, k[3] = 0.01;
        }
      }
      for (int i = -40; i <= 40; ++i)
        for (double psi : {-0.01, 0.0, 0.02})
          for (double phi : {-0.02, 0.0, 0.01}) {
            std::vector<double> y(2 * static_cast<size_t>(m.nq), 0.0);
            y[static_cast<size_t>(lateral)] = 0.0005 * i;  // +-20 mm
            y[static_cast<size_t>(yaw)] = psi;
            y[static_cast<size_t>(roll)] = phi;
            y[static_cast<size_t>(m.nq + lateral)] = 0.05;
            y[static_cast<size_t>(m.nq + roll)] = -0.1;
            bool hook[2] = {true, true};
            probe(y.data(), &d, hook);
            const WheelPairForces f = law_wheels(m, w, y.data(), &d);
            for (int s = 0; s < 2; ++s)
              EXPECT_EQ(hook[s], f.beyond_table[s]) << w.name << " side " << s << " y " << y[lateral] << " psi "
                                                     << psi << " roll " << phi << " rails " << r[0] << "," << r[1];
            if (hook[0] || hook[1]) ++past;
          }
    }
  }
  return past;
}

TEST(BeyondTableProbe, IsTheLawsFullEvaluationsFlagOnTheShippedProfileCars) {
  for (const char* car : {"hopper_3d.toml", "wheelset_aar1b.toml", "hopper_3d_elastic.toml"}) {
    const Model m = test::shipped(car);
    EXPECT_GT(agree_on_the_grid(m, false), 0) << car;
    EXPECT_GT(agree_on_the_grid(m, true), 0) << car << " on a run's track curve";
    Model curved = m;
    set_track_curve(curved, 1.0 / 175.0, 0.05, 20.0);
    EXPECT_GT(agree_on_the_grid(curved, false), 0) << car << " on a constant curve";
  }
}

}  // namespace
}  // namespace railcar
