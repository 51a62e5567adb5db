// The generated bad-input corpus (docs/robustness.md): one mutation at a time of
// every numeric key of a real car file (assemblies/listing_car.toml) and of its
// truck file (assemblies/trucks/three_piece_truck.toml), over type, NaN,
// infinity, integer overflow, sign and bounds. The expected outcome of each is
// decided from the schema of the key (components/registry.cpp,
// components/schema/solver_schema.cpp, physical_bounds.hpp): a mutation the
// schema allows must load; any other must fail with a
// `file:line:col: error:` line on the mutated line that names the key and says
// what was wrong. In-process (load_assembly / load_assembly_text): fast.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "components/registry.hpp"
#include "components/schema/number_format.hpp"
#include "components/schema/physical_bounds.hpp"
#include "components/schema/solver_schema.hpp"
#include "core/loader/toml_loader.hpp"

namespace railcar {
namespace {

namespace fs = std::filesystem;

const fs::path kAssemblies = RAILCAR_ASSEMBLIES_DIR;
const char* const kCar = "listing_car.toml";
const char* const kTruck = "trucks/three_piece_truck.toml";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One mutation: the text replacing a value, and what loading must give.
struct Mutation {
  std::string file;   // kCar or kTruck
  int line = 0;       // 1-based, of the value
  int begin = 0, end = 0;  // 1-based columns [begin, end) of the value's text
  std::string key, text;
  std::optional<std::string> error;  // regex the message must match; empty: it must load
  std::string name() const { return file + ":" + std::to_string(line) + " " + key + " = " + text; }
};
void PrintTo(const Mutation& m, std::ostream* os) { *os << m.name(); }

std::string quoted(const std::string& key) { return "key '" + key + "': "; }

/// The number a value stands for: a literal or "$NAME" / "-$NAME" of `params`.
std::optional<double> resolve(const toml::node& n, const toml::table* params) {
  if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
  if (n.is_floating_point()) return n.as_floating_point()->get();
  if (const auto* s = n.as_string(); s && params) {
    std::string t = s->get();
    const bool neg = t.rfind("-$", 0) == 0;
    if (!neg && t.rfind("$", 0) != 0) return std::nullopt;
    const auto* v = params->get(t.substr(neg ? 2 : 1));
    if (!v) return std::nullopt;
    const auto x = resolve(*v, nullptr);
    return x ? std::optional<double>(neg ? -*x : *x) : std::nullopt;
  }
  return std::nullopt;
}

class Generator {
 public:
  explicit Generator(std::vector<Mutation>& out) : out_(out) {}

  void file(const std::string& name) {
    file_ = name;
    const toml::table root = toml::parse(read_text(kAssemblies / name), name);
    const toml::table* params = root.get_as<toml::table>("parameters");
    if (params)
      for (auto&& [k, v] : *params) bounded(v, std::string(k.str()), bounds::kMaxParameter, false);
    if (const auto* init = root.get_as<toml::table>("initial_state"))
      for (auto&& [k, v] : *init) bounded(v, std::string(k.str()), bounds::kMaxInitialOffset, true);
    if (const auto* solver = root.get_as<toml::table>("solver"))
      for (auto&& [k, v] : *solver)
        if (const ParameterSpec* p = solver_schema().find(std::string(k.str()))) schema_number(v, *p, params);
    if (const auto* rail = root.get_as<toml::table>("rail")) {
      if (const auto* n = rail->get("track_class")) {
        common(*n, "track_class");
        add(*n, "track_class", "7", quoted("track_class") + "expected 4, 5 or 6");
      }
      if (const auto* n = rail->get("seed")) common(*n, "seed");
    }
    if (const auto* trucks = root.get_as<toml::array>("truck"))
      for (const auto& el : *trucks)
        if (const auto* n = el.as_table()->get("position")) vector(*n, "position");
    for (const char* section : {"body", "connector", "constraint"}) {
      const auto* arr = root.get_as<toml::array>(section);
      if (!arr) continue;
      for (const auto& el : *arr) {
        const toml::table& t = *el.as_table();
        const RegistryEntry* entry = find_component(t.get_as<std::string>("type")->get());
        ASSERT_NE(entry, nullptr) << name << ": a built-in type";
        for (auto&& [k, v] : t) {
          const std::string key(k.str());
          if (key == "position" || key == "point") vector(v, key);
          else if (const ParameterSpec* p = entry->schema->find(key)) schema_number(v, *p, params);
        }
      }
    }
  }

 private:
  void add(const toml::node& n, const std::string& key, const std::string& text, std::optional<std::string> error) {
    const auto& r = n.source();
    ASSERT_EQ(r.begin.line, r.end.line) << file_ << ": one-line values";
    out_.push_back({file_, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column),
                    static_cast<int>(r.end.column), key, text, std::move(error)});
  }

  /// Type, NaN, infinities and an integer beyond 2^53: wrong for every number.
  void common(const toml::node& n, const std::string& key) {
    const std::string k = quoted(key);
    add(n, key, "\"oops\"", k + "expected a number");
    add(n, key, "true", k + "expected a number");
    add(n, key, "nan", k + "value nan is not a finite number");
    add(n, key, "inf", k + "value inf is not a finite number");
    add(n, key, "-inf", k + "value -inf is not a finite number");
    add(n, key, "9007199254740993", k + "integer 9007199254740993 is beyond \\+-2\\^53");
  }

  /// A [parameters] or [initial_state] entry: |x| <= bound. The bound itself
  /// loads where nothing else reads the value as a component's (the initial
  /// state); a parameter that large breaks the ranges of the keys that use it.
  void bounded(const toml::node& n, const std::string& key, double bound, bool bound_loads) {
    common(n, key);
    const std::string beyond = exact(bound * 10);
    add(n, key, beyond, quoted(key) + "value " + std::regex_replace(beyond, std::regex("\\+"), "\\+") +
                            " is beyond the bound");
    if (bound_loads) add(n, key, exact(bound), std::nullopt);
  }

  void schema_number(const toml::node& n, const ParameterSpec& p, const toml::table* params) {
    common(n, p.key);
    const std::string k = quoted(p.key);
    const std::string range = k + "value .* out of range";
    if (const auto v = resolve(n, params)) {
      // The other sign: allowed exactly when the schema's range holds it.
      const double neg = -*v;
      add(n, p.key, exact(neg), p.in_range(neg) ? std::nullopt : std::optional<std::string>(range));
    }
    if (std::isfinite(p.max)) add(n, p.key, exact(p.max * 2 + 1), range);
    if (std::isfinite(p.min)) add(n, p.key, exact(p.min - std::abs(p.min) - 1), range);
    if (std::isfinite(p.max) && !p.integer) add(n, p.key, exact(p.max), std::nullopt);  // the bound is inclusive
    if (p.integer && p.in_range(1.5)) add(n, p.key, "1.5", k + "expected a whole number");
  }

  void vector(const toml::node& n, const std::string& key) {
    const std::string k = quoted(key);
    add(n, key, "[1.0, 2.0]", k + "expected \\[x, y, z\\]");
    add(n, key, "\"oops\"", k + "expected \\[x, y, z\\]");
    add(n, key, "[1e9, 0.0, 0.0]", k + "coordinate 1e\\+09 m is beyond");
    add(n, key, "[nan, 0.0, 0.0]", k + "value nan is not a finite number");
    add(n, key, "[0.0, \"oops\", 0.0]", k + "expected a number");
  }

  std::vector<Mutation>& out_;
  std::string file_;
};

std::vector<Mutation> mutations() {
  std::vector<Mutation> out;
  Generator g(out);
  g.file(kCar);
  g.file(kTruck);
  return out;
}

std::string mutated(const Mutation& m) {
  std::istringstream in(read_text(kAssemblies / m.file));
  std::string line, text;
  for (int k = 1; std::getline(in, line); ++k) {
    if (k == m.line) line = line.substr(0, m.begin - 1) + m.text + line.substr(m.end - 1);
    text += line + "\n";
  }
  return text;
}

/// A scratch copy of the car and its truck folder, for the truck-file mutations.
const fs::path& scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("railcar_mutations_" + std::to_string(::getpid()));
    fs::create_directories(d / "trucks");
    fs::copy_file(kAssemblies / kCar, d / kCar, fs::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}

struct ScratchCleanup {
  ~ScratchCleanup() {
    std::error_code ec;
    fs::remove_all(fs::temp_directory_path() / ("railcar_mutations_" + std::to_string(::getpid())), ec);
  }
} cleanup;

class Mutations : public ::testing::TestWithParam<Mutation> {};

TEST_P(Mutations, FailAtTheKeyOrLoadAsTheSchemaSays) {
  const Mutation& m = GetParam();
  LoadResult r;
  std::string shown;
  if (m.file == kCar) {
    shown = kCar;
    r = load_assembly_text(mutated(m), shown, {}, kAssemblies);
  } else {
    shown = (scratch() / kTruck).string();
    std::ofstream(scratch() / kTruck, std::ios::binary | std::ios::trunc) << mutated(m);
    r = load_assembly(scratch() / kCar);
  }
  const std::string text = r.diagnostics.text();
  if (!m.error) {
    EXPECT_TRUE(r.ok()) << m.name() << ": the schema allows it, yet\n" << text;
    return;
  }
  EXPECT_FALSE(r.ok()) << m.name() << " loaded";
  const std::string prefix = shown + ":" + std::to_string(m.line) + ":";
  const std::regex want(*m.error);
  std::istringstream in(text);
  std::string line;
  bool found = false;
  while (std::getline(in, line))
    found = found || (line.rfind(prefix, 0) == 0 && line.find(": error: ") != std::string::npos &&
                      std::regex_search(line, want));
  EXPECT_TRUE(found) << m.name() << ": no line '" << prefix << "<col>: error: ..." << *m.error << "' in\n" << text;
}

std::string name_of(const ::testing::TestParamInfo<Mutation>& info) {
  std::string n = std::to_string(info.index) + "_" + info.param.key;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(ListingCar, Mutations, ::testing::ValuesIn(mutations()), name_of);

// The generator is what it claims: hundreds of mutations over both files, and
// both outcomes (a corpus where everything fails could not tell a valid value).
TEST(MutationCorpus, CoversBothFilesAndBothOutcomes) {
  const auto all = mutations();
  size_t car = 0, truck = 0, valid = 0;
  for (const auto& m : all) {
    (m.file == kCar ? car : truck) += 1;
    valid += m.error ? 0 : 1;
  }
  EXPECT_GE(car, 100u);
  EXPECT_GE(truck, 100u);
  EXPECT_GE(valid, 10u);
  EXPECT_GE(all.size() - valid, 200u);
}

}  // namespace
}  // namespace railcar
