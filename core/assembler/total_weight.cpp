#include "core/assembler/total_weight.hpp"

namespace railcar {

double total_weight(const Model& m) {
  double w = 0.0;
  for (int k = 0; k < m.nq; ++k)
    if (m.dof_kinds[static_cast<size_t>(k)].is_translation(Axis::z)) w -= m.gravity_force[k];
  return w;
}

}  // namespace railcar
