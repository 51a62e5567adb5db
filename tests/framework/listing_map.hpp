// The listing's 28 position states (Y(1), Y(3), ..., Y(55)) as DOFs of the
// assembled car, with the sign that takes one to the other: the listing's
// pitch, roll, torsion, bolster roll, sideframe pitch and wheelset roll are
// positive front-up / right-side-up, the car frame's rotations are right-handed
// about +y / +x (docs/assembly-format.md), hence -1 there.
#pragma once

#include <array>
#include <string>

namespace railcar::testing {

struct ListingDof {
  int position_index;  // 0-based index of the position state in the listing's Y
  const char* dof;
  double sign;  // assembled = sign * listing
};

inline const std::array<ListingDof, 28>& listing_dofs() {
  static const std::array<ListingDof, 28> map = {{
      {0, "carbody.vertical", 1},
      {2, "carbody.lateral", 1},
      {4, "carbody.pitch", -1},
      {6, "carbody.roll", -1},
      {8, "carbody.bending", 1},
      {10, "carbody.torsion", -1},
      {12, "bolster_lead.vertical", 1},
      {14, "bolster_trailing.vertical", 1},
      {16, "bolster_lead.lateral", 1},
      {18, "bolster_trailing.lateral", 1},
      {20, "bolster_lead.roll", -1},
      {22, "bolster_trailing.roll", -1},
      {24, "sideframe_right_lead.vertical", 1},
      {26, "sideframe_left_lead.vertical", 1},
      {28, "sideframe_right_trailing.vertical", 1},
      {30, "sideframe_left_trailing.vertical", 1},
      {32, "sideframe_right_lead.pitch", -1},
      {34, "sideframe_left_lead.pitch", -1},
      {36, "sideframe_right_trailing.pitch", -1},
      {38, "sideframe_left_trailing.pitch", -1},
      {40, "wheelset_front_lead.vertical", 1},
      {42, "wheelset_rear_lead.vertical", 1},
      {44, "wheelset_front_trailing.vertical", 1},
      {46, "wheelset_rear_trailing.vertical", 1},
      {48, "wheelset_front_lead.roll", -1},
      {50, "wheelset_rear_lead.roll", -1},
      {52, "wheelset_front_trailing.roll", -1},
      {54, "wheelset_rear_trailing.roll", -1},
  }};
  return map;
}

inline std::string assembly_path(const std::string& file) { return std::string(RAILCAR_ASSEMBLIES_DIR) + "/" + file; }

}  // namespace railcar::testing
