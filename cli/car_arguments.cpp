#include "cli/car_arguments.hpp"

#include <cstdio>

#include "core/output/bad_input_report.hpp"
#include "core/util/exit_codes.hpp"

namespace railcar {

CarArguments read_car_arguments(const std::vector<std::string>& args, const OwnOption& own) {
  CarArguments p;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&]() {
      if (i + 1 >= args.size()) throw ArgumentError(a + ": missing value");
      return args[++i];
    };
    if (a == "--unset") {
      p.unsets.push_back(next());
    } else if (a == "--set") {
      p.sets.push_back(next());
    } else if (a == "--numerics") {
      p.numerics = next();
      if (p.numerics != "listing" && p.numerics != "exact") throw ArgumentError("--numerics: expected listing or exact");
    } else if (!a.empty() && a[0] == '-') {
      if (!own(a, next)) throw ArgumentError("unknown option '" + a + "'");
    } else if (p.file.empty()) {
      p.file = a;
    } else {
      throw ArgumentError("unexpected argument '" + a + "'");
    }
  }
  if (p.file.empty()) throw ArgumentError("expected ASSEMBLY.toml");
  return p;
}

std::optional<AnalysisModel> load_car(const CarArguments& a) {
  try {
    return load_analysis_model(a.file, a.sets, a.numerics, a.unsets);
  } catch (const BadInput& e) {
    std::fputs(bad_input_report(e).c_str(), stderr);
    return std::nullopt;
  }
}

int car_command(const char* usage, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ArgumentError& e) {
    std::fprintf(stderr, "railcar: error: %s\n%s", e.what(), usage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railcar: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace railcar
