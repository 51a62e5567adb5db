#include "core/rail/reference_tracks.hpp"

#include <stdexcept>

#include "core/rail/ramp_in_rail.hpp"
#include "core/rail/profile_rail.hpp"
#include "term_track.hpp"

namespace railcar {

namespace {

class ReferenceTrack : public RailInput {
 public:
  explicit ReferenceTrack(std::unique_ptr<term::TrackInput> t) : track_(std::move(t)) {}
  void update(double t, bool first_call, double* z, double* zd) override {
    track_->update(t, first_call, r_);
    const double zs[8] = {r_.ZRFR1, r_.ZRFL1, r_.ZRRR1, r_.ZRRL1, r_.ZRFR2, r_.ZRFL2, r_.ZRRR2, r_.ZRRL2};
    const double zds[8] = {r_.ZRFR1D, r_.ZRFL1D, r_.ZRRR1D, r_.ZRRL1D, r_.ZRFR2D, r_.ZRFL2D, r_.ZRRR2D, r_.ZRRL2D};
    for (int c = 0; c < 8; ++c) {
      z[c] = zs[c];
      zd[c] = zds[c];
    }
  }

 private:
  std::unique_ptr<term::TrackInput> track_;
  term::RailInputs r_;
};

}  // namespace

std::unique_ptr<RailInput> make_rail_input(const RailSpec& rail, const Model& m, double speed, double step) {
  if (rail.type == "flat") return std::make_unique<FlatRail>(m.rail_channels);
  if (m.axle_x.size() != 4)
    throw std::invalid_argument("rail type '" + rail.type + "' needs 4 axles (two two-axle trucks), the car has " +
                                std::to_string(m.axle_x.size()));
  // The listing's lags: LS = axle spacing in a truck, LCEN = truck centre spacing.
  term::Parameters p = term::listing_parameters();
  p.LS = m.axle_x[0] - m.axle_x[1];
  p.LCEN = m.axle_x[0] - m.axle_x[2];
  if (rail.type == "listing_random") {
    term::RandomTrackOptions o;
    o.track_class = rail.track_class;
    o.seed = rail.seed;
    return std::make_unique<ReferenceTrack>(std::make_unique<term::ListingRandomTrack>(p, speed, step, o));
  }
  term::HarmonicTrackOptions o;
  o.amplitude = rail.amplitude;
  o.period = rail.period;
  return std::make_unique<ReferenceTrack>(std::make_unique<term::HarmonicTrack>(p, speed, o));
}

double ramp_in_distance(const AssemblySpec& spec, std::optional<double> ramp_in) {
  if (ramp_in) return *ramp_in;
  return spec.solver.start == "rest" ? kDefaultRampIn_m : 0.0;
}

std::unique_ptr<RailInput> make_rail_input(const AssemblySpec& spec, const Model& m, std::optional<double> ramp_in) {
  std::unique_ptr<RailInput> rail = spec.rail.generator.empty()
                                        ? make_rail_input(spec.rail, m, spec.solver.speed, spec.solver.step)
                                        : make_generator_rail(spec.rail, spec.solver, m.axle_x);
  return with_ramp_in(std::move(rail), m.rail_channels, spec.solver.speed, ramp_in_distance(spec, ramp_in));
}

}  // namespace railcar
