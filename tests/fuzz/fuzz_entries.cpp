#include "fuzz_entries.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/rail_check.hpp"
#include "measured/measured.hpp"

namespace railcar::fuzz {

namespace {

namespace fs = std::filesystem;

/// A per-process scratch file (in /dev/shm when there is one: the loader is
/// fast and the disk would dominate).
fs::path scratch(const char* ext) {
  static const fs::path dir = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
  return dir / ("railcar_fuzz_" + std::to_string(::getpid()) + ext);
}

void write(const fs::path& p, const std::uint8_t* data, std::size_t size) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace

void assembly_text(const std::uint8_t* data, std::size_t size) {
  const LoadResult r =
      load_assembly_text(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml", {}, scratch(".toml").parent_path());
  if (r.ok()) {
    Diagnostics diag;
    if (const auto m = assemble(r.spec, diag)) check_generator_rail(r.spec, *m, diag);
  }
  (void)r.diagnostics.text();
}

void measured_csv(const std::uint8_t* data, std::size_t size) {
  const fs::path file = scratch(".csv");
  write(file, data, size);
  measured::MeasuredOptions o;
  o.file = file.string();
  try {
    const measured::MeasuredProfile p(o);
    const double a = p.first_s(), b = p.last_s();
    for (double s : {a, b, 0.5 * (a + b), a + 0.25 * (b - a)}) (void)p.at(s);
    p.ensure_covers(a, b);
  } catch (const std::invalid_argument&) {
    // a malformed file: the documented error
  } catch (const std::out_of_range&) {
    // a range the profile does not cover
  }
}

namespace {
// A valid car (one wheelset on the rails) that the overrides act on.
const fs::path& small_car() {
  static const fs::path car = [] {
    const fs::path f = scratch("_car.toml");
    std::ofstream(f) << "[parameters]\nKR = 1.75e7\n"
                        "[[body]]\nname = \"ws\"\ntype = \"wheelset\"\nposition = [0.0, 0.0, 0.46]\n"
                        "mass = 1427.0\nroll_inertia = 850.0\n"
                        "[[connector]]\nname = \"w\"\ntype = \"wheel_rail_contact\"\na = \"ws\"\nrail = \"right\"\n"
                        "point = [0.0, -0.715, 0.0]\nstiffness = \"$KR\"\ndamping = 22500.0\n";
    return f;
  }();
  return car;
}

std::vector<std::string> lines_of(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> out;
  std::string line;
  for (std::size_t i = 0; i <= size; ++i) {
    if (i == size || data[i] == '\n') {
      out.push_back(line);
      line.clear();
    } else {
      line += static_cast<char>(data[i]);
    }
  }
  return out;
}
}  // namespace

void track_params(const std::uint8_t* data, std::size_t size) {
  LoadOptions o;
  o.track = "harmonic";
  o.track_params = lines_of(data, size);
  const LoadResult r = load_assembly(small_car(), o);
  (void)r.diagnostics.text();
}

void set_overrides(const std::uint8_t* data, std::size_t size) {
  LoadOptions o;
  o.sets = lines_of(data, size);
  const LoadResult r = load_assembly(small_car(), o);
  (void)r.diagnostics.text();
}

}  // namespace railcar::fuzz
