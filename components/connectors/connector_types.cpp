#include "components/connectors/connector_types.hpp"

namespace railcar {

namespace {

template <class Law>
ConnectorTypeInfo info_of(ConnectorType t, const char* law) {
  ConnectorTypeInfo i{t, Law::name, law, &Law::schema};
  i.rows = Law::rows;
  i.reads_position = Law::reads_position;
  i.reads_rate = Law::reads_rate;
  i.uses_rail = Law::uses_rail;
  i.uses_lateral_rail = Law::uses_lateral_rail;
  i.gated = Law::gated;
  if constexpr (requires { Law::has_clearance_edge; }) i.has_clearance_edge = Law::has_clearance_edge;
  else i.has_clearance_edge = false;
  i.default_channel = Law::default_channel;
  i.memory_slots = Law::memory_slots;
  i.speed_slot = Law::speed_slot;
  i.lane_ready = Law::lane_ready;
  static_assert(Law::speed_slot < Law::stored, "the speed slot is one of the law's stored doubles");
  if constexpr (requires { Law::curve_slot; }) {
    i.curve_slot = Law::curve_slot;
    static_assert(Law::curve_slot + 3 <= Law::stored, "the curve's three slots are among the law's stored doubles");
  }
  if constexpr (requires { Law::truck_warp; }) i.truck_warp = Law::truck_warp;
  if constexpr (requires { Law::rail_side_slot; }) {
    static_assert(Law::uses_rail && Law::rail_side_slot < Law::stored, "the side slot is a rail law's stored double");
    i.rail_side_slot = Law::rail_side_slot;
  }
  if constexpr (requires { Law::whole_wheel; }) i.whole_wheel = Law::whole_wheel;
  for (const char* k : Law::keys) i.keys.push_back(k);
  i.stored = Law::stored;
  if constexpr (requires { Law::row_names; }) {
    for (const char* r : Law::row_names) i.row_names.push_back(r);
  } else {
    i.row_names.assign(Law::rows, "");
  }
  if constexpr (requires { Law::row_axes; }) {
    for (RowAxis a : Law::row_axes) i.row_axes.push_back(a);
    static_assert(sizeof(Law::row_axes) / sizeof(Law::row_axes[0]) == static_cast<size_t>(Law::rows));
  } else if constexpr (Law::rows == 2) {
    i.row_axes = {RowAxis::vertical, RowAxis::lateral};
  }
  i.metric_role = Law::metric_role;
  i.report_group = Law::report_group;
  i.linearisation_note = &Law::linearisation_note;
  if constexpr (requires(const std::map<std::string, std::string>& w) { Law::mode(w); }) i.mode = &Law::mode;
  else i.mode = [](const std::map<std::string, std::string>&) { return 0; };
  i.derive = &Law::derive;
  if constexpr (requires(double* p, const ParameterValues& v) { Law::tabulate(p, v); }) i.tabulate = &Law::tabulate;
  else i.tabulate = nullptr;
  i.tangent = &Law::tangent;
  i.rest_gap = &Law::rest_gap;
  i.pin_edge = &Law::pin_edge;
  i.open = &Law::open;
  if constexpr (requires { &Law::describe; }) i.describe = &Law::describe;
  else i.describe = nullptr;
  i.integrated = &Law::integrated;
  i.reads_wheel_loads = &Law::reads_wheel_loads;
  if constexpr (requires { &Law::wheels; }) i.wheels = &Law::wheels;
  else i.wheels = nullptr;
  if constexpr (requires { &Law::beyond_table; }) i.beyond_table = &Law::beyond_table;
  else i.beyond_table = nullptr;
  if constexpr (requires { &Law::wheel_side; }) {
    static_assert(Law::rows == 4 && Law::whole_wheel, "a wheel_side law carries its wheel whole, in four rows");
    i.wheel_side = &Law::wheel_side;
    i.wheel_beyond_table = &Law::wheel_beyond_table;
  }
  if constexpr (Law::memory_slots > 0) {
    i.memory_for_force = &Law::memory_for_force;
    i.force_of_memory = &Law::force_of_memory;
    i.capacity = &Law::capacity;
    i.hold = &Law::hold;
    i.project_memory = &Law::project_memory;
  } else {
    i.memory_for_force = i.force_of_memory = nullptr;
    i.capacity = nullptr;
    i.hold = nullptr;
    i.project_memory = nullptr;
  }
  static_assert(sizeof(Law::keys) / sizeof(Law::keys[0]) <= static_cast<size_t>(Law::stored));
  static_assert(Law::memory_slots == 0 || Law::memory_slots == 1, "one friction memory per instance at most");
  return i;
}

}  // namespace

const std::vector<ConnectorTypeInfo>& connector_types() {
#define RAILCAR_INFO_ONE(name, Law) info_of<Law>(ConnectorType::name, "railcar::" #Law),
  static const std::vector<ConnectorTypeInfo> table = {RAILCAR_CONNECTOR_TYPES(RAILCAR_INFO_ONE)};
#undef RAILCAR_INFO_ONE
  return table;
}

}  // namespace railcar
