#include "cli/equilibrium_command.hpp"

#include <cstdio>

#include "cli/car_arguments.hpp"
#include "core/analysis/static_equilibrium.hpp"

namespace railcar {

int equilibrium_command(const std::vector<std::string>& args) {
  const char* usage = "usage: railcar equilibrium ASSEMBLY.toml [--numerics listing|exact] [--set PATH=VALUE]...\n";
  return car_command(usage, [&] {
    const CarArguments p = read_car_arguments(args, [](const std::string&, const auto&) { return false; });
    const auto model = load_car(p);
    if (!model) return 2;  // bad input (docs/cli.md exit statuses)
    const Model& m = model->model;
    std::printf("railcar equilibrium: %s, %d DOFs (%d independent), %s numerics\n", p.file.c_str(), m.nq, m.ni,
                m.numerics == Numerics::listing ? "listing" : "exact");
    const EquilibriumResult r = static_equilibrium(m);
    std::fputs(equilibrium_report(m, r).c_str(), stdout);
    return r.found ? 0 : 3;  // no rest: a computation that failed, like a failed run
  });
}

}  // namespace railcar
