#include "core/assembler/metric_sources.hpp"

namespace railcar {

std::vector<MetricSource> metric_sources(const Model& m, MetricRole r) {
  std::vector<MetricSource> out;
  for (const ConnectorBatch& b : m.batches) {
    if (b.count == 0 || connector_info(b.type).metric_role != r) continue;
    for (int i = 0; i < b.count; ++i) {
      const int offset = i * b.rows_per;
      out.push_back({b.type, i, offset, b.coord[offset], b.names[i]});
    }
  }
  return out;
}

}  // namespace railcar
