#include "cli/frequency_response_command.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/analysis/frequency_response.hpp"
#include "core/output/bad_input_report.hpp"
#include "core/case/analysis_model.hpp"
#include "core/util/exit_codes.hpp"
#include "cli/modes_command.hpp"
#include "core/analysis/linearisation_report.hpp"

namespace railcar {

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr const char* kUsage =
    "usage: railcar frequency-response ASSEMBLY.toml [--from Hz] [--to Hz] [--points N] "
    "[--speed V] [--input travelling|common] [--friction sliding|locked | --amplitude X] [--numerics listing|exact] "
    "[--set PATH=VALUE]...\n";

double positive_number(const std::string& option, const std::string& text) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0) || !std::isfinite(v))
    throw UsageError(option + ": expected a positive number, got '" + text + "'");
  return v;
}

}  // namespace

int frequency_response_command(const std::vector<std::string>& args) {
  try {
    std::string file, numerics;
    std::vector<std::string> sets;  // --set dotted.path=value, validated by the loader
    std::vector<std::string> unsets;  // --unset dotted.path
    // Default band: 0.2-10 Hz holds the carbody's rigid modes (roll ~1-3 Hz,
    // bounce ~2-4 Hz on freight trucks); log-spaced, 60 points.
    double from = 0.2, to = 10.0;
    int points = 60;
    ModalOptions o;
    double speed = 0.0;       // 0: the file's [solver] speed
    bool travelling = true;   // the car running over the track, each axle with its own lag
    bool friction_given = false;
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto next = [&]() {
        if (i + 1 >= args.size()) throw UsageError(a + ": missing value");
        return args[++i];
      };
      if (a == "--set") sets.push_back(next());
      else if (a == "--unset") unsets.push_back(next());
      else if (a == "--from") from = positive_number(a, next());
      else if (a == "--to") to = positive_number(a, next());
      else if (a == "--points") {
        const double n = positive_number(a, next());
        if (n < 2 || std::floor(n) != n) throw UsageError("--points: expected a whole number >= 2");
        points = static_cast<int>(n);
      } else if (a == "--speed") {
        speed = positive_number(a, next());
        // The bounds of [solver] speed (components/schema/solver_schema.cpp).
        if (speed < 1e-6 || speed > 200.0)
          throw UsageError("--speed: expected a number in [1e-06, 200] m/s (the bounds of [solver] speed)");
      } else if (a == "--input") {
        const std::string in = next();
        if (in == "travelling") travelling = true;
        else if (in == "common") travelling = false;
        else throw UsageError("--input: expected travelling or common, got '" + in + "'");
      } else if (a == "--friction") {
        const std::string f = next();
        if (f == "locked") o.friction = FrictionLinearisation::locked;
        else if (f == "sliding") o.friction = FrictionLinearisation::sliding;
        else throw UsageError("--friction: expected locked or sliding, got '" + f + "'");
        friction_given = true;
      } else if (a == "--amplitude") {
        o.amplitude = amplitude_value(next());
        if (std::isnan(o.amplitude)) throw UsageError(std::string(kAmplitudeExpected) + ", got '" + args[i] + "'");
      } else if (a == "--numerics") {
        numerics = next();
        if (numerics != "listing" && numerics != "exact") throw UsageError("--numerics: expected listing or exact");
      } else if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'");
      else if (file.empty()) file = a;
      else throw UsageError("unexpected argument '" + a + "'");
    }
    if (file.empty()) throw UsageError("expected ASSEMBLY.toml");
    if (!(to > from)) throw UsageError("--to must be above --from");
    if (friction_given && o.amplitude > 0.0)
      throw UsageError("--friction and --amplitude exclude each other: at an amplitude each wedge sticks or slips as "
                       "its describing function says");

    AnalysisModel am;
    try {
      am = load_analysis_model(file, sets, numerics, unsets);
    } catch (const BadInput& e) {
      std::fputs(bad_input_report(e).c_str(), stderr);
      return 2;  // bad input (core/util/exit_codes.hpp)
    }
    const Model* model = &am.model;
    const std::vector<double> f = log_spaced_frequencies(from, to, points);
    TrackInput in;
    in.travelling = travelling;
    in.speed = speed > 0.0 ? speed : am.spec.solver.speed;
    // The first body with role "carbody" (a body named otherwise, or a consist's first car).
    const std::vector<std::string> carbodies = carbody_names(am.spec);
    if (carbodies.empty()) {
      std::fprintf(stderr, "railcar: error: %s: no body with role \"carbody\" to measure (docs/assembly-format.md)\n",
                   file.c_str());
      return 2;
    }
    const std::string& carbody = carbodies.front();
    // Its roll and bounce by their declared kinds (a body without one: the table names what is missing).
    const auto dof_name = [&](const DofKind& kind, const char* missing) {
      const int k = model->body_dof(carbody, kind);
      return k >= 0 ? model->dof_names[static_cast<size_t>(k)] : carbody + "." + missing;
    };
    const FrequencyResponseTable t =
        frequency_response_table(*model, f, o, dof_name(DofKind::rotation(Axis::x), "roll"),
                                 dof_name(DofKind::translation(Axis::z), "vertical"), in);
    if (o.amplitude > 0.0)
      std::printf("railcar frequency-response: %s, describing functions at X = %.4g m, V = %.4g m/s%s\n", file.c_str(),
                  o.amplitude, in.speed, speed > 0.0 ? "" : " (the file's [solver] speed)");
    else
      std::printf("railcar frequency-response: %s, friction %s, V = %.4g m/s%s\n", file.c_str(),
                  o.friction == FrictionLinearisation::locked ? "locked" : "sliding", in.speed,
                  speed > 0.0 ? "" : " (the file's [solver] speed)");
    std::printf(travelling ? "input: travelling: the axle (x_lead - x_i) behind the lead axle meets the track "
                             "(x_lead - x_i) / V later (wheelbase and truck-centre filtering)\n"
                           : "input: common: every axle in phase (the car shaken in place; --input travelling "
                             "for the running car)\n");
    std::printf("input: staggered joints: each rail amplitude u, the right rail's joints %.4g m (half a rail) "
                "behind the left's\n", 0.5 * t.input.rail_length);
    if (carbodies.size() > 1)
      std::printf("carbody: %s (the first of %zu with role \"carbody\")\n", carbody.c_str(), carbodies.size());
    std::fputs(linearisation_header(*model, o).c_str(), stdout);
    std::printf("static equilibrium: %s\n", t.modal.equilibrium.status.c_str());
    if (!t.modal.equilibrium.found) return 3;  // as modes: no static equilibrium
    std::fputs(linearisation_point(*model, t.modal).c_str(), stdout);
    for (const std::string& n : t.modal.linear.notes)
      if (o.amplitude > 0.0) std::printf("  note: %s\n", n.c_str());  // what each law became at X
    std::fputs(frequency_response_report(*model, t).c_str(), stdout);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "railcar: error: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railcar: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace railcar
