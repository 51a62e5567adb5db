// The sideframe tie (listing V(26)..V(40)): a sideframe resting on the axle
// boxes of its wheelsets moves with them, so its DOFs are not free but
// functions of the wheelsets' (q_full = T q_indep). The pedestal point over
// axle i is (x_i, y_sf, z_sf): x of wheelset i, the sideframe's y and z. There
// the sideframe's vertical displacement must equal the wheelset's,
//
//   A q_sf = B q_w,  A (n_w x n_sf) = sideframe vertical rows, B = wheelset rows.
//
// Two wheelsets: A is square (vertical, pitch), q_sf = A^-1 B exactly as the
// listing's V(26), V(34) (the listing port's arithmetic, bit for bit).
// Three or more: a rigid sideframe on three pedestals is over-determined; it
// takes the least-squares line through the pedestal points,
//   q_sf = (A^T A)^-1 A^T B,
// which is the rest of a light sideframe on equal stiff pedestal springs
// (minimum of sum k (A q_sf - B q_w)_i^2 / 2): in the kinematic limit the axles
// share a load at the sideframe centre equally (docs/model.md, "Sideframe tie").
#pragma once

#include <map>
#include <string>
#include <vector>

#include "components/bodies/body_model.hpp"
#include "components/schema/parameter_spec.hpp"

namespace railcar {

const ComponentSchema& sideframe_on_wheelsets_schema();

/// A body of the assembly: its model and the index of its first DOF in the full list.
struct PlacedBody {
  const BodyModel* model;
  int start;
};

struct ConstraintRows {
  /// rows[k]: the sideframe's local DOF k as coefficients on full DOFs (of the wheelsets).
  std::vector<std::map<int, double>> rows;
  std::string error;  // empty if the tie is well posed
};

/// The rows of T for `sideframe` tied to `wheelsets` (2 or more), over `nq` full DOFs.
ConstraintRows sideframe_on_wheelsets(const PlacedBody& sideframe, const std::vector<PlacedBody>& wheelsets, int nq);

}  // namespace railcar
