// railcar equilibrium / railcar modes: CLI11 subcommands (options, help,
// examples) around modes_command and equilibrium_command
// (core/app/modes_command.hpp), which keep their own argument lists so that
// tests can call them directly.
#include <memory>
#include <string>
#include <vector>

#include "core/app/commands.hpp"
#include "core/app/modes_command.hpp"

namespace railcar {

namespace {

struct AnalysisOptions {
  std::string file, numerics, friction;
  bool undamped = false;
};

std::vector<std::string> words(const AnalysisOptions& o) {
  std::vector<std::string> w = {o.file};
  if (!o.numerics.empty()) w.insert(w.end(), {"--numerics", o.numerics});
  if (!o.friction.empty()) w.insert(w.end(), {"--friction", o.friction});
  if (o.undamped) w.push_back("--undamped");
  return w;
}

}  // namespace

void add_analysis_commands(CLI::App& app, CommandAction& action) {
  for (const bool modes : {false, true}) {
    auto o = std::make_shared<AnalysisOptions>();
    CLI::App* cmd = modes ? app.add_subcommand("modes", "linear modes about the static equilibrium (docs/model.md)")
                          : app.add_subcommand("equilibrium", "the rest position on level track (docs/model.md)");
    cmd->add_option("assembly", o->file, "the car file (TOML)")->required()->type_name("ASSEMBLY.toml");
    cmd->add_option("--numerics", o->numerics, "listing or exact (default: [solver] numerics)")
        ->check(CLI::IsMember({"listing", "exact"}));
    if (modes) {
      cmd->add_option("--friction", o->friction, "friction linearised as locked (default) or sliding")
          ->check(CLI::IsMember({"locked", "sliding"}));
      cmd->add_flag("--undamped", o->undamped, "drop the damping (undamped natural frequencies)");
      cmd->footer("Examples:\n  railcar modes assemblies/listing_car.toml\n"
                  "  railcar modes assemblies/listing_car.toml --friction sliding --undamped\n"
                  "Exit status: 0 done, 2 bad input, 3 no static equilibrium (the status line says why).\n");
    } else {
      cmd->footer("Example:\n  railcar equilibrium assemblies/listing_car.toml\n"
                  "Exit status: 0 found, 2 bad input, 3 no static equilibrium (the status line says why).\n");
    }
    cmd->callback([o, modes, &action] {
      action = [o, modes] { return modes ? modes_command(words(*o)) : equilibrium_command(words(*o)); };
    });
  }
}

}  // namespace railcar
