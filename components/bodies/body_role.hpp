// The role a body plays in the results (docs/assembly-format.md, docs/metrics.md):
// the choice `role` of every body schema, its default from the body type
// (flexible_carbody -> carbody), so that the metrics measure each body with role
// "carbody" whatever its name, and a file may declare `role = "carbody"` on
// another body type (a rigid carbody). The loader validates it as any choice.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace railcar {

/// Every role, in the order the docs list them.
inline const std::vector<std::string>& body_roles() {
  static const std::vector<std::string> roles = {"carbody", "bolster", "sideframe", "wheelset", "other"};
  return roles;
}

/// The `role` choice with `default_role` first (a choice's first word is its default).
inline std::map<std::string, std::vector<std::string>>::value_type role_choice(const std::string& default_role) {
  std::vector<std::string> words = {default_role};
  for (const std::string& r : body_roles())
    if (r != default_role) words.push_back(r);
  return {"role", words};
}

}  // namespace railcar
