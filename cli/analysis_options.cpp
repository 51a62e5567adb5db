#include "cli/analysis_options.hpp"

#include "cli/modes_command.hpp"
#include "core/case/case_options.hpp"

namespace railcar {

std::vector<std::string> words(const AnalysisOptions& o) {
  std::vector<std::string> w = {o.file};
  if (!o.numerics.empty()) w.insert(w.end(), {"--numerics", o.numerics});
  if (!o.friction.empty()) w.insert(w.end(), {"--friction", o.friction});
  if (o.undamped) w.push_back("--undamped");
  if (o.amplitude > 0) w.insert(w.end(), {"--amplitude", exact(o.amplitude)});
  for (const auto& x : o.unsets) w.insert(w.end(), {"--unset", x});
  for (const auto& x : o.sets) w.insert(w.end(), {"--set", x});
  return w;
}

void add_car_options(CLI::App* cmd, std::string& file, std::string& numerics, std::vector<std::string>& sets,
                     std::vector<std::string>& unsets) {
  cmd->add_option("assembly", file, "the car file (TOML)")->required()->type_name("ASSEMBLY.toml");
  cmd->add_option("--numerics", numerics, "listing or exact (default: [solver] numerics)")
      ->check(CLI::IsMember({"listing", "exact"}));
  cmd->add_option("--set", sets, "override a key by dotted path, as for run (repeatable)")->type_name("PATH=VALUE");
  cmd->add_option("--unset", unsets, "remove a key by dotted path, as for run (repeatable)")->type_name("PATH");
}

CLI::Option* add_friction_option(CLI::App* cmd, std::string& friction) {
  return cmd->add_option("--friction", friction,
                         "friction linearised as sliding (default: the wedges carry their rest force, the nests act) "
                         "or locked (the wedges stuck on their 1e9 N/m springs)")
      ->check(CLI::IsMember({"locked", "sliding"}));
}

void add_amplitude_option(CLI::App* cmd, double& amplitude, CLI::Option* friction) {
  cmd->add_option("--amplitude", amplitude,
                  "linearise friction and gaps by their describing functions at this relative displacement amplitude "
                  "[m] across each friction and gap connector, instead of about rest (docs/model.md)")
      ->check(number_in(kMinAmplitude, kMaxAmplitude, "m", "the relative displacement amplitude across each friction "
                        "and gap connector"))
      ->type_name("X")
      ->excludes(friction);
}

}  // namespace railcar
