// The columns history.csv can hold (docs/cli.md): every state (DOF positions
// `<dof>` and rates `<dof>.rate`), the rail inputs `rail.<axle>.<right|left>`
// (axles numbered from the front, 1-based), and every connector force
// `force.<connector>` (a centreplate has `.vertical` and `.lateral` rows; plugin
// connectors too). Forces are the step's last evaluation, as the listing printed
// them, with the sign rule of docs/assembly-format.md (+F on body a).
#pragma once

#include <string>
#include <vector>

#include "core/assembler/model.hpp"

namespace railcar {

struct HistoryChannel {
  enum class Source { state, rail, force, plugin_force };
  std::string name, unit;
  Source source = Source::state;
  int type = 0;   // force: the ConnectorType batch
  int index = 0;  // into y, Data::rail_z, Data::force[type] or Data::plugin_force
  double value(const std::vector<double>& y, const Data& d) const;
};

/// The unit of a DOF by its name: "rad" for pitch, roll and torsion, else "m"
/// (history columns and `plot`'s axis labels).
std::string dof_unit(const std::string& dof);

/// Every channel of the model, in the order above.
std::vector<HistoryChannel> all_history_channels(const Model& m);

/// The default columns (those history.csv had before --channels): the states,
/// then the wheel/rail contact forces, then the sidebearer forces.
std::vector<HistoryChannel> default_history_channels(const Model& m);

/// The channels matching any of the glob patterns (`*`, `?`, `[...]`), in model
/// order; empty `patterns` gives the defaults. Throws BadInput naming a pattern
/// that matches nothing (a typo would otherwise drop a column silently).
std::vector<HistoryChannel> select_history_channels(const Model& m, const std::vector<std::string>& patterns);

}  // namespace railcar
