// term_random as a plugin: the listing's RAILF1 shape filter as one profile,
// sampled at the run's V and DT = H / 2 so that `listing` numerics reproduce
// the listing's rail inputs by index (core/rail/profile_rail.hpp); or, with
// `sample_spacing` > 0, run at that distance step (the filter is an exact
// zero-order-hold discretisation at any step, so its PSD holds at any spacing:
// tests/plugins/term_random_test.cpp checks it at 1 m and 25 mm).
#include <algorithm>
#include <cmath>

#include "railcar/plugin.hpp"
#include "term_random/term_random.hpp"

namespace {

using namespace railcar;

std::unique_ptr<RailProfile> make(const ParameterValues& v, const plugin::RunContext& run) {
  term_random::TermRandomOptions o;
  o.track_class = static_cast<int>(v.at("track_class"));
  o.seed = v.at("seed");
  o.semi_gauge = v.at("semi_gauge");
  o.sine_amplitude = v.at("sine_amplitude");
  o.sine_wavelength = v.at("sine_wavelength");
  o.speed = run.speed;
  // The listing's DT = H / 2 (ds = V H / 2 = 0.35 mm at 7 m/s: 140 000 samples
  // for a 5 s run, one 24-RAN call each, a serial chain that costs more than
  // the integration), unless a spacing is asked for.
  const double spacing = v.at("sample_spacing");
  o.sample_interval = spacing > 0 ? spacing / run.speed : run.step / 2.0;
  // Long enough for at(s) up to the run's last s and for the listing's index
  // pattern (lead-axle lag + 2 samples per step), with 8 samples to spare for
  // the rounding of the step count.
  const double span = run.axle_x.empty() ? 0.0 : run.axle_x.front() - run.axle_x.back();
  const double ds = o.speed * o.sample_interval;
  o.length = std::max(run.last_s(), span + run.speed * run.duration) + 8.0 * ds;
  return std::make_unique<term_random::TermRandomTrack>(o);
}

plugin::Manifest manifest() {
  plugin::TrackGenerator g;
  g.name = "term_random";
  g.version = "1.1";
  g.schema = {"term_random", ComponentKind::track_generator,
              "The listing's random track (SUBROUTINE RAILF1, White et al. 1978 shape filter) as one profile; "
              "sampled at the run's speed every H/2, so `listing` numerics reproduce the listing's rail inputs "
              "exactly (docs/track-inputs.md).",
              {integer_with_default("track_class", 4, 4, 6, "ITRACK: FRA class 4, 5 or 6"),
               with_default("seed", "1", .08786786, 1e-9, .999999999, "SEED of RAN (listing SEEDF1)"),
               with_default("semi_gauge", "m", .77, 0.0, kInf, "A, half the distance between the rails"),
               with_default("sine_amplitude", "m", 0.0, 0.0, kInf, "AMP, discrete crosslevel sine amplitude"),
               with_default("sine_wavelength", "m", 11.89, 0.0, kInf, "WLENG, its wavelength; 0: no sine"),
               with_default("sample_spacing", "m", 0.0, 0.0, kInf,
                            "distance step of the filter; 0: the listing's V H / 2 (required by `listing` "
                            "numerics); e.g. 0.025 for `exact` runs (a different realisation, same PSD)")}};
  g.make = &make;
  return {"term_random", "1.1", {g}, {}};
}

}  // namespace

RAILCAR_PLUGIN(manifest)
