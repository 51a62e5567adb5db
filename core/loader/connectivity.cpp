// Whole-assembly checks the loader can make from the names and the bodies'
// declared DOFs alone, before any model is assembled: a body that nothing connects would fall freely (the run
// fails at ~0.45 s, docs/robustness.md), a lateral connector between bodies
// that have no lateral freedom acts on nothing.
#include <algorithm>
#include <map>
#include <set>

#include "core/loader/loader_detail.hpp"

namespace railcar {
namespace loader_detail {

namespace {

bool has_lateral(const ComponentSpec& body) {
  const BodyModel m = body.entry->build_body(body.values, body.position);
  return std::any_of(m.dofs.begin(), m.dofs.end(), [](const BodyDof& d) { return d.kind.is_translation(Axis::y); });
}

}  // namespace

void check_connectivity(const AssemblySpec& spec, Diagnostics& diag) {
  std::map<std::string, const ComponentSpec*> bodies;
  for (const auto& b : spec.bodies) bodies.emplace(b.name, &b);
  std::set<std::string> connected;
  auto lateral_ok = [&](const ComponentSpec& c) {
    for (const std::string* end : {&c.a, &c.b}) {
      const auto it = bodies.find(*end);
      if (it != bodies.end() && has_lateral(*it->second)) return true;
    }
    return false;
  };
  auto connector = [&](const ComponentSpec& c) {
    connected.insert(c.a);
    connected.insert(c.b);
    const bool known = bodies.count(c.a) && (c.b.empty() || c.b == "ground" || bodies.count(c.b));
    if (known && c.direction == "lateral" && !lateral_ok(c))
      diag.error(c.direction_pos, "connector '" + c.name + "'",
                 "key 'direction': lateral, but neither '" + c.a + "' nor '" + c.b +
                     "' has a lateral freedom (a lateral connector between them would act on nothing)");
  };
  for (const auto& c : spec.connectors) connector(c);
  for (const auto& pc : spec.plugin_connectors) connector(pc.base);
  for (const auto& c : spec.constraints) {
    connected.insert(c.sideframe);
    for (const auto& w : c.wheelsets) connected.insert(w);
  }
  for (const auto& b : spec.bodies)
    if (!connected.count(b.name))
      diag.error(b.pos, "body '" + b.name + "'",
                 "nothing connects it: no connector or constraint names it (in a, b, sideframe or wheelsets), "
                 "so it would fall freely");
}

}  // namespace loader_detail
}  // namespace railcar
