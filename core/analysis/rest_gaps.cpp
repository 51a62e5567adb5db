#include "core/analysis/rest_gaps.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/analysis/static_equilibrium.hpp"

namespace railcar {

std::vector<std::string> rest_gap_sidebearers(const AssemblySpec& spec) {
  std::vector<std::string> names;
  for (const ComponentSpec& c : spec.connectors) {
    if (!c.entry) continue;  // the laws whose schema has the gap_at choice (the sidebearer's) carry the word
    const auto it = c.values.words.find("gap_at");
    if (it != c.values.words.end() && it->second == "rest") names.push_back(c.name);
  }
  return names;
}

void apply_rest_gaps(Model& m, const std::vector<std::string>& names) {
  if (names.empty()) return;
  auto named = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  Model open = m;
  for (ConnectorBatch& b : open.batches) {
    if (b.type != ConnectorType::sidebearer) continue;
    for (int i = 0; i < b.count; ++i)
      if (named(b.names[i])) connector_info(b.type).open(b.p(i));
  }
  const EquilibriumResult rest = static_equilibrium(open);
  if (!rest.found) throw std::runtime_error("sidebearer gap_at = \"rest\": " + rest.status);
  for (ConnectorBatch& b : m.batches) {
    if (b.type != ConnectorType::sidebearer) continue;
    for (int i = 0; i < b.count; ++i) {
      if (!named(b.names[i])) continue;
      const double d = m.coords.value(b.coord[i], rest.q.data());  // the approach at rest [m]
      b.set_param(i, "gap", b.param(i, "gap") + d);
    }
  }
}

}  // namespace railcar
