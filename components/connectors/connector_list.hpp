// The one list of built-in connector types. Everything per type is derived
// from it: the ConnectorType enum, the registry, the generic kernel's loops,
// the generated kernel's calls and the analyses' tables. Adding a type is one
// law header (see connector_law.hpp) and its line here, plus its tests
// (docs/contributing.md).
//
// The order is the kernel's evaluation order: each coordinate's force sum adds
// the connectors in this order, so it is part of the listing's round-off
// (append new types at the end).
#pragma once

#include "components/connectors/articulation.hpp"
#include "components/connectors/bump_stop.hpp"
#include "components/connectors/centreplate.hpp"
#include "components/connectors/centreplate_yaw_friction.hpp"
#include "components/connectors/clearance_spring.hpp"
#include "components/connectors/constant_contact_sidebearer.hpp"
#include "components/connectors/control_spring_wedge.hpp"
#include "components/connectors/coupler.hpp"
#include "components/connectors/frame_brace.hpp"
#include "components/connectors/lateral_yaw_spring.hpp"
#include "components/connectors/linear_spring.hpp"
#include "components/connectors/pedestal_adapter.hpp"
#include "components/connectors/sidebearer.hpp"
#include "components/connectors/sidebearer_yaw_friction.hpp"
#include "components/connectors/slider_friction.hpp"
#include "components/connectors/spring_nest_shear.hpp"
#include "components/connectors/stucki_damper.hpp"
#include "components/connectors/variable_friction_wedge.hpp"
#include "components/connectors/viscous_damper.hpp"
#include "components/connectors/warp_stop.hpp"
#include "components/connectors/wedge_warp.hpp"
#include "components/connectors/wheel_rail_contact.hpp"
#include "components/connectors/wheel_rail_creep.hpp"
#include "components/connectors/wheel_rail_elastic.hpp"
#include "components/connectors/wheel_rail_profile.hpp"

// X(enum name, law struct)
#define RAILCAR_CONNECTOR_TYPES(X)                             \
  X(linear_spring, LinearSpring)                               \
  X(viscous_damper, ViscousDamper)                             \
  X(clearance_spring, ClearanceSpring)                         \
  X(slider_friction, SliderFriction)                           \
  X(stucki_damper, StuckiDamper)                               \
  X(wheel_rail_contact, WheelRailContact)                      \
  X(centreplate, Centreplate)                                  \
  X(sidebearer, Sidebearer)                                    \
  X(constant_contact_sidebearer, ConstantContactSidebearer)    \
  X(variable_friction_wedge, VariableFrictionWedge)            \
  X(bump_stop, BumpStop)                                       \
  X(articulation, Articulation)                                 \
  X(coupler, Coupler)                                          \
  X(wheel_rail_creep, WheelRailCreep)                          \
  X(lateral_yaw_spring, LateralYawSpring)                      \
  X(wheel_rail_profile, WheelRailProfile)                      \
  X(pedestal_adapter, PedestalAdapter)                         \
  X(spring_nest_shear, SpringNestShear)                        \
  X(wedge_warp, WedgeWarp)                                     \
  X(centreplate_yaw_friction, CentreplateYawFriction)          \
  X(sidebearer_yaw_friction, SidebearerYawFriction)            \
  X(frame_brace, FrameBrace)                                   \
  X(control_spring_wedge, ControlSpringWedgeVertical)          \
  X(control_spring_wedge_lateral, ControlSpringWedgeLateral)   \
  X(control_spring_wedge_warp, ControlSpringWedgeWarp)     \
  X(warp_stop, WarpStop)                                       \
  X(wheel_rail_elastic, WheelRailElastic)

namespace railcar {
#define RAILCAR_COUNT_ONE(name, Law) +1
inline constexpr int kConnectorTypeCount = 0 RAILCAR_CONNECTOR_TYPES(RAILCAR_COUNT_ONE);
#undef RAILCAR_COUNT_ONE
}  // namespace railcar
