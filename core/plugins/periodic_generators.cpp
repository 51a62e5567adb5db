#include "core/plugins/periodic_generators.hpp"

#include <algorithm>

namespace railcar {

const std::vector<std::string>& periodic_generator_names() {
  // harmonic (plugins/harmonic): joints every rail_length, or |sin| every period / 2 (section_5_1).
  static const std::vector<std::string> names = {"harmonic"};
  return names;
}

bool periodic_generator(const std::string& name) {
  const auto& names = periodic_generator_names();
  return !name.empty() && std::find(names.begin(), names.end(), name) != names.end();
}

std::string periodic_track_options() {
  std::string text;
  for (const auto& n : periodic_generator_names()) text += (text.empty() ? "--track " : " or --track ") + n;
  return text;
}

}  // namespace railcar
