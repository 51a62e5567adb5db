// defect as a plugin: one discrete defect (bump, dip, cusp, washout, twist) at a distance.
#include "defect/defect.hpp"
#include "railcar/plugin.hpp"

namespace {

using namespace railcar;

std::unique_ptr<RailProfile> make(const ParameterValues& v, const plugin::RunContext&) {
  defect::DefectOptions o;
  const std::string& shape = v.word("shape");
  o.shape = shape == "dip"       ? defect::Shape::dip
            : shape == "cusp"    ? defect::Shape::cusp
            : shape == "washout" ? defect::Shape::washout
            : shape == "twist"   ? defect::Shape::twist
                                 : defect::Shape::bump;
  const std::string& rail = v.word("rail");
  o.rails = rail == "right" ? defect::Rails::right : rail == "left" ? defect::Rails::left : defect::Rails::both;
  o.at = v.at("at");
  o.length = v.at("length");
  o.amplitude = v.at("amplitude");
  o.hold = v.at("hold");
  o.stagger = v.at("stagger");
  return std::make_unique<defect::DefectTrack>(o);
}

plugin::Manifest manifest() {
  plugin::TrackGenerator g;
  g.name = "defect";
  g.version = "1.0";
  g.schema = {"defect", ComponentKind::track_generator,
              "One discrete defect centred at distance `at`: bump (1 - cos, up), dip (1 - cos, down), cusp (a "
              "rail joint: smooth entry, sharp cusp), washout (cosine ramps to a flat bottom), twist (linear "
              "ramps of one rail against the other); on one rail or both. Alone: a defect on level track; as a "
              "[[rail.overlay]] entry: added to the file's track (docs/track-inputs.md).",
              {required("at", "m", -1e7, 1e7, "distance s of the defect's centre (the right rail's)"),
               with_default("length", "m", 2.0, 1e-3, 1e4,
                            "L: bump, dip, cusp: the whole length; washout, twist: each ramp (the twist base)"),
               with_default("amplitude", "m", 0.01, 0.0, 0.5, "A: height of a bump, depth of the others"),
               with_default("hold", "m", 0.0, 0.0, 1e4, "H: washout, twist: flat length between the ramps"),
               with_default("stagger", "m", 0.0, -1e4, 1e4, "the left rail's defect is centred at at + stagger")},
              ConnectorAxes::vertical_or_lateral,
              {{"shape", {"bump", "dip", "cusp", "washout", "twist"}}, {"rail", {"both", "right", "left"}}}};
  g.make = &make;
  return {"defect", "1.0", {g}, {}};
}

}  // namespace

RAILCAR_PLUGIN(manifest)
