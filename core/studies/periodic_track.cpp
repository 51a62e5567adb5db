#include "core/studies/periodic_track.hpp"

#include <cmath>
#include <string>

#include "components/schema/number_format.hpp"
#include "core/plugins/periodic_generators.hpp"
#include "core/util/exit_codes.hpp"
#include "core/rail/periodic_profile.hpp"
#include "core/rail/profile_rail.hpp"

namespace railcar {

PeriodicTrack periodic_track(const AssemblySpec& spec, const Model& m) {
  const RailSpec& rail = spec.rail;
  if (!periodic_generator(rail.generator))
    throw BadInput("a periodic track needs the " + periodic_generator_names().front() + " track generator (" +
                   periodic_track_options() + "), not " +
                   (rail.generator.empty() ? "the built-in '" + rail.type + "' track" : "'" + rail.generator + "'"));
  if (!rail.overlays.empty())
    throw BadInput("a periodic track cannot have [[rail.overlay]] profiles: they are not repeated with the joints");
  const ParameterValues& v = rail.generator_values;
  const std::string& input = v.word("input");
  double origin = v.at("lead_in"), period = 0;
  if (input == "section_5_1") {
    // |sin(2 pi s / P)| repeats every P / 2; the right rail starts `stagger` later
    // (the plugin's own rule: < 0 means P / 4).
    period = 0.5 * v.at("period");
    const double stagger = v.at("stagger") < 0 ? 0.25 * v.at("period") : v.at("stagger");
    origin += std::max(stagger, 0.0);
  } else {
    // Joints every L on each rail, the right rail half a rail behind in
    // twist_roll; the amplitude ramp first. Both rails end at cycles L.
    const double L = v.at("rail_length"), ramp = v.at("ramp_length");
    period = L;
    origin += ramp + (input == "twist_roll" ? 0.5 * L : 0.0);
    const double end = v.at("lead_in") + v.at("cycles") * L;
    if (origin + period > end)
      throw BadInput("a periodic track needs one full rail past the ramp: harmonic 'cycles' = " +
                     significant(v.at("cycles"), 6) + " is too few (need at least " +
                     significant(std::ceil((origin + period - v.at("lead_in")) / L), 6) + ")");
  }
  PeriodicTrack t;
  try {
    t.profile = std::make_shared<PeriodicProfile>(make_generator_profile(rail, spec.solver, m.axle_x), origin, period);
  } catch (const BadInput&) {
    throw;
  } catch (const std::exception& e) {
    throw BadInput(e.what());
  }
  t.period_m = period;
  return t;
}

}  // namespace railcar
