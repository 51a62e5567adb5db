// Names listed in a message ("listing_random, harmonic, flat"): the known
// choices an error names.
#pragma once

#include <string>
#include <vector>

namespace railcar {

inline std::string comma_list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace railcar
