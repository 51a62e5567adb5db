// harmonic as a plugin: AAR-style twist/roll and pitch/bounce, and Section 5.1.
#include "harmonic/harmonic.hpp"
#include "railcar/plugin.hpp"

namespace {

using namespace railcar;

std::unique_ptr<RailProfile> make(const ParameterValues& v, const plugin::RunContext&) {
  harmonic::HarmonicOptions o;
  const std::string& input = v.word("input");
  o.input = input == "twist_roll" ? harmonic::Case::twist_roll
            : input == "pitch_bounce" ? harmonic::Case::pitch_bounce
                                      : harmonic::Case::section_5_1;
  o.shape = v.word("shape") == "cusped" ? harmonic::Shape::cusped : harmonic::Shape::joint_dips;
  o.amplitude = v.at("amplitude");
  o.rail_length = v.at("rail_length");
  o.cycles = static_cast<int>(v.at("cycles"));
  o.lead_in = v.at("lead_in");
  o.ramp_length = v.at("ramp_length");
  o.dip_length = v.at("dip_length");
  o.period = v.at("period");
  o.stagger = v.at("stagger");
  return std::make_unique<harmonic::HarmonicTrack>(o);  // defined for every s
}

plugin::Manifest manifest() {
  plugin::TrackGenerator g;
  g.name = "harmonic";
  g.version = "1.0";
  g.schema = {"harmonic", ComponentKind::track_generator,
              "Deterministic inputs: twist_roll (staggered low joints), pitch_bounce (joints in phase), as a "
              "cusped rectified sine or joint dips, with a flat lead-in and optional ramp; section_5_1, the "
              "thesis' Section 5.1 input (docs/track-inputs.md).",
              {with_default("amplitude", "m", 0.0127, 0.0, kInf, "A, joint depth (section_5_1: AMP)"),
               with_default("rail_length", "m", 11.8872, 0.0, kInf, "L, joint spacing (39 ft)"),
               integer_with_default("cycles", 10, 1, 1e6, "joints per rail"),
               with_default("lead_in", "m", 0.0, 0.0, kInf, "level track before the input"),
               with_default("ramp_length", "m", 0.0, 0.0, kInf, "amplitude ramp after the lead-in; 0: none"),
               with_default("dip_length", "m", 2.0, 0.0, kInf, "l, joint_dips only, <= rail_length / 2"),
               with_default("period", "m", 23.7744, 0.0, kInf, "section_5_1: PERIOD of |sin(2 pi s / PERIOD)|"),
               with_default("stagger", "m", -1.0, -kInf, kInf, "section_5_1: right-rail lag; < 0 means period / 4")},
              ConnectorAxes::vertical_or_lateral,
              {{"input", {"twist_roll", "pitch_bounce", "section_5_1"}}, {"shape", {"cusped", "joint_dips"}}}};
  g.make = &make;
  return {"harmonic", "1.0", {g}, {}};
}

}  // namespace

RAILCAR_PLUGIN(manifest)
