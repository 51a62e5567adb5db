// Static equilibrium (core/analysis/static_equilibrium.hpp): a body on springs
// (exact), the three outcomes of a K*delta bump stop (in contact under the
// continuous law; held at its edge by friction; no rest), and the listing car
// against a hand chain of its load path and against the reference's settled
// state (docs/term-listing.md, "How far the listing's Y0 is from rest").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "core/rail/track_geometry.hpp"
#include "core/analysis/equilibrium_key.hpp"
#include "core/analysis/force_evaluation.hpp"
#include "core/analysis/static_equilibrium.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

constexpr double kG = 9.80665;

/// A bolster (vertical, lateral, roll) at z = 0.5 on two vertical springs to
/// ground at y = +-1, a lateral spring at its centre, and optionally a bump
/// stop (clearance spring, gap 0.03 m) and a friction slider beside each spring.
std::string body_on_springs(const std::string& stop_law, double friction) {
  std::string s = R"(
[car]
description = "one body on springs"
[solver]
gravity = 9.80665
[[body]]
name = "block"
type = "bolster"
position = [0.0, 0.0, 0.5]
mass = 1000.0
roll_inertia = 400.0
[[connector]]
name = "lateral"
type = "linear_spring"
a = "block"
b = "ground"
point = [0.0, 0.0, 0.5]
direction = "lateral"
stiffness = 2.0e5
)";
  char b[512];
  for (const char* side : {"right", "left"}) {
    const double y = side[0] == 'r' ? -1.0 : 1.0;
    std::snprintf(b, sizeof b,
                  "[[connector]]\nname = \"spring_%s\"\ntype = \"linear_spring\"\na = \"block\"\nb = \"ground\"\n"
                  "point = [0.0, %g, 0.5]\ndirection = \"vertical\"\nstiffness = 1.0e5\n",
                  side, y);
    s += b;
    if (!stop_law.empty()) {
      std::snprintf(b, sizeof b,
                    "[[connector]]\nname = \"stop_%s\"\ntype = \"clearance_spring\"\na = \"block\"\nb = "
                    "\"ground\"\npoint = [0.0, %g, 0.5]\ndirection = \"vertical\"\nstiffness = 1.0e6\n"
                    "tension_clearance = 0.03\ncompression_clearance = 0.03\nlaw = \"%s\"\n",
                    side, y, stop_law.c_str());
      s += b;
    }
    if (friction > 0) {
      std::snprintf(b, sizeof b,
                    "[[connector]]\nname = \"wedge_%s\"\ntype = \"slider_friction\"\na = \"block\"\nb = "
                    "\"ground\"\npoint = [0.0, %g, 0.5]\ndirection = \"vertical\"\nstiffness = 1.0e9\n"
                    "breakaway_force = %.17g\n",
                    side, y, friction);
      s += b;
    }
  }
  return s;
}

const ConnectorRest& row(const EquilibriumResult& r, const std::string& name, const std::string& which = "") {
  for (const auto& c : r.connectors)
    if (c.name == name && c.row == which) return c;
  ADD_FAILURE() << "no connector " << name;
  return r.connectors.front();
}

TEST(StaticEquilibrium, ABodyOnTwoSpringsRestsAtMgOverTwoK) {
  const Model m = test::inline_model("springs", body_on_springs("", 0.0));
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  EXPECT_EQ(r.status, "rest with the friction unloaded");
  // Linear springs: the only error is round-off in Q (~1e-16 of m g).
  EXPECT_NEAR(r.q[m.dof("block.vertical")], -1000.0 * kG / 2e5, 1e-14);
  EXPECT_EQ(r.q[m.dof("block.roll")], 0.0);
  EXPECT_NEAR(row(r, "spring_right").force, 1000.0 * kG / 2.0, 1e-9);
}

TEST(StaticEquilibrium, AContinuousBumpStopRestsInContactWithTheFrictionUnloaded) {
  // Free deflection m g / 2k = 49 mm passes the 30 mm gap: k d + K_s (d - c) = m g / 2.
  const Model m = test::inline_model("continuous", body_on_springs("continuous", 3000.0));
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  EXPECT_EQ(r.status, "rest with the friction unloaded");
  const double d = (1000.0 * kG / 2.0 + 1e6 * 0.03) / (1e5 + 1e6);
  EXPECT_NEAR(r.q[m.dof("block.vertical")], -d, 1e-14);
  EXPECT_TRUE(row(r, "stop_left").in_contact);
  EXPECT_NEAR(row(r, "stop_left").clearance, 0.03 - d, 1e-14);
  EXPECT_EQ(row(r, "wedge_left").force, 0.0);  // unloaded by construction: s = -d
}

TEST(StaticEquilibrium, AListingLawBumpStopWithoutFrictionHasNoRestAndSaysWhy) {
  // K*delta: just short of the gap k c = 3000 N < 4903 N; in contact (k + K_s) d = 4903 N
  // gives d = 4.5 mm, not in contact. The load lies inside the jump K_s c = 30 kN.
  const Model m = test::inline_model("listing_nofriction", body_on_springs("listing", 0.0));
  const EquilibriumResult r = static_equilibrium(m);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.status.find("no equilibrium without friction"), std::string::npos) << r.status;
  EXPECT_NE(r.status.find("'stop_right' (K*delta law) needs a load inside its jump of 3e+04 N"), std::string::npos)
      << r.status;
  EXPECT_NE(r.status.find("no friction acts on its coordinate"), std::string::npos) << r.status;
}

TEST(StaticEquilibrium, FrictionHoldsAListingLawBumpStopAtItsEdgeWhenItCan) {
  const Model m = test::inline_model("listing_held", body_on_springs("listing", 3000.0));
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  ASSERT_EQ(r.held.size(), 2u);
  EXPECT_NEAR(r.q[m.dof("block.vertical")], -0.03, 1e-15);  // at the edge: d = c
  // The wedge carries what the spring cannot: m g / 2 - k c = 1903.3 N (< 3000 N).
  for (const auto& h : r.held) EXPECT_NEAR(h.friction_force, 1000.0 * kG / 2.0 - 1e5 * 0.03, 1e-6) << h.clearance_element;
  EXPECT_FALSE(row(r, "stop_right").in_contact);
  EXPECT_EQ(row(r, "stop_right").clearance, 0.0);

  const Model weak = test::inline_model("listing_weak", body_on_springs("listing", 1000.0));
  const EquilibriumResult w = static_equilibrium(weak);
  EXPECT_FALSE(w.found);
  EXPECT_NE(w.status.find("friction cannot hold"), std::string::npos) << w.status;
  EXPECT_NE(w.status.find("it would carry 1903 N, its breakaway force is 1000 N"), std::string::npos) << w.status;
}

// ---- The listing car.

struct ListingNumbers {
  double MC = 92915.0, MB = 619.0, MS = 447.0, MW = 1427.0, g = 9.8055;
  double KRAIL = 1.75e7, KSUSV = 3.93e6, KCENV = 3.75e7, CSVT = 0.05;
  double weight() const { return (MC + 2 * MB + 4 * MS + 4 * MW) * g; }
};

TEST(StaticEquilibrium, ListingCarFollowsTheHandLoadPath) {
  const Model m = test::shipped("listing_car.toml");
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  std::printf("%s", equilibrium_report(m, r).c_str());
  const ListingNumbers L;
  // Relative 1e-12: the residual is below 1e-11 of the weight by the
  // convergence test, and each step of the chain is a linear spring.
  ASSERT_NEAR(r.total_weight, L.weight(), 1e-12 * L.weight());
  double sum = 0.0;
  for (const auto& c : r.connectors)
    if (c.type == "wheel_rail_contact") {
      sum += c.force;
      EXPECT_NEAR(c.force, L.weight() / 8.0, 1e-9 * L.weight()) << c.name;  // symmetric car: W/8 per wheel
    }
  EXPECT_NEAR(sum, r.total_weight, 1e-9 * r.total_weight);
  const double zw = -L.weight() / 8.0 / L.KRAIL;
  for (const char* w : {"wheelset_front_lead", "wheelset_rear_lead", "wheelset_front_trailing", "wheelset_rear_trailing"})
    EXPECT_NEAR(r.q[m.dof(std::string(w) + ".vertical")], zw, 1e-12) << w;
  // The sideframes follow the wheelsets (T has no offset), the bolster is held at
  // the bump-stop edge CSVT above them, and the carbody sits MC g / (4 KCENV) lower.
  EXPECT_NEAR(r.q[m.dof("sideframe_left_lead.vertical")], zw, 1e-12);
  const double zb = zw - L.CSVT, zc = zb - L.MC * L.g / (4.0 * L.KCENV);
  EXPECT_NEAR(r.q[m.dof("bolster_lead.vertical")], zb, 1e-12);
  EXPECT_NEAR(r.q[m.dof("bolster_trailing.vertical")], zb, 1e-12);
  EXPECT_NEAR(r.q[m.dof("carbody.vertical")], zc, 1e-12);
  // The four vertical wedges carry what the nest spring cannot below the stop.
  ASSERT_EQ(r.held.size(), 4u);
  for (const auto& h : r.held) {
    EXPECT_NEAR(h.friction_force, (L.MC + 2 * L.MB) * L.g / 4.0 - L.KSUSV * L.CSVT, 1e-6) << h.clearance_element;
    EXPECT_EQ(h.capacity, 55000.0);
  }
  // No gravity on the bending mode: its rest value is only the round-off of
  // cos(pi/2) = 6e-17 times the centreplate loads over STIFF (~1e-17 m).
  EXPECT_LT(std::abs(r.q[m.dof("carbody.bending")]), 1e-12);
  // Left/right symmetric: no roll, no lateral, equal sidebearer clearances (open).
  for (const char* d : {"carbody.roll", "carbody.lateral", "carbody.pitch", "carbody.torsion", "bolster_lead.roll",
                        "bolster_lead.lateral", "wheelset_front_lead.roll"})
    EXPECT_LT(std::abs(r.q[m.dof(d)]), 1e-12) << d;
  const ConnectorRest& sr = row(r, "sidebearer_right_lead");
  const ConnectorRest& sl = row(r, "sidebearer_left_lead");
  EXPECT_FALSE(sr.in_contact);
  EXPECT_NEAR(sr.clearance, sl.clearance, 1e-12);
  // Sidebearers and centreplates share the plane z = 0.72: the gap closes by the centreplate compression.
  EXPECT_NEAR(sr.clearance, 0.0065 - L.MC * L.g / (4.0 * L.KCENV), 1e-12);
  EXPECT_NEAR(row(r, "centreplate_right_lead", "vertical").force, L.MC * L.g / 4.0, 1e-6);
}

TEST(StaticEquilibrium, ListingCarAgainstTheReferenceSettledStateAndY0) {
  // The reference run on level track (docs/term-listing.md) stops at ZC -0.06588,
  // ZB -0.05981, ZS -0.01012, ZW -0.00712 (5 digits). Two known differences:
  // its sideframes keep Y0's 3 mm offset below the wheelsets (a kinematic tie
  // integrates accelerations only), ours follow T q exactly; and its wedges
  // stopped the nest at 49.69 mm instead of the 50 mm edge. Removing both, the
  // positions must agree to the table's rounding (1e-5 m).
  const Model m = test::shipped("listing_car.toml");
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  const double ref_zc = -0.06588, ref_zb = -0.05981, ref_zs = -0.01012, ref_zw = -0.00712;
  const double offset = ref_zs - ref_zw;           // -0.003: Y0's sideframe offset
  const double nest_ref = ref_zs - ref_zb;         // 0.04969: where its wedges stopped
  const double shift = -offset - (0.05 - nest_ref);  // ours minus reference, bolster and carbody (+2.69 mm)
  EXPECT_NEAR(r.q[m.dof("wheelset_front_lead.vertical")], ref_zw, 1e-5);
  EXPECT_NEAR(r.q[m.dof("bolster_lead.vertical")] - shift, ref_zb, 1e-5);
  EXPECT_NEAR(r.q[m.dof("carbody.vertical")] - shift, ref_zc, 1e-5);
  EXPECT_NEAR(r.q[m.dof("carbody.vertical")] - r.q[m.dof("bolster_lead.vertical")], ref_zc - ref_zb, 1e-5);
  // Y0 (the file's [initial_state]) is not the rest: carbody bending 10 mm, wheelsets 0.9 mm high.
  EXPECT_NEAR(m.q0[m.dof("carbody.bending")] - r.q[m.dof("carbody.bending")], -0.01, 1e-12);
  EXPECT_NEAR(m.q0[m.dof("wheelset_front_lead.vertical")] - r.q[m.dof("wheelset_front_lead.vertical")], -0.00088, 1e-5);
}

TEST(StaticEquilibrium, ExactAndListingNumericsHaveTheSameRest) {
  // Statics do not depend on how the mass is treated (the lag is cleared).
  const EquilibriumResult a = static_equilibrium(test::shipped("listing_car.toml", "listing"));
  const EquilibriumResult b = static_equilibrium(test::shipped("listing_car.toml", "exact"));
  ASSERT_TRUE(a.found && b.found);
  for (size_t k = 0; k < a.q.size(); ++k) EXPECT_NEAR(a.q[k], b.q[k], 1e-13) << k;
}

TEST(StaticEquilibrium, ACarWithItsCompiledKernelAttachedRestsWhereTheGenericOneDoes) {
  // The solver edits its copy's parameters (locked wedges, contacts off), which
  // a compiled kernel bakes in; it must evaluate with the generic kernel. The
  // two kernels are bit-identical on the same parameters, so the rests are equal.
  Model generic = test::shipped("listing_car.toml", "listing");
  Model compiled = generic;
  std::string why;
  ASSERT_TRUE(attach_compiled_kernel(compiled, &why)) << why;
  const EquilibriumResult a = static_equilibrium(generic), b = static_equilibrium(compiled);
  ASSERT_TRUE(a.found && b.found) << b.status;
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.slip, b.slip);
}

TEST(StaticEquilibrium, Table4AndTable3CarsHaveNoRestShortOfTheStopsAndSayWhy) {
  // Each nest needs (MC + 2 MB) g / 4 = 231 kN; the spring gives 196.5 kN at the
  // 50 mm edge, so the wedge would carry 34.5 kN, above 22 kN (Table 4) and 9 kN (Table 3).
  for (const char* file : {"table4_car.toml", "table3_car.toml"}) {
    const EquilibriumResult r = static_equilibrium(test::shipped(file));
    EXPECT_FALSE(r.found) << file;
    EXPECT_NE(r.status.find("friction cannot hold 'bottoming_"), std::string::npos) << file << ": " << r.status;
    std::printf("%s: %s\n", file, r.status.c_str());
  }
}

/// The same bits, -0.0 and NaN payloads included.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Finite values of every kind the solver meets: zeros of both signs, tiny, huge, negative.
Eigen::VectorXd awkward_values(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x(n);
  for (int j = 0; j < n; ++j) {
    const int kind = static_cast<int>(rng() % 5);
    x[j] = kind == 0 ? 0.0 : kind == 1 ? -0.0 : kind == 2 ? u(rng) * 1e-300 : kind == 3 ? u(rng) * 1e300 : u(rng);
  }
  return x;
}

TEST(ForceEvaluation, FullPositionsHaveTheBitsOfEigensProduct) {
  // ForceEvaluation::full sums T's nonzero entries only; Eigen's product, which
  // the solver ran before, sums every column from +0.0. Same bits, zeros' signs too.
  std::mt19937_64 rng(26);
  for (const char* file : {"listing_car.toml", "hopper_3d.toml", "two_car_consist.toml", "wheelset_sprung.toml"}) {
    const ForceEvaluation ev(test::shipped(file));
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd qi = trial == 0 ? Eigen::VectorXd::Zero(ev.model.ni) : awkward_values(ev.model.ni, rng);
      const Eigen::VectorXd mine = ev.full(qi), eigen = ev.model.T * qi;
      for (int k = 0; k < ev.model.nq; ++k) ASSERT_TRUE(same_bits(mine[k], eigen[k])) << file << " row " << k;
    }
    Eigen::VectorXd bad = Eigen::VectorXd::Ones(ev.model.ni);
    bad[0] = std::numeric_limits<double>::infinity();  // not finite: Eigen's own product (0 * inf is NaN)
    const Eigen::VectorXd mine = ev.full(bad), eigen = ev.model.T * bad;
    for (int k = 0; k < ev.model.nq; ++k) EXPECT_EQ(std::isnan(mine[k]), std::isnan(eigen[k])) << file << " row " << k;
  }
}

TEST(ForceEvaluation, ItsGeneralisedForcesHaveTheBitsOfTheWholeDerivative) {
  // forces() runs the generic kernel's steps up to its last Q_i sum only; Q_i
  // and the connector forces must be those of the whole derivative.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (const char* file : {"listing_car.toml", "hopper_3d.toml"}) {
    for (const char* numerics : {"listing", "exact"}) {
      ForceEvaluation ev(test::shipped(file, numerics));
      ASSERT_GT(generalised_force_steps(ev.model.kernel.derivative), 0u);
      for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd qi(ev.model.ni), qdi(ev.model.ni);
        for (int j = 0; j < ev.model.ni; ++j) qi[j] = u(rng), qdi[j] = 10.0 * u(rng);
        const Eigen::VectorXd Q = ev.forces(qi, qdi);
        const std::vector<double> slip = ev.data.slip;
        Data whole(ev.model);
        whole.slip = slip;
        std::vector<double> y(2 * ev.model.nq), ydot(2 * ev.model.nq);
        const Eigen::VectorXd q = ev.model.T * qi, qd = ev.model.T * qdi;
        for (int k = 0; k < ev.model.nq; ++k) y[k] = q[k], y[ev.model.nq + k] = qd[k];
        derivative(ev.model, whole, y.data(), ydot.data());
        for (int j = 0; j < ev.model.ni; ++j)
          ASSERT_TRUE(same_bits(Q[j], whole.Qi[j])) << file << " " << numerics << " Q_" << j;
        const auto &mine = ev.data.force.all(), &theirs = whole.force.all();
        ASSERT_EQ(mine.size(), theirs.size());
        for (size_t r = 0; r < mine.size(); ++r) ASSERT_TRUE(same_bits(mine[r], theirs[r])) << file << " force row " << r;
      }
    }
  }
}

TEST(EquilibriumCache, AnEqualCarIsAnsweredFromTheCacheWithTheSolvesBits) {
  const Model a = test::shipped("listing_car.toml");
  const EquilibriumResult first = static_equilibrium(a);
  const long hits = equilibrium_cache_hits();
  const Model copy = a;  // another object, the same values: a sweep's next seed
  const EquilibriumResult again = static_equilibrium(copy);
  EXPECT_EQ(equilibrium_cache_hits(), hits + 1);
  EXPECT_EQ(again.status, first.status);
  EXPECT_EQ(again.iterations, first.iterations);
  ASSERT_EQ(again.q.size(), first.q.size());
  for (size_t k = 0; k < first.q.size(); ++k) EXPECT_TRUE(same_bits(again.q[k], first.q[k])) << k;
  EXPECT_EQ(again.slip, first.slip);
  ASSERT_EQ(again.connectors.size(), first.connectors.size());
  for (size_t c = 0; c < first.connectors.size(); ++c) EXPECT_TRUE(same_bits(again.connectors[c].force, first.connectors[c].force));
}

TEST(EquilibriumCache, AnyChangeOfTheCarOrTheOptionsIsAnotherKey) {
  const Model a = test::shipped("listing_car.toml");
  const std::string key = equilibrium_key(a, {});
  Model b = a;  // one spring's stiffness one ulp stiffer: another car
  ConnectorBatch& springs = b.batches[static_cast<int>(ConnectorType::linear_spring)];
  ASSERT_GT(springs.count, 0);
  springs.params[0] = std::nextafter(springs.params[0], 1e300);
  EXPECT_NE(equilibrium_key(b, {}), key);
  Model named = a;
  named.batches[static_cast<int>(ConnectorType::linear_spring)].names[0] += "x";  // the result carries names
  EXPECT_NE(equilibrium_key(named, {}), key);
  Model signed_zero = a;  // -0.0 is not +0.0: keys compare bits, not values
  signed_zero.gravity_force[0] = signed_zero.gravity_force[0] == 0.0 ? -0.0 : -signed_zero.gravity_force[0];
  EXPECT_NE(equilibrium_key(signed_zero, {}), key);
  EquilibriumOptions o;
  o.pin_inside = 1e-12;
  EXPECT_NE(equilibrium_key(a, o), key);
  EquilibriumOptions rails;
  rails.rail_z.assign(a.rail_channels, 0.0);
  EXPECT_NE(equilibrium_key(a, rails), key);
  EquilibriumOptions nearby;  // curving's Newton from a converged state (curvhold)
  nearby.from_nearby_state = true;
  EXPECT_NE(equilibrium_key(a, nearby), key);
  EquilibriumOptions bounded = nearby;  // its Newton steps bounded (curving --max-step)
  bounded.max_step = 2e-3;
  EXPECT_NE(equilibrium_key(a, bounded), equilibrium_key(a, nearby));
  EXPECT_EQ(equilibrium_key(Model(a), {}), key);
}

TEST(EquilibriumCache, ACarOnTrackGeometryIsSolvedEveryTime) {
  // The key names a geometry by its address, which a later geometry may reuse.
  Model a = test::shipped("listing_car.toml");
  a.track_geometry = std::make_shared<const TrackGeometry>(TrackGeometry::from_segments({TrackSegment{TrackSegment::Kind::tangent, 100.0}}));
  const EquilibriumResult first = static_equilibrium(a);
  const long hits = equilibrium_cache_hits();
  const EquilibriumResult again = static_equilibrium(a);
  EXPECT_EQ(equilibrium_cache_hits(), hits);
  EXPECT_EQ(again.status, first.status);
}

TEST(EquilibriumCache, TheKeyNamesEveryFieldOfTheModelAndTheOptions) {
  // equilibrium_key.cpp writes every field of Model and EquilibriumOptions (and,
  // for the rests kept across processes, of EquilibriumResult). A
  // field added to either changes its size: add it to the key (a field the rest
  // does not depend on too: leaving one out needs a reason there), then this size.
  // The sizes are those of x86-64 with libstdc++ (CI's); elsewhere the check is skipped.
#if !(defined(__x86_64__) && defined(__GLIBCXX__))
  GTEST_SKIP() << "sizes recorded for x86-64 with libstdc++";
#endif
  // Model's connector batches are one per type and the key writes every batch
  // (its loop over m.batches), so a new connector type grows Model without a
  // new field: the size checked is the rest of Model.
  EXPECT_EQ(sizeof(Model) - sizeof(Model::batches), 1584u)
      << "Model has changed: add its new field to equilibrium_key (core/analysis/equilibrium_key.cpp)";
  EXPECT_EQ(sizeof(EquilibriumOptions), 128u)
      << "EquilibriumOptions has changed: add its new field to equilibrium_key (core/analysis/equilibrium_key.cpp)";
  // The rests kept across processes (RestCache.*) are every field of the result.
  EXPECT_EQ(sizeof(EquilibriumResult), 184u)
      << "EquilibriumResult has changed: add its new field to equilibrium_result_bytes and its reader "
         "(core/analysis/equilibrium_key.cpp)";
  EXPECT_EQ(sizeof(ConnectorRest), 144u) << "ConnectorRest has changed: add its new field to equilibrium_result_bytes";
  EXPECT_EQ(sizeof(HeldElement), 80u) << "HeldElement has changed: add its new field to equilibrium_result_bytes";
}

}  // namespace
}  // namespace railcar
