// railcar equilibrium: the CLI11 subcommand (options, help, example) around
// equilibrium_command (cli/equilibrium_command.hpp), which keeps its own argument
// list so that tests can call it directly.
#include <memory>

#include "cli/analysis_options.hpp"
#include "cli/commands.hpp"
#include "cli/equilibrium_command.hpp"

namespace railcar {

void add_equilibrium_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<AnalysisOptions>();
  CLI::App* cmd = app.add_subcommand("equilibrium", "the rest position on level track (docs/model.md)");
  add_car_options(cmd, o->file, o->numerics, o->sets, o->unsets);
  cmd->footer("Example:\n  railcar equilibrium assemblies/listing_car.toml\n"
              "Exit status: 0 found, 2 bad input, 3 no static equilibrium (the status line says why).\n");
  cmd->callback([o, &action] { action = [o] { return equilibrium_command(words(*o)); }; });
}

}  // namespace railcar
