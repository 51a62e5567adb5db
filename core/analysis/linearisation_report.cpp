#include "core/analysis/linearisation_report.hpp"

#include <set>

namespace railcar {

std::string linearisation_header(const Model& m, const ModalOptions& o) {
  // Each law says what it became (its linearisation_note); said once per type.
  const LinearisationChoice choice{o.friction == FrictionLinearisation::sliding, o.damping, o.amplitude};
  std::string h;
  std::set<std::string> said;
  bool friction = false;
  for (const ConnectorBatch& b : m.batches) {
    if (b.count == 0) continue;
    const ConnectorTypeInfo& info = connector_info(b.type);
    friction = friction || info.memory_slots > 0;
    if (const char* note = info.linearisation_note(choice); note && said.insert(note).second)
      h += "linearisation: " + std::string(note) + "\n";
  }
  if (!friction) h = "linearisation: no friction elements\n" + h;
  if (!o.damping) h += "linearisation: undamped (C = 0): every damper left out\n";
  return h;
}

std::string linearisation_point(const Model& m, const ModalResult& r) {
  std::string h = "linearisation: " + linearised_about(m, r);
  if (r.linear.amplitude > 0.0) return h + "\n";
  // About rest a wedge either slides at a constant force or is locked, and a
  // Stucki damper is C1/2 about v = 0: what --amplitude replaces (docs/model.md).
  bool friction = false;
  for (const ConnectorBatch& b : m.batches) friction = friction || (b.count > 0 && connector_info(b.type).memory_slots > 0);
  if (friction)
    h += ": a wedge sliding there carries a constant force, so the modes its friction damps report damping near zero, "
         "and with the wedges free a Stucki truck's nests show a 4-7 Hz \"bounce\"; --amplitude X linearises friction "
         "and gaps by their describing functions at a relative amplitude X instead (docs/model.md)";
  else
    h += "; --amplitude X linearises the gaps by their describing functions at a relative amplitude X instead "
         "(docs/model.md)";
  return h + "\n";
}

}  // namespace railcar
