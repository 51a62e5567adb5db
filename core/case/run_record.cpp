#include "core/case/run_record.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>

#include "core/case/recorded_defaults.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/util/exact_number.hpp"
#include "core/util/file_text.hpp"

#ifndef RAILCAR_VERSION
#define RAILCAR_VERSION "unknown"
#endif

namespace railcar {

/// The git revision of HEAD at the last build (the generated source of
/// cmake/git_revision.cmake, core/CMakeLists.txt).
const char* git_revision_text();

namespace {

Json optional_value(const std::optional<double>& v) { return v ? json_value(*v) : Json(nullptr); }

std::uint64_t fnv1a64(std::uint64_t h, unsigned char byte) { return (h ^ byte) * 1099511628211ull; }
constexpr std::uint64_t kFnvBasis = 1469598103934665603ull;  // FNV-1a 64 offset basis

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

/// A plugin in use: what it provides, its versions and its library's hash.
Json plugin_entry(const std::string& provides, const std::string& library, const std::string& plugin,
                  const std::string& version) {
  return Json{{"provides", provides},
              {"plugin", plugin},
              {"version", version},
              {"library", library},
              {"library_fnv1a64", file_fnv1a64(library)}};
}

}  // namespace

std::string railcar_version() { return RAILCAR_VERSION; }
std::string railcar_git_revision() { return git_revision_text(); }

std::string file_fnv1a64(const std::string& path, std::string* why_not) {
  std::uint64_t h = kFnvBasis;
  try {
    read_file_chunks(path, kMaxTextFileBytes, [&](const char* p, std::size_t n) {
      for (std::size_t i = 0; i < n; ++i) h = fnv1a64(h, static_cast<unsigned char>(p[i]));
    });
  } catch (const UnreadableFile& e) {
    if (why_not) *why_not = e.reason();
    return "";
  }
  return hex(h);
}

std::vector<std::string> case_arguments(const CaseOptions& o) {
  std::vector<std::string> a = {o.file};
  auto number = [&](const char* flag, const std::optional<double>& v) {
    if (v) a.insert(a.end(), {flag, exact_number(*v, NumberForm::shortest)});
  };
  number("--speed", o.speed);
  number("--duration", o.duration);
  number("--dt", o.dt);
  if (!o.numerics.empty()) a.insert(a.end(), {"--numerics", o.numerics});
  a.insert(a.end(), {"--kernel", o.kernel});
  if (!o.load.track.empty()) a.insert(a.end(), {"--track", o.load.track});
  for (const auto& p : o.load.track_params) a.insert(a.end(), {"--track-param", p});
  for (const auto& u : o.load.unsets) a.insert(a.end(), {"--unset", u});
  for (const auto& s : o.load.sets) a.insert(a.end(), {"--set", s});
  a.insert(a.end(), {"--aar", aar_word(o.aar)});
  if (o.unstable_step) a.emplace_back("--allow-unstable-step");
  if (o.allow_long) a.emplace_back("--allow-long");
  number("--ramp-in", o.ramp_in);
  number("--settle-time", o.settle_time_s);
  if (!o.geometry.empty()) a.insert(a.end(), {"--geometry", o.geometry});
  return a;
}

std::vector<std::string> assembly_files(const AssemblySpec& spec, const std::vector<std::string>& source_files) {
  std::vector<std::string> files;
  std::set<std::string> seen;
  auto add = [&](const std::string& f) {
    if (seen.insert(std::filesystem::path(f).lexically_normal().string()).second) files.push_back(f);
  };
  for (const auto& f : source_files) add(f);
  if (spec.rail.generator_entry)  // a measured CSV and any other file a generator reads
    for (const TextSpec& t : spec.rail.generator_entry->schema.texts)
      if (t.is_path)
        if (const auto w = spec.rail.generator_values.words.find(t.key); w != spec.rail.generator_values.words.end())
          add(w->second);
  return files;
}

Json reproduce_record(const CaseOptions& o, const AssemblySpec& spec, const std::string& kernel,
                      const RerunCommand& command, const std::vector<std::string>& source_files) {
  std::vector<std::string> arguments = case_arguments(o);
  arguments.insert(arguments.end(), command.arguments.begin(), command.arguments.end());
  std::error_code ec;
  const std::filesystem::path cwd = std::filesystem::current_path(ec);

  // Every file with its hash, and one hash over their hashes in order: a change to any of them shows.
  Json files = Json::array();
  std::uint64_t all = kFnvBasis;
  std::vector<std::string> inputs = assembly_files(spec, source_files);
  // The track geometry (--geometry) is an input like them: rerun checks its hash too.
  if (!o.geometry.empty() && std::find(inputs.begin(), inputs.end(), o.geometry) == inputs.end())
    inputs.push_back(o.geometry);
  for (const std::string& f : inputs) {
    const std::string h = file_fnv1a64(f);
    for (const char ch : h + "\n") all = fnv1a64(all, static_cast<unsigned char>(ch));
    files.push_back(Json{{"path", f}, {"fnv1a64", h}});
  }

  Json plugins = Json::array();
  if (const PluginTrackGenerator* g = spec.rail.generator_entry)
    plugins.push_back(plugin_entry("track generator " + g->name, g->library, g->plugin, g->version));
  std::set<std::string> laws;
  for (const PluginConnectorSpec& c : spec.plugin_connectors)
    if (c.law && laws.insert(c.law->type).second)
      plugins.push_back(plugin_entry("connector law " + c.law->type, c.law->library, c.law->plugin, c.law->version));
  Json loaded = Json::array();
  for (const std::string& lib : spec.plugin_libraries) loaded.push_back(Json{{"library", lib}, {"library_fnv1a64", file_fnv1a64(lib)}});

  Json r;
  r["railcar_version"] = RAILCAR_VERSION;
  r["git_revision"] = railcar_git_revision();
  r["command"] = command.command;
  r["cwd"] = ec ? std::string() : cwd.string();
  r["arguments"] = arguments;
  r["assembly"] = o.file;
  r["assembly_fnv1a64"] = file_fnv1a64(o.file);
  r["files_fnv1a64"] = hex(all);
  r["files"] = files;
  r["plugins"] = plugins;
  r["plugin_libraries"] = loaded;
  r["options"] = Json{{"unset", o.load.unsets},
                      {"set", o.load.sets},
                      {"track", o.load.track},
                      {"track_param", o.load.track_params},
                      {"speed", optional_value(o.speed)},
                      {"duration", optional_value(o.duration)},
                      {"dt", optional_value(o.dt)},
                      {"numerics", o.numerics},
                      {"kernel", o.kernel},
                      {"ramp_in", optional_value(o.ramp_in)},
                      {"settle_time", optional_value(o.settle_time_s)},
                      {"aar", aar_word(o.aar)},
                      {"allow_unstable_step", o.unstable_step},
                      {"allow_long", o.allow_long}};
  if (!o.geometry.empty()) r["options"]["geometry"] = o.geometry;  // only then: every other record as before
  // This build's values of the defaults that change results (core/case/recorded_defaults.hpp):
  // a later rerun says which of them changed since.
  r["defaults"] = defaults_record();
  r["resolved"] = Json{{"speed", json_value(spec.solver.speed)},
                       {"dt", json_value(spec.solver.step)},
                       {"duration", json_value(spec.solver.duration)},
                       {"numerics", spec.solver.numerics},
                       {"gravity", json_value(spec.solver.gravity)},
                       {"start", spec.solver.start},
                       {"ramp_in_m", json_value(ramp_in_distance(spec, o.ramp_in))},
                       {"rest_on_track", rests_on_track(spec, o.ramp_in)},
                       {"settle_time_s", json_value(settle_time(o))},
                       {"kernel", kernel},
                       {"plugins", spec.plugin_libraries}};
  return r;
}

std::string reproduce_json(const CaseOptions& o, const AssemblySpec& spec, const std::string& kernel,
                           const RerunCommand& command, const std::vector<std::string>& source_files) {
  return json_text(reproduce_record(o, spec, kernel, command, source_files));
}

}  // namespace railcar
