// A copy of a shipped car file with extra TOML appended (e.g. one more
// connector), its truck paths made absolute so that it loads from anywhere.
// A copy, not an `extends` overlay: an overlay's [[connector]] list replaces the
// base's, which would drop the centreplates and sidebearers.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace railcar::testing {

inline void write_car_copy_with(const std::string& car_file, const std::filesystem::path& out, const std::string& extra) {
  std::ifstream in(std::string(RAILCAR_ASSEMBLIES_DIR) + "/" + car_file);
  std::ostringstream text;
  text << in.rdbuf();
  std::string car = text.str();
  const std::string rel = "file = \"trucks/", abs = "file = \"" RAILCAR_ASSEMBLIES_DIR "/trucks/";
  for (size_t p = car.find(rel); p != std::string::npos; p = car.find(rel, p + abs.size())) car.replace(p, rel.size(), abs);
  std::ofstream(out) << car << "\n" << extra;
}

}  // namespace railcar::testing
