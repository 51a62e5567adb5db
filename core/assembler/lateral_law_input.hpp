// A wheel/rail law's input outside the kernels, in one place: its rows'
// coordinates from the state, its rail and the track under its axle from Data, as
// the kernels give them (core/kernel/force_kernel.cpp, whose loop and the
// generated kernel keep their own inlined form). The wheels' forces
// (wheel_forces.cpp law_wheels: the derailment quotients, the curving report)
// and the wheel history channels (core/plotting/history_channels.cpp) call it,
// so a new input of the laws (the rails' lateral channels, a run's curve under
// the axle) is added here once.
#pragma once

#include <cstddef>

#include "components/connectors/connector_law.hpp"
#include "core/assembler/model.hpp"

namespace railcar {

/// One row's coordinate: d = sum coeff[k] * q[dof[k]] (CoordinateTable's terms, or a copy of them).
struct CoordinateTerms {
  const int* dof;
  const double* coeff;
  size_t count;
};

/// The input of a law of R rows at y = [q, qd] (nq positions), as the kernels
/// give it: each row's coordinate and rate from its terms, summed in their
/// order (bit for bit CoordinateTable::value); where d is given, row 0 against
/// its rail's vertical input (vertical_rail: ConnectorBatch::rail, -1 for a law
/// without uses_rail) and the axle's lateral rail channels (lateral_rail: its
/// right channel, -1 off the rails) and its track curve on a run on track
/// geometry (Data::track_curve). With loads (ConnectorBatch::loads: a law that
/// reads its wheels' loads) and d, its wheels' loads from d's stored forces,
/// which are those of the state the kernel last evaluated (as the wheels'
/// vertical forces of wheel_forces.cpp).
template <int R>
LawInput<R> law_input(const CoordinateTerms (&rows)[R], const double* y, size_t nq, const Data* d, int vertical_rail,
                      int lateral_rail, const int* loads = nullptr) {
  LawInput<R> in{};
  for (int r = 0; r < R; ++r) {
    in.x[r] = in.v[r] = 0.0;
    for (size_t k = 0; k < rows[r].count; ++k) {
      in.x[r] += rows[r].coeff[k] * y[static_cast<size_t>(rows[r].dof[k])];
      in.v[r] += rows[r].coeff[k] * y[nq + static_cast<size_t>(rows[r].dof[k])];
    }
  }
  if (d != nullptr && vertical_rail >= 0 && !d->rail_z.empty()) {  // as the kernels: rail + coordinate
    in.x[0] = d->rail_z[static_cast<size_t>(vertical_rail)] + in.x[0];
    in.v[0] = d->rail_zd[static_cast<size_t>(vertical_rail)] + in.v[0];
  }
  if (d != nullptr && loads != nullptr)
    for (int s = 0; s < 2; ++s)
      in.load[s] = d->force[static_cast<size_t>(loads[2 * s])][static_cast<size_t>(loads[2 * s + 1])];
  if (d == nullptr || lateral_rail < 0 || d->rail_y.empty()) return in;
  const size_t a = static_cast<size_t>(lateral_rail);
  in.rail_y[0] = d->rail_y[a], in.rail_y[1] = d->rail_y[a + 1];
  in.rail_yd[0] = d->rail_yd[a], in.rail_yd[1] = d->rail_yd[a + 1];
  if (!d->track_curve.empty())
    for (size_t k = 0; k < 4; ++k) in.curve[k] = d->track_curve[2 * a + k];
  return in;
}

/// The input of a two-row lateral law (no vertical rail: the wheelset laws).
inline LawInput<2> lateral_law_input(const CoordinateTerms (&rows)[2], const double* y, size_t nq, const Data* d,
                                     int rail, const int* loads = nullptr) {
  return law_input<2>(rows, y, nq, d, -1, rail, loads);
}

/// The terms of coordinate c of m.
inline CoordinateTerms coordinate_terms(const Model& m, int c) {
  const size_t s = static_cast<size_t>(m.coords.start[static_cast<size_t>(c)]);
  const size_t e = static_cast<size_t>(m.coords.start[static_cast<size_t>(c) + 1]);
  return {m.coords.dof.data() + s, m.coords.coeff.data() + s, e - s};
}

}  // namespace railcar
