#include "hydraulic_damper.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace railcar::hydraulic_damper {

namespace {
void check(bool ok, const char* option, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("hydraulic_damper: option '") + option + "' " + rule);
}
}  // namespace

HydraulicDamper::HydraulicDamper(const HydraulicDamperOptions& o) : o_(o) {
  const auto finite = [](double x) { return std::isfinite(x); };
  check(finite(o.c1_rebound) && o.c1_rebound > 0, "c1_rebound", "must be > 0 N s/m");
  check(finite(o.c2_rebound) && o.c2_rebound >= 0 && o.c2_rebound <= o.c1_rebound, "c2_rebound",
        "must satisfy 0 <= c2_rebound <= c1_rebound (a lower slope beyond blow-off)");
  check(finite(o.blowoff_rebound) && o.blowoff_rebound > 0, "blowoff_rebound", "must be > 0 N");
  check(finite(o.c1_compression) && o.c1_compression > 0, "c1_compression", "must be > 0 N s/m");
  check(finite(o.c2_compression) && o.c2_compression >= 0 && o.c2_compression <= o.c1_compression,
        "c2_compression", "must satisfy 0 <= c2_compression <= c1_compression (a lower slope beyond blow-off)");
  check(finite(o.blowoff_compression) && o.blowoff_compression > 0, "blowoff_compression", "must be > 0 N");
}

}  // namespace railcar::hydraulic_damper
