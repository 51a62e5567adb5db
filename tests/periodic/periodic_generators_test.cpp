// The periodic track is a declared property of a track generator
// (core/plugins/periodic_generators.hpp), not a name the periodic studies test:
// they accept what the table declares and refuse the rest with their messages.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/plugins/periodic_generators.hpp"
#include "core/studies/periodic/car_period_map.hpp"
#include "core/util/exit_codes.hpp"

namespace railcar {
namespace {

TEST(PeriodicGenerators, HarmonicIsDeclaredPeriodicAndNothingElse) {
  EXPECT_TRUE(periodic_generator("harmonic"));
  for (const char* name : {"", "fra_psd", "term_random", "defect", "measured", "Harmonic"})
    EXPECT_FALSE(periodic_generator(name)) << name;
  EXPECT_EQ(periodic_generator_names(), std::vector<std::string>{"harmonic"});
  EXPECT_EQ(periodic_track_options(), "--track harmonic");
}

std::string wavelength_error(const AssemblySpec& spec) {
  try {
    periodic::track_wavelength(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

TEST(PeriodicGenerators, ThePeriodicStudiesFollowTheDeclaration) {
  AssemblySpec spec;
  spec.rail.generator = "harmonic";
  spec.rail.generator_values.words["input"] = "twist_roll";
  spec.rail.generator_values.numbers["rail_length"] = 11.887;
  EXPECT_EQ(periodic::track_wavelength(spec), 11.887);
  spec.rail.generator_values.words["input"] = "section_5_1";
  spec.rail.generator_values.numbers["period"] = 20.0;
  EXPECT_EQ(periodic::track_wavelength(spec), 10.0);  // |sin| repeats every half period
  spec.rail.generator = "fra_psd";
  EXPECT_EQ(wavelength_error(spec), "the track is 'fra_psd': periodic responses need the periodic track --track harmonic");
  spec.rail.generator.clear();
  spec.rail.type = "listing_random";
  EXPECT_EQ(wavelength_error(spec),
            "the track is the built-in 'listing_random': periodic responses need the periodic track --track harmonic");
}

}  // namespace
}  // namespace railcar
