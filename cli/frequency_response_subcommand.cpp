// railcar frequency-response: the CLI11 subcommand (options, help, examples)
// around frequency_response_command (cli/frequency_response_command.hpp),
// which keeps its own argument list so that tests can call it directly.
#include <memory>
#include <string>
#include <vector>

#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/frequency_response_command.hpp"
#include "core/case/case_options.hpp"

namespace railcar {

namespace {

struct ResponseOptions {
  std::string file, numerics, friction, input;
  std::vector<std::string> sets, unsets;
  double from = 0, to = 0, speed = 0, amplitude = 0;
  int points = 0;
};

std::vector<std::string> words(const ResponseOptions& o) {
  std::vector<std::string> w = {o.file};
  if (!o.numerics.empty()) w.insert(w.end(), {"--numerics", o.numerics});
  if (!o.friction.empty()) w.insert(w.end(), {"--friction", o.friction});
  // exact (components/schema/number_format.hpp): std::to_string's %f would turn 1e-7 into "0.000000".
  if (o.from > 0) w.insert(w.end(), {"--from", exact(o.from)});
  if (o.to > 0) w.insert(w.end(), {"--to", exact(o.to)});
  if (o.points > 0) w.insert(w.end(), {"--points", std::to_string(o.points)});
  if (o.speed > 0) w.insert(w.end(), {"--speed", exact(o.speed)});
  if (!o.input.empty()) w.insert(w.end(), {"--input", o.input});
  if (o.amplitude > 0) w.insert(w.end(), {"--amplitude", exact(o.amplitude)});
  for (const auto& x : o.unsets) w.insert(w.end(), {"--unset", x});
  for (const auto& x : o.sets) w.insert(w.end(), {"--set", x});
  return w;
}

constexpr double kMinHz = 1e-3, kMaxHz = 1e3;

}  // namespace

void add_frequency_response_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<ResponseOptions>();
  CLI::App* cmd = app.add_subcommand(
      "frequency-response",
      "carbody roll per crosslevel and bounce per vertical rail input of the linear model about rest (or at an "
      "amplitude, --amplitude), and its rock-and-roll speed estimate (docs/model.md)");
  cmd->add_option("assembly", o->file, "the car file (TOML)")->required()->type_name("ASSEMBLY.toml");
  cmd->add_option("--numerics", o->numerics, "listing or exact (default: [solver] numerics)")
      ->check(CLI::IsMember({"listing", "exact"}));
  CLI::Option* friction = add_friction_option(cmd, o->friction);
  add_amplitude_option(cmd, o->amplitude, friction);
  cmd->add_option("--set", o->sets, "override a key by dotted path, as for run (repeatable)")->type_name("PATH=VALUE");
  cmd->add_option("--unset", o->unsets, "remove a key by dotted path, as for run (repeatable)")->type_name("PATH");
  cmd->add_option("--speed", o->speed, "forward speed [m/s] of the travelling input (default: [solver] speed)")
      ->check(solver_bounds("speed"))
      ->type_name("M/S");
  cmd->add_option("--input", o->input,
                  "travelling (default: each axle meets the track (x_lead - x_i) / V after the lead axle) or common "
                  "(every axle in phase)")
      ->check(CLI::IsMember({"travelling", "common"}));
  // 1 mHz to 1 kHz: far beyond the body modes (0.5-20 Hz) either way; outside it the
  // linear model's response underflows or overflows (--to 1e300 printed -nan rows).
  cmd->add_option("--from", o->from, "lowest frequency [Hz] (default 0.2)")->check(number_in(kMinHz, kMaxHz, "Hz"));
  cmd->add_option("--to", o->to, "highest frequency [Hz] (default 10)")->check(number_in(kMinHz, kMaxHz, "Hz"));
  cmd->add_option("--points", o->points, "frequencies, log-spaced (default 60)")->check(count_in(2, 100000));
  cmd->footer("Examples:\n  railcar frequency-response assemblies/listing_car.toml --from 0.3 --to 5\n"
              "  railcar frequency-response assemblies/listing_car.toml --speed 12 --input common\n"
              "  railcar frequency-response assemblies/listing_car.toml --amplitude 0.002\n"
              "Exit status: 0 done, 2 bad input, 3 no static equilibrium (the status line says why).\n");
  cmd->callback([o, &action] { action = [o] { return frequency_response_command(words(*o)); }; });
}

}  // namespace railcar
