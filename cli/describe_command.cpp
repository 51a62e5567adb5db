// railcar describe ASSEMBLY.toml: what the loader and assembler made of a car
// file (docs/cli.md): the DOF table, the bodies and connectors with their
// parameters and where each is defined, the total weight and the static axle
// loads (the weight shared evenly, and at the static equilibrium).
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "core/analysis/static_equilibrium.hpp"
#include "core/case/case_options.hpp"
#include "cli/commands.hpp"
#include "core/util/exit_codes.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/run/run.hpp"

namespace railcar {

namespace {

struct DescribeOptions {
  CaseOptions c;
  bool no_equilibrium = false;
};

std::string where(const SourcePos& p) { return p.file + ":" + std::to_string(p.line); }

std::string parameters_text(const ParameterValues& v) {
  std::string s;
  for (const auto& [k, x] : v.numbers) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s=%g", k.c_str(), x);
    s += (s.empty() ? "" : " ") + std::string(buf);
  }
  for (const auto& [k, w] : v.words) s += (s.empty() ? "" : " ") + k + "=" + w;
  return s;
}

std::string point_text(const Eigen::Vector3d& p) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", p.x(), p.y(), p.z());
  return buf;
}

void print_connector(const ComponentSpec& c, const std::string& type, const ParameterValues& values) {
  const std::string other = c.rail.empty() ? c.b : "rail " + c.rail;
  std::printf("  %-30s %-18s %s -> %s at %s%s\n      %s\n      (%s)\n", c.name.c_str(), type.c_str(), c.a.c_str(),
              other.c_str(), point_text(c.position).c_str(), c.direction.empty() ? "" : (" " + c.direction).c_str(),
              parameters_text(values).c_str(), where(c.pos).c_str());
}

int describe_main(const DescribeOptions& o) {
  CaseOptions c = o.c;
  c.kernel = "generic";  // nothing is integrated: no need to compile a kernel
  const LoadedCase lc = load_case(c);
  const AssemblySpec& spec = lc.spec;
  const Model& m = *lc.model;
  std::printf("railcar describe: %s\n", spec.file.c_str());
  if (!spec.description.empty()) std::printf("  %s\n", spec.description.c_str());
  std::printf("  %d DOFs (%d independent, %d constrained), %s numerics, rail %s\n\n", m.nq, m.ni, m.nq - m.ni,
              spec.solver.numerics.c_str(), rail_name(spec).c_str());

  std::vector<char> independent(static_cast<size_t>(m.nq), 0);
  for (int k : m.indep_full) independent[static_cast<size_t>(k)] = 1;
  std::printf("DOFs (state index, name, independent or constrained; rates are index + %d):\n", m.nq);
  for (int k = 0; k < m.nq; ++k)
    std::printf("  %3d  %-36s %s\n", k + 1, m.dof_names[static_cast<size_t>(k)].c_str(),
                independent[static_cast<size_t>(k)] ? "independent" : "constrained");

  std::printf("\nBodies (name, type, position [m], parameters, source):\n");
  for (const auto& b : spec.bodies)
    std::printf("  %-30s %-18s %s\n      %s\n      (%s)\n", b.name.c_str(), b.type().c_str(), point_text(b.position).c_str(),
                parameters_text(b.values).c_str(), where(b.pos).c_str());

  if (!m.points.empty()) {
    std::printf("\nPoints (channels point.<body>.<point>.*; a carbody's are its ride-quality points, docs/assembly-format.md):\n");
    for (const BodyPoint& p : m.points)
      std::printf("  %-30s %s%s\n", (p.body + "." + p.name).c_str(), point_text(p.position).c_str(),
                  p.carbody ? "  (carbody: ride indices)" : "");
  }

  std::printf("\nConnectors (name, type, a -> b, point [m] and direction, parameters, source):\n");
  for (const auto& k : spec.connectors) print_connector(k, k.type(), k.values);
  for (const auto& pc : spec.plugin_connectors) {
    ParameterValues v = pc.base.values;
    print_connector(pc.base, pc.law->type + " (plugin)", v);
  }
  if (!spec.constraints.empty()) {
    std::printf("\nConstraints:\n");
    for (const auto& k : spec.constraints) {
      std::string on;
      for (const auto& w : k.wheelsets) on += (on.empty() ? "" : ", ") + w;
      std::printf("  %-30s %s: %s on %s  (%s)\n", k.name.c_str(), k.type().c_str(), k.sideframe.c_str(), on.c_str(),
                  where(k.pos).c_str());
    }
  }

  const double weight = total_weight(m);
  const size_t axles = m.axle_x.size();
  std::printf("\nTotal weight %.1f kN (%.0f kg at g = %g m/s^2)\n", weight / 1e3, weight / spec.solver.gravity,
              spec.solver.gravity);
  if (axles == 0) return kExitCompleted;
  std::printf("Static axle load, shared evenly: %.1f kN (total weight / %zu axles)\n", weight / 1e3 / static_cast<double>(axles), axles);
  if (o.no_equilibrium) return kExitCompleted;
  const EquilibriumResult eq = static_equilibrium(m);
  std::printf("Static equilibrium: %s\n", eq.status.c_str());
  if (!eq.found) return kExitCompleted;  // describing still worked; `railcar equilibrium` says more
  std::map<std::string, std::string> axle_of;  // connector -> its body a (a wheel/rail contact's wheelset)
  for (const auto& k : spec.connectors) axle_of[k.name] = k.a;
  std::map<std::string, double> load;
  std::vector<std::string> order;
  for (const auto& r : eq.connectors)
    if (r.group == ReportGroup::wheel_rail_contact && r.row_index == 0) {  // the wheels' loads, by their law's declared group
      const std::string& axle = axle_of[r.name];
      if (!load.count(axle)) order.push_back(axle);
      load[axle] += r.force;
    }
  for (const auto& a : order) std::printf("  %-30s %.1f kN at rest\n", a.c_str(), load[a] / 1e3);
  return kExitCompleted;
}

}  // namespace

void add_describe_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<DescribeOptions>();
  CLI::App* cmd = app.add_subcommand("describe", "list the DOFs, bodies, connectors, weight and static axle loads of a car");
  o->c.kernel = "generic";
  cmd->add_option("assembly", o->c.file, "the car file (TOML)")->required()->type_name("ASSEMBLY.toml");
  cmd->add_option("--set", o->c.load.sets, "override a key by dotted path, as for run (repeatable)")->type_name("PATH=VALUE")
      ->allow_extra_args(false);
  cmd->add_option("--unset", o->c.load.unsets, "remove a key, table or named entry by dotted path, before any --set (repeatable; docs/assembly-format.md)")->type_name("PATH")
      ->allow_extra_args(false);
  cmd->add_option("--numerics", o->c.numerics, "listing or exact")->check(CLI::IsMember({"listing", "exact"}));
  cmd->add_flag("--no-equilibrium", o->no_equilibrium, "skip the static equilibrium (axle loads at rest)");
  cmd->footer("Examples:\n  railcar describe assemblies/listing_car.toml\n"
              "  railcar describe assemblies/listing_car.toml --set parameters.MC=80000\n"
              "Exit status: 0 done, 2 bad input.\n");
  cmd->callback([o, &action] { action = [o] { return describe_main(*o); }; });
}

}  // namespace railcar
