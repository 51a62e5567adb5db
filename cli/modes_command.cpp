#include "cli/modes_command.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <string>
#include <stdexcept>

#include "core/analysis/modes.hpp"
#include "core/output/bad_input_report.hpp"
#include "core/case/analysis_model.hpp"
#include "core/util/exit_codes.hpp"

namespace railcar {

namespace {

struct Parsed {
  std::string file, numerics;
  std::vector<std::string> sets;  // --set dotted.path=value, validated by the loader
  std::vector<std::string> unsets;  // --unset dotted.path
  FrictionLinearisation friction = ModalOptions{}.friction;  // sliding (core/analysis/modes.hpp says why)
  bool friction_given = false;
  double amplitude = 0.0;  // 0: about rest
  bool damping = true;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Parsed parse(const std::vector<std::string>& args, bool modes) {
  Parsed p;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&]() {
      if (i + 1 >= args.size()) throw UsageError(a + ": missing value");
      return args[++i];
    };
    if (a == "--unset") {
      p.unsets.push_back(next());
    } else if (a == "--set") {
      p.sets.push_back(next());
    } else if (a == "--numerics") {
      p.numerics = next();
      if (p.numerics != "listing" && p.numerics != "exact") throw UsageError("--numerics: expected listing or exact");
    } else if (modes && a == "--friction") {
      const std::string f = next();
      if (f == "locked") p.friction = FrictionLinearisation::locked;
      else if (f == "sliding") p.friction = FrictionLinearisation::sliding;
      else throw UsageError("--friction: expected locked or sliding, got '" + f + "'");
      p.friction_given = true;
    } else if (modes && a == "--amplitude") {
      p.amplitude = amplitude_value(next());
      if (std::isnan(p.amplitude)) throw UsageError(std::string(kAmplitudeExpected) + ", got '" + args[i] + "'");
    } else if (modes && a == "--undamped") {
      p.damping = false;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "'");
    } else if (p.file.empty()) {
      p.file = a;
    } else {
      throw UsageError("unexpected argument '" + a + "'");
    }
  }
  if (p.file.empty()) throw UsageError("expected ASSEMBLY.toml");
  if (p.friction_given && p.amplitude > 0.0)
    throw UsageError("--friction and --amplitude exclude each other: at an amplitude each wedge sticks or slips as "
                     "its describing function says");
  return p;
}

std::optional<AnalysisModel> load(const Parsed& p) {
  try {
    return load_analysis_model(p.file, p.sets, p.numerics, p.unsets);
  } catch (const BadInput& e) {
    std::fputs(bad_input_report(e).c_str(), stderr);
    return std::nullopt;
  }
}

int run_command(const std::vector<std::string>& args, bool modes) {
  const char* usage = modes ? "usage: railcar modes ASSEMBLY.toml [--friction sliding|locked | --amplitude X] [--numerics listing|exact] [--set PATH=VALUE]... "
                              "[--undamped]\n"
                            : "usage: railcar equilibrium ASSEMBLY.toml [--numerics listing|exact] [--set PATH=VALUE]...\n";
  try {
    const Parsed p = parse(args, modes);
    const auto model = load(p);
    if (!model) return 2;  // bad input (docs/cli.md exit statuses)
    const Model& m = model->model;
    std::printf("railcar %s: %s, %d DOFs (%d independent), %s numerics\n", modes ? "modes" : "equilibrium",
                p.file.c_str(), m.nq, m.ni, m.numerics == Numerics::listing ? "listing" : "exact");
    if (!modes) {
      const EquilibriumResult r = static_equilibrium(m);
      std::fputs(equilibrium_report(m, r).c_str(), stdout);
      return r.found ? 0 : 3;  // no rest: a computation that failed, like a failed run
    }
    ModalOptions o;
    o.friction = p.friction;
    o.damping = p.damping;
    o.amplitude = p.amplitude;
    const ModalResult r = modal_analysis(m, o);
    const EquilibriumResult& eq = r.equilibrium;
    std::printf("static equilibrium: %s (%d iterations, residual %.3g)\n", eq.status.c_str(), eq.iterations,
                eq.residual);
    if (!eq.found) return 3;
    // The rest height of the first body of each role down to the rail, by its declared vertical translation.
    for (const char* role : {"carbody", "bolster", "wheelset"}) {
      const std::vector<std::string> bodies = body_names_with_role(model->spec, role);
      const int k = bodies.empty() ? -1 : m.body_dof(bodies.front(), DofKind::translation(Axis::z));
      if (k >= 0) std::printf("  %-30s %+.6f m\n", m.dof_names[k].c_str(), eq.q[k]);
    }
    for (const auto& h : eq.held)
      std::printf("  %s held at its clearance edge by %.0f N of friction (breakaway %.0f N)\n",
                  h.clearance_element.c_str(), h.friction_force, h.capacity);
    std::fputs(linearisation_header(m, o).c_str(), stdout);
    std::fputs(linearisation_point(m, r).c_str(), stdout);
    if (p.amplitude > 0.0)
      std::printf("modes (describing functions at X = %.4g m%s):\n", p.amplitude, p.damping ? "" : ", undamped");
    else
      std::printf("modes (friction %s%s):\n", p.friction == FrictionLinearisation::locked ? "locked" : "sliding",
                  p.damping ? "" : ", undamped");
    std::fputs(modes_report(r).c_str(), stdout);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "railcar: error: %s\n%s", e.what(), usage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railcar: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace

std::string linearisation_header(const Model& m, const ModalOptions& o) {
  // Each law says what it became (its linearisation_note); said once per type.
  const LinearisationChoice choice{o.friction == FrictionLinearisation::sliding, o.damping, o.amplitude};
  std::string h;
  std::set<std::string> said;
  bool friction = false;
  for (const ConnectorBatch& b : m.batches) {
    if (b.count == 0) continue;
    const ConnectorTypeInfo& info = connector_info(b.type);
    friction = friction || info.memory_slots > 0;
    if (const char* note = info.linearisation_note(choice); note && said.insert(note).second)
      h += "linearisation: " + std::string(note) + "\n";
  }
  if (!friction) h = "linearisation: no friction elements\n" + h;
  if (!o.damping) h += "linearisation: undamped (C = 0): every damper left out\n";
  return h;
}

std::string linearisation_point(const Model& m, const ModalResult& r) {
  std::string h = "linearisation: " + linearised_about(m, r);
  if (r.linear.amplitude > 0.0) return h + "\n";
  // About rest a wedge either slides at a constant force or is locked, and a
  // Stucki damper is C1/2 about v = 0: what --amplitude replaces (docs/model.md).
  bool friction = false;
  for (const ConnectorBatch& b : m.batches) friction = friction || (b.count > 0 && connector_info(b.type).memory_slots > 0);
  if (friction)
    h += ": a wedge sliding there carries a constant force, so the modes its friction damps report damping near zero, "
         "and with the wedges free a Stucki truck's nests show a 4-7 Hz \"bounce\"; --amplitude X linearises friction "
         "and gaps by their describing functions at a relative amplitude X instead (docs/model.md)";
  else
    h += "; --amplitude X linearises the gaps by their describing functions at a relative amplitude X instead "
         "(docs/model.md)";
  return h + "\n";
}

double amplitude_value(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(x) || x < kMinAmplitude || x > kMaxAmplitude) return NAN;
  return x;
}

int modes_command(const std::vector<std::string>& args) { return run_command(args, true); }
int equilibrium_command(const std::vector<std::string>& args) { return run_command(args, false); }

}  // namespace railcar
