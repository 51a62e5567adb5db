// A plugin whose track generator's factory throws (a type that is not a
// std::exception too, selected by the parameter `kind`).
#include <stdexcept>

#include "railcar/plugin.hpp"

namespace {
using namespace railcar;
std::unique_ptr<RailProfile> make(const ParameterValues& v, const plugin::RunContext&) {
  if (v.at("kind") == 1) throw 42;
  throw std::invalid_argument("generator exploded on purpose");
}
plugin::Manifest manifest() {
  plugin::TrackGenerator g;
  g.name = "throwing_generator";
  g.version = "0.1";
  g.schema = {"", ComponentKind::track_generator, "throws",
              {integer_with_default("kind", 0, 0, 1, "0: std::invalid_argument, 1: an int")}};
  g.make = &make;
  return {"throwing_generator", "0.1", {g}, {}};
}
}  // namespace

RAILCAR_PLUGIN(manifest)
