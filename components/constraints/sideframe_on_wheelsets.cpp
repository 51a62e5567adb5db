#include "components/constraints/sideframe_on_wheelsets.hpp"

#include <cmath>

namespace railcar {

const ComponentSchema& sideframe_on_wheelsets_schema() {
  static const ComponentSchema s{
      "sideframe_on_wheelsets",
      ComponentKind::constraint,
      "Ties a sideframe kinematically to its wheelsets (listing V(26)..V(40)): the sideframe points "
      "over the axles move with the wheelset points below them; the sideframe DOFs are removed "
      "(q_full = T q). Two wheelsets: exactly (the listing); three: the least-squares line through the "
      "pedestal points, equal load sharing (docs/model.md). Keys: sideframe, wheelsets = [front, rear] "
      "or [front, middle, rear].",
      {}};
  return s;
}

ConstraintRows sideframe_on_wheelsets(const PlacedBody& sideframe, const std::vector<PlacedBody>& wheelsets, int nq) {
  ConstraintRows out;
  const BodyModel& sf = *sideframe.model;
  const int nw = static_cast<int>(wheelsets.size()), ns = sf.size();
  if (nw < 2) {
    out.error = "expected 2 or more wheelsets, got " + std::to_string(nw);
    return out;
  }
  // Pedestal points: over each axle, at the sideframe's y and z. The sideframe's
  // vertical rows there must equal the wheelsets' (listing V(26), V(34)).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nw, ns);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nw, nq);
  for (int r = 0; r < nw; ++r) {
    const PlacedBody& w = wheelsets[r];
    const Eigen::Vector3d p(w.model->origin.x(), sf.origin.y(), sf.origin.z());
    const PointKinematics ks = sf.point(p), kw = w.model->point(p);
    for (size_t k = 0; k < ks.vertical.dof.size(); ++k) A(r, ks.vertical.dof[k]) += ks.vertical.coeff[k];
    for (size_t k = 0; k < kw.vertical.dof.size(); ++k) B(r, w.start + kw.vertical.dof[k]) += kw.vertical.coeff[k];
  }
  Eigen::MatrixXd T;  // ns x nq
  if (nw == 2 && ns == 2) {
    // The listing's two-axle truck: a square 2 x 2 system, inverted in closed form.
    const Eigen::Matrix2d A2 = A;
    if (std::abs(A2.determinant()) < 1e-9) {
      out.error = "the pedestal points do not determine the sideframe (wheelsets at the same x, or a body "
                  "without the vertical and pitch of a sideframe)";
      return out;
    }
    T = A2.inverse() * B;
  } else {
    // Least squares through the pedestal points (normal equations; A^T A is
    // small, ns x ns, and well conditioned for distinct axles).
    const Eigen::MatrixXd N = A.transpose() * A;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(N);
    if (lu.rank() < ns) {
      out.error = "the pedestal points over the " + std::to_string(nw) + " wheelsets do not determine the " +
                  std::to_string(ns) + " DOFs of the sideframe (vertical and pitch need two axles at different x)";
      return out;
    }
    T = lu.solve(Eigen::MatrixXd(A.transpose() * B));
  }
  for (int r = 0; r < ns; ++r) {
    std::map<int, double> row;
    for (int k = 0; k < nq; ++k)
      if (T(r, k) != 0.0) row[k] = T(r, k);
    out.rows.push_back(std::move(row));
  }
  return out;
}

}  // namespace railcar
