#include "core/analysis/rest_start.hpp"

#include <stdexcept>

#include "core/analysis/static_equilibrium.hpp"

namespace railcar {

RestStart rest_initial_state(const Model& m, const std::vector<double>& rail_z) {
  // A bump stop held by friction at its edge is pinned 1e-12 m inside it: the
  // solver's d at the edge is exact to a few ulps (~1e-17 m), and the kernel's gate
  // d > clearance, summing d in another order, could see it closed by one ulp and
  // push with K*delta = 2.8 MN. 1e-12 m is 1e5 ulps; it moves the wedge's load by
  // K_SUSV x 1e-12 = 4e-6 N.
  EquilibriumOptions o;
  o.pin_inside = 1e-12;
  o.rail_z = rail_z;
  const EquilibriumResult r = static_equilibrium(m, o);
  if (!r.found) throw std::runtime_error("cannot start at rest: " + r.status);
  return {rest_state(m, r), r.slip, r.status};
}

Model model_at_start(const Model& m, const std::string& start, const std::vector<double>& rail_z) {
  if (start == "initial_state") return m;
  if (start != "rest") throw std::invalid_argument("start: expected rest or initial_state, got '" + start + "'");
  const RestStart rest = rest_initial_state(m, rail_z);
  Model out = m;
  out.q0 = Eigen::Map<const Eigen::VectorXd>(rest.y.data(), m.nq);
  out.slip0 = rest.slip;
  return out;
}

}  // namespace railcar
