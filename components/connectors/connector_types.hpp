// The built-in connector types as data, derived from the one list
// (connector_list.hpp): the ConnectorType enum and, per type, what the
// assembler, the analyses and the code generator need to know, read from the
// law's own declarations (connector_law.hpp). No per-type switch anywhere else.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "components/connectors/connector_list.hpp"
#include "components/connectors/declared_meaning.hpp"
#include "railcar/parameter_spec.hpp"

namespace railcar {

#define RAILCAR_ENUM_ONE(name, Law) name,
/// Connector types known to the force kernel; each has one batch (one loop).
enum class ConnectorType : int { RAILCAR_CONNECTOR_TYPES(RAILCAR_ENUM_ONE) count };
#undef RAILCAR_ENUM_ONE
static_assert(static_cast<int>(ConnectorType::count) == kConnectorTypeCount);

/// One type's declarations, as the law struct states them.
struct ConnectorTypeInfo {
  ConnectorType type;
  const char* name;         // TOML type
  const char* law;          // the law struct, as the generated kernel calls it ("railcar::LinearSpring")
  const ComponentSchema& (*schema)();
  int rows = 1;
  bool reads_position = true, reads_rate = false, uses_rail = false, gated = false, has_clearance_edge = false,
       default_channel = false;
  bool uses_lateral_rail = false;  // reads its axle's lateral rail channels (LawInput::rail_y)
  int memory_slots = 0;
  int speed_slot = -1;                      // p[speed_slot] is the running speed V (-1: none)
  bool lane_ready = false;                  // evaluate is generic over the value type (lane kernel vectors)
  int curve_slot = -1;                      // p[curve_slot..+2]: the track's curvature, offset, heading (-1: none)
  bool truck_warp = false;                  // its row is a truck's warp (bolster a, sideframe b): `railcar curving`
  int rail_side_slot = -1;                  // p[rail_side_slot] = +1 on the left rail, -1 on the right (-1: none)
  bool whole_wheel = false;                 // carries its wheel's whole contact: no other wheel/rail law on that wheel
  std::vector<std::string> keys = {};       // schema keys in the order the law reads p[]
  int stored = 0;                           // doubles per instance (keys, then derived)
  std::vector<std::string> row_names = {};  // "" for a one-row law
  std::vector<RowAxis> row_axes = {};       // a several-row law's axes; empty for a one-row law (its direction)
  MetricRole metric_role = MetricRole::none;
  ReportGroup report_group = ReportGroup::none;
  const char* (*linearisation_note)(const LinearisationChoice&) = nullptr;
  int (*mode)(const std::map<std::string, std::string>& words) = nullptr;
  void (*derive)(double* p) = nullptr;
  /// A law whose parameters hold tables computed from files when the car is
  /// assembled (the profile contact law): fills them after derive(), returns ""
  /// or what is wrong with the input; nullptr for every other law.
  std::string (*tabulate)(double* p, const ParameterValues& values) = nullptr;
  LawTangent (*tangent)(const double* p, int mode, int row) = nullptr;
  LawGap (*rest_gap)(const double* p, int mode, int row, double d, double f) = nullptr;
  double (*pin_edge)(const double* p, int mode, double d) = nullptr;
  void (*open)(double* p) = nullptr;
  /// The law's describing function (describing_function.hpp); nullptr: the law declares none
  /// and --amplitude linearises it about rest.
  LawDescribing (*describe)(const double* p, int mode, int row, const double* rest, double amplitude,
                            double omega) = nullptr;
  bool (*integrated)(int mode) = nullptr;
  /// The instance of this mode reads its wheels' loads (connector_law.hpp, LawInput::load).
  bool (*reads_wheel_loads)(int mode) = nullptr;
  /// A lateral wheel/rail law's two wheels at one state (connector_law.hpp
  /// WheelPairForces; the derailment quotients); nullptr: the law declares none.
  WheelPairForces (*wheels)(const double* p, int mode, const LawInput<2>& in) = nullptr;
  /// The same law's wheels past its contact table (WheelPairForces::beyond_table)
  /// without its forces, cheap enough for every step; nullptr: the law declares
  /// none (no table: its wheels are never past one).
  void (*beyond_table)(const double* p, int mode, const LawInput<2>& in, bool out[2]) = nullptr;
  /// A law that carries one wheel whole (connector_law.hpp WheelSideForces):
  /// that wheel at one state, and whether it stands past the law's table; the
  /// machinery pairs the two wheels of an axle. nullptr: the law declares none.
  WheelSideForces (*wheel_side)(const double* p, int mode, const LawInput<4>& in) = nullptr;
  bool (*wheel_beyond_table)(const double* p, int mode, const LawInput<4>& in) = nullptr;
  // Friction laws (memory_slots == 1) only; nullptr otherwise.
  double (*memory_for_force)(const double* p, double d, double F) = nullptr;
  double (*force_of_memory)(const double* p, double d, double s) = nullptr;
  double (*capacity)(const double* p, double d) = nullptr;
  void (*hold)(double* p) = nullptr;
  double (*project_memory)(const double* p, double d, double s) = nullptr;
};

/// Every type, in list order (index = ConnectorType).
const std::vector<ConnectorTypeInfo>& connector_types();
inline const ConnectorTypeInfo& connector_info(ConnectorType t) { return connector_types()[static_cast<int>(t)]; }

}  // namespace railcar
