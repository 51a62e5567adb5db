// railcar modes: the CLI11 subcommand (options, help, examples) around
// modes_command (cli/modes_command.hpp), which keeps its own argument list so
// that tests can call it directly.
#include <memory>

#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/modes_command.hpp"

namespace railcar {

void add_modes_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<AnalysisOptions>();
  CLI::App* cmd = app.add_subcommand("modes", "linear modes about the static equilibrium (docs/model.md)");
  add_car_options(cmd, o->file, o->numerics, o->sets, o->unsets);
  CLI::Option* friction = add_friction_option(cmd, o->friction);
  add_amplitude_option(cmd, o->amplitude, friction);
  cmd->add_flag("--undamped", o->undamped, "drop the damping (undamped natural frequencies)");
  cmd->footer("Examples:\n  railcar modes assemblies/listing_car.toml\n"
              "  railcar modes assemblies/listing_car.toml --friction locked --undamped\n"
              "  railcar modes assemblies/listing_car.toml --amplitude 0.002\n"
              "Exit status: 0 done, 2 bad input, 3 no static equilibrium (the status line says why).\n");
  cmd->callback([o, &action] { action = [o] { return modes_command(words(*o)); }; });
}

}  // namespace railcar
