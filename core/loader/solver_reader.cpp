#include "components/schema/solver_schema.hpp"
#include "core/loader/loader_detail.hpp"

namespace railcar {
namespace loader_detail {

void read_solver(FileReader& r, const toml::table& root, AssemblySpec& spec) {
  const auto* t = root.get_as<toml::table>("solver");
  if (!t) return;
  // The numbers and their bounds are declared once (components/schema/solver_schema.cpp).
  const ComponentSchema& schema = solver_schema();
  std::vector<std::string> allowed;
  FileReader::add_schema_keys(schema, allowed);
  r.check_keys(*t, "solver", allowed);
  ParameterValues v;
  r.schema_values(*t, schema, "solver", r.at(*t), v);
  if (const auto it = v.words.find("numerics"); it != v.words.end()) spec.solver.numerics = it->second;
  // start only when given: otherwise load_assembly decides from [initial_state].
  if (t->get("start"))
    if (const auto it = v.words.find("start"); it != v.words.end()) spec.solver.start = it->second;
  const std::pair<const char*, double*> numbers[] = {{"gravity", &spec.solver.gravity},
                                                    {"step", &spec.solver.step},
                                                    {"duration", &spec.solver.duration},
                                                    {"speed", &spec.solver.speed}};
  for (const auto& [key, out] : numbers)
    if (const auto it = v.numbers.find(key); it != v.numbers.end()) *out = it->second;
}
}  // namespace loader_detail
}  // namespace railcar
