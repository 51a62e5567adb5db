#include "components/schema/components_doc.hpp"

#include <cmath>
#include <cstdio>

#include "components/registry.hpp"
#include "components/schema/number_format.hpp"
#include "components/schema/solver_schema.hpp"

namespace railcar {

namespace {
std::string num(double v) { return significant(v, 6); }

std::string parameter_table(const ComponentSchema& c) {
  if (c.parameters.empty()) return "";
  std::string s = "\n| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const auto& p : c.parameters)
    s += "| `" + p.key + "` | " + p.unit + " | " + (p.fallback ? num(*p.fallback) : "required") + " | [" +
         num(p.min) + ", " + num(p.max) + "] | " + p.doc + " |\n";
  return s;
}
}  // namespace

std::string components_markdown() {
  std::string s =
      "# Components\n\n"
      "Generated from the registration table (`components/registry.cpp`) by `railcar_components_doc`; "
      "do not edit by hand. Units are SI; angles in radians. A parameter without a default is required. "
      "Structural keys (`name`, `type`, `position`, `a`, `b`, `point`, `direction`, `rail`, `sideframe`, "
      "`wheelsets`) are described in docs/assembly-format.md.\n";
  const char* headings[] = {"Bodies", "Connectors", "Constraints"};
  for (int kind = 0; kind < 3; ++kind) {
    s += std::string("\n## ") + headings[kind] + "\n";
    for (const auto& e : component_registry()) {
      const ComponentSchema& c = *e.schema;
      if (static_cast<int>(c.kind) != kind) continue;
      s += "\n### `" + c.type + "`\n\n" + c.doc + "\n";
      if (!c.choices.empty())
        for (const auto& [key, words] : c.choices) {
          s += "\nChoice `" + key + "`: ";
          for (size_t i = 0; i < words.size(); ++i) s += (i ? ", " : "") + std::string("`") + words[i] + "`";
          s += " (default `" + words.front() + "`).\n";
        }
      for (const TextSpec& t : c.texts)  // file names and other free text (the profile contact law's profiles)
        s += "\nText `" + t.key + "`" + (t.is_path ? " (a file, relative to the TOML file that names it)" : "") +
             (t.fallback ? ", default `" + *t.fallback + "`" : std::string(", required")) + ": " + t.doc + ".\n";
      s += parameter_table(c);
    }
  }
  // The run settings, with the same bounds the loader checks (docs/robustness.md).
  const ComponentSchema& solver = solver_schema();
  s += "\n## Solver\n\n" + solver.doc + " Choice `numerics`: `exact`, `listing` (default `exact`).\n" +
       parameter_table(solver);
  return s;
}

}  // namespace railcar

namespace railcar {

std::string metric_roles_markdown() {
  // The laws of each declaration, in the connector list's order.
  auto laws_of = [](auto declares) {
    std::string s;
    for (const ConnectorTypeInfo& t : connector_types())
      if (declares(t)) s += (s.empty() ? "" : ", ") + std::string(t.name);
    return s.empty() ? std::string("(none)") : s;
  };
  auto cell = [](const std::string& s) {  // a '|' inside a table cell, escaped
    std::string out;                       // (built anew: an in-place insert drew GCC 12's false -Wrestrict)
    for (char c : s) {
      if (c == '|') out += '\\';
      out += c;
    }
    return out;
  };
  std::string md = "| role | metric names | laws | what is read |\n|---|---|---|---|\n";
  for (const MetricRoleWords& r : kMetricRoleWords)
    md += "| `" + std::string(r.name) + "` | `" + r.part + "_*` | " +
          laws_of([&](const ConnectorTypeInfo& t) { return t.metric_role == r.role; }) + " | " + cell(r.reads) + " |\n";
  md += "\n| report group | laws |\n|---|---|\n";
  for (const ReportGroupWords& g : kReportGroupWords)
    md += "| `" + std::string(g.name) + "` | " +
          laws_of([&](const ConnectorTypeInfo& t) { return t.report_group == g.group; }) + " |\n";
  return md;
}

}  // namespace railcar
