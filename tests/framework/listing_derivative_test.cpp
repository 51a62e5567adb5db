// The key check of issue 3: for 1000 random states spanning contact open and
// closed and slider stick and slip, the assembled listing car's state
// derivative (listing numerics) equals the reference port's FUNCT, with the
// same memories (slider slips, lagged ZDDOT/QDDOT) and rail inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/assembler/assembler.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/loader/toml_loader.hpp"
#include "listing_map.hpp"
#include "term_funct.hpp"
#include "term_run.hpp"

namespace railcar {
namespace {

struct SliderLink {
  const char* connector;
  double term::Memories::*memory;
};
const SliderLink kSliders[] = {
    {"friction_right_lateral_lead", &term::Memories::XR1OLD},
    {"friction_left_lateral_lead", &term::Memories::XL1OLD},
    {"friction_right_lateral_trailing", &term::Memories::XR2OLD},
    {"friction_left_lateral_trailing", &term::Memories::XL2OLD},
    {"friction_right_vertical_lead", &term::Memories::ZR1OLD},
    {"friction_left_vertical_lead", &term::Memories::ZL1OLD},
    {"friction_right_vertical_trailing", &term::Memories::ZR2OLD},
    {"friction_left_vertical_trailing", &term::Memories::ZL2OLD},
};

double term::RailInputs::*const kRailZ[8] = {
    &term::RailInputs::ZRFR1, &term::RailInputs::ZRFL1, &term::RailInputs::ZRRR1, &term::RailInputs::ZRRL1,
    &term::RailInputs::ZRFR2, &term::RailInputs::ZRFL2, &term::RailInputs::ZRRR2, &term::RailInputs::ZRRL2};
double term::RailInputs::*const kRailZd[8] = {
    &term::RailInputs::ZRFR1D, &term::RailInputs::ZRFL1D, &term::RailInputs::ZRRR1D, &term::RailInputs::ZRRL1D,
    &term::RailInputs::ZRFR2D, &term::RailInputs::ZRFL2D, &term::RailInputs::ZRRR2D, &term::RailInputs::ZRRL2D};

struct Comparison {
  std::string car;
  term::Parameters params;
};

/// Per full DOF: the acceleration computed with absolute values throughout (every
/// connector's |coeff F|, |gravity|, |K q|, |C qd|, |lag|, then |T|^T, |M^-1|, |T|),
/// i.e. the magnitude of the terms the kernel sums, the scale of its rounding.
std::vector<double> acceleration_magnitude(const Model& m, const Data& d, const std::vector<double>& y,
                                           const std::vector<double>& qdd_prev) {
  std::vector<double> Q(m.nq, 0.0), Qi(m.ni, 0.0), qi(m.ni, 0.0), out(m.nq, 0.0);
  for (size_t t = 0; t < m.batches.size(); ++t) {
    const ConnectorBatch& b = m.batches[t];
    for (int r = 0; r < b.count * b.rows_per; ++r) {
      const int c = b.coord[r];
      for (int k = m.coords.start[c]; k < m.coords.start[c + 1]; ++k)
        Q[m.coords.dof[k]] += std::abs(m.coords.coeff[k] * d.force[t][r]);
    }
  }
  for (int k = 0; k < m.nq; ++k)
    Q[k] = Q[k] * m.load_scale[k] + std::abs(m.gravity_force[k]) + std::abs(m.stiffness[k] * y[k]) +
           std::abs(m.damping[k] * y[m.nq + k]);
  for (size_t e = 0; e < m.lag_value.size(); ++e) Q[m.lag_row[e]] += std::abs(m.lag_value[e] * qdd_prev[m.lag_col[e]]);
  const Eigen::MatrixXd Minv = m.reduced_mass.inverse().cwiseAbs();
  for (int j = 0; j < m.ni; ++j)
    for (int k = 0; k < m.nq; ++k) Qi[j] += std::abs(m.T(k, j)) * Q[k];
  for (int i = 0; i < m.ni; ++i)
    for (int j = 0; j < m.ni; ++j) qi[i] += Minv(i, j) * Qi[j];
  for (int k = 0; k < m.nq; ++k)
    for (int j = 0; j < m.ni; ++j) out[k] += std::abs(m.T(k, j)) * qi[j];
  return out;
}

void PrintTo(const Comparison& c, std::ostream* os) { *os << c.car; }

class ListingDerivative : public ::testing::TestWithParam<Comparison> {};

TEST_P(ListingDerivative, EqualsReferenceFunctOnRandomStates) {
  const Comparison& c = GetParam();
  LoadResult r = load_assembly(testing::assembly_path(c.car));
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  const auto model = assemble(r.spec, diag);
  ASSERT_TRUE(model) << diag.text();
  const Model& m = *model;
  ASSERT_EQ(m.nq, 28);
  Data d(m);

  term::FlatTrack flat;
  term::Funct funct(c.params, flat);
  const term::State Y0 = term::listing_Y0();

  int dof[28];
  for (int k = 0; k < 28; ++k) dof[k] = m.dof(testing::listing_dofs()[k].dof);
  int slider[8];
  for (int s = 0; s < 8; ++s) {
    const auto [type, index] = m.connector(kSliders[s].connector);
    ASSERT_EQ(type, ConnectorType::slider_friction) << kSliders[s].connector;
    slider[s] = m.batch(type).memory[index];
  }

  std::mt19937_64 rng(20261213);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  // Spreads [m, rad, m/s, rad/s] chosen so that every gate opens and closes: the
  // centreplates (~1 mm compressed at Y0), the sidebearers (6.5-7 mm gap), the wheels
  // (~8 mm compressed), the Stucki breakpoint (0.0254 m/s) and v = 0.
  const double spread_q[28] = {5e-3, 5e-3, 1e-3, 3e-3, 5e-3, 3e-3, 5e-3, 5e-3, 5e-3, 5e-3, 3e-3, 3e-3, 5e-3, 5e-3,
                               5e-3, 5e-3, 3e-3, 3e-3, 3e-3, 3e-3, 6e-3, 6e-3, 6e-3, 6e-3, 3e-3, 3e-3, 3e-3, 3e-3};

  int regimes[10] = {};  // coverage counters, see the end
  double worst_rel = 0.0;
  std::string worst_name;
  const double FRICTV = c.params.FRICTV, KSUSFV = c.params.KSUSFV;
  for (int trial = 0; trial < 1000; ++trial) {
    term::State Y{}, V{};
    for (int k = 0; k < 28; ++k) {
      const int p = testing::listing_dofs()[k].position_index;
      Y[p] = Y0[p] + spread_q[k] * N(rng);
      Y[p + 1] = 0.05 * N(rng) * (k == 2 ? 0.3 : 1.0);
    }
    term::RailInputs rail;
    for (int ch = 0; ch < 8; ++ch) {
      rail.*kRailZ[ch] = 4e-3 * N(rng);
      rail.*kRailZd[ch] = 0.1 * N(rng);
    }
    // Slider memories: about two thirds stuck (|K (D + s)| < F_C), one third slipping.
    const double D[8] = {-Y[16], -Y[16], -Y[18], -Y[18],
                         Y[24] - (Y[12] + ((c.params.LB / 2.0) * Y[20])), Y[26] - (Y[12] - ((c.params.LB / 2.0) * Y[20])),
                         Y[28] - (Y[14] + ((c.params.LB / 2.0) * Y[22])), Y[30] - (Y[14] - ((c.params.LB / 2.0) * Y[22]))};
    term::Memories mem;
    for (int s = 0; s < 8; ++s) mem.*kSliders[s].memory = -D[s] + 1.5 * U(rng) * FRICTV / KSUSFV;
    mem.ZDDOT = 5.0 * N(rng);
    mem.QDDOT = 5.0 * N(rng);

    // Reference.
    funct.mem = mem;
    funct.rail = rail;
    funct.evaluate(Y.data(), V.data());

    // Assembled car, same inputs.
    std::vector<double> y(56), ydot(56);
    for (int k = 0; k < 28; ++k) {
      const auto& l = testing::listing_dofs()[k];
      y[dof[k]] = l.sign * Y[l.position_index];
      y[28 + dof[k]] = l.sign * Y[l.position_index + 1];
    }
    for (int ch = 0; ch < 8; ++ch) {
      d.rail_z[ch] = rail.*kRailZ[ch];
      d.rail_zd[ch] = rail.*kRailZd[ch];
    }
    for (int s = 0; s < 8; ++s) d.slip[slider[s]] = mem.*kSliders[s].memory;
    std::fill(d.qdd_prev.begin(), d.qdd_prev.end(), 0.0);
    d.qdd_prev[m.dof("carbody.vertical")] = mem.ZDDOT;
    d.qdd_prev[m.dof("carbody.bending")] = mem.QDDOT;
    const std::vector<double> qdd_prev = d.qdd_prev;
    derivative(m, d, y.data(), ydot.data());

    // Velocities are copied (exact); accelerations agree to 1e-12 relative to the
    // magnitude of the terms they are summed from (see acceleration_magnitude): the
    // two codes add the same forces in different orders, so their difference is
    // bounded by a few eps times that magnitude, not by eps times the result, which
    // can cancel (a bolster's roll moment of ~1e5 N m giving 3 rad/s^2).
    const std::vector<double> size = acceleration_magnitude(m, d, y, qdd_prev);
    for (int k = 0; k < 28; ++k) {
      const auto& l = testing::listing_dofs()[k];
      ASSERT_EQ(ydot[dof[k]], l.sign * V[l.position_index]) << l.dof << " trial " << trial;
      const double ref = l.sign * V[l.position_index + 1], got = ydot[28 + dof[k]];
      const double rel = std::abs(got - ref) / size[dof[k]];
      if (rel > worst_rel) worst_rel = rel, worst_name = l.dof;
      ASSERT_LE(std::abs(got - ref), 1e-12 * size[dof[k]])
          << l.dof << " trial " << trial << ": " << got << " vs " << ref << " (magnitude " << size[dof[k]] << ")";
    }
    // Memories updated alike (the slip is sign(v) F_C/K - D, D rounded differently: 1e-12 of |D|).
    for (int s = 0; s < 8; ++s)
      ASSERT_NEAR(d.slip[slider[s]], funct.mem.*kSliders[s].memory, 1e-12 * std::abs(D[s]) + 1e-18)
          << kSliders[s].connector;
    ASSERT_EQ(d.qdd_prev[m.dof("carbody.vertical")], ydot[28 + m.dof("carbody.vertical")]);

    // Coverage of the regimes (reference forces).
    const term::Forces& F = funct.forces;
    regimes[0] += F.FCER1V > 0;
    regimes[1] += F.FCER1V == 0;
    regimes[2] += F.FCBR1 > 0;
    regimes[3] += F.FCBR1 == 0;
    regimes[4] += F.FWRFR1 == 0;
    regimes[5] += F.FWRFR1 != 0;
    regimes[6] += std::abs(std::abs(F.QFSR1V) - FRICTV) < 1e-6 * FRICTV;  // slip
    regimes[7] += std::abs(F.QFSR1V) < FRICTV * (1 - 1e-6);              // stick
    const double vb = Y[25] - (Y[13] + ((c.params.LB / 2.0) * Y[21]));
    regimes[8] += vb > 0 && vb < 0.0254;
    regimes[9] += vb >= 0.0254;
  }
  std::printf("[ %s ] worst relative difference %.3g (%s)\n", c.car.c_str(), worst_rel, worst_name.c_str());
  const char* what[10] = {"centreplate closed", "centreplate open", "sidebearer closed", "sidebearer open",
                          "wheel lifted", "wheel in contact", "slider slip", "slider stick",
                          "Stucki region 1", "Stucki region 2"};
  for (int i = 0; i < 10; ++i) EXPECT_GE(regimes[i], 20) << "too few random states with " << what[i];
}

INSTANTIATE_TEST_SUITE_P(Cars, ListingDerivative,
                         ::testing::Values(Comparison{"listing_car.toml", term::listing_parameters()},
                                           Comparison{"table4_car.toml", term::table4_parameters()},
                                           Comparison{"table3_car.toml", term::table3_parameters()}),
                         [](const auto& info) {
                           std::string n = info.param.car;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace railcar
