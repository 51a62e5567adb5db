// Built twice (dup_a, dup_b): both provide the track generator "dup", level
// rails at height DUP_HEIGHT, so a test can tell which one was used.
#include "railcar/plugin.hpp"

namespace {
using namespace railcar;
struct Level : RailProfile {
  RailPoint at(double) const override { return {DUP_HEIGHT, 0.0, DUP_HEIGHT, 0.0}; }
};
std::unique_ptr<RailProfile> make(const ParameterValues&, const plugin::RunContext&) {
  return std::make_unique<Level>();
}
plugin::Manifest manifest() {
  plugin::TrackGenerator g;
  g.name = "dup";
  g.version = "0.1";
  g.schema = {"", ComponentKind::track_generator, "level rails", {}};
  g.make = &make;
  return {DUP_PLUGIN, "0.1", {g}, {}};
}
}  // namespace

RAILCAR_PLUGIN(manifest)
