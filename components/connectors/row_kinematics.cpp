#include "components/connectors/row_kinematics.hpp"

#include <map>

namespace railcar {

RowAxis row_axis(const ConnectorTypeInfo& info, int row, const std::string& direction) {
  return info.rows == 1 ? direction_axis(direction) : info.row_axes[row];
}

AxisCoefficients along_row(const BodyModel& body, const Eigen::Vector3d& p, RowAxis axis) {
  if (axis != RowAxis::roll) {
    const PointKinematics k = body.point(p);
    return axis == RowAxis::lateral ? k.lateral : k.vertical;
  }
  const PointKinematics left = body.point(p + Eigen::Vector3d(0.0, 0.5, 0.0));
  const PointKinematics right = body.point(p - Eigen::Vector3d(0.0, 0.5, 0.0));
  std::map<int, double> sum;
  for (size_t k = 0; k < left.vertical.dof.size(); ++k) sum[left.vertical.dof[k]] += left.vertical.coeff[k];
  for (size_t k = 0; k < right.vertical.dof.size(); ++k) sum[right.vertical.dof[k]] -= right.vertical.coeff[k];
  AxisCoefficients c;
  for (const auto& [dof, v] : sum)
    if (v != 0.0) c.add(dof, v);
  return c;
}

const char* axis_word(RowAxis axis) {
  return axis == RowAxis::roll ? "roll" : axis == RowAxis::lateral ? "lateral" : "vertical";
}

}  // namespace railcar
