#include "core/app/run_record.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/rail/reference_tracks.hpp"
#include "core/run/json_text.hpp"

#ifndef RAILCAR_GIT_REVISION
#define RAILCAR_GIT_REVISION "unknown"
#endif
#ifndef RAILCAR_VERSION
#define RAILCAR_VERSION "unknown"
#endif

namespace railcar {

namespace {

std::string json_strings(const std::vector<std::string>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_string(v[i]);
  return s + "]";
}

std::string json_optional(const std::optional<double>& v) { return v ? json_number(*v) : "null"; }

/// The --aar word: to_string's words hyphenated ("twist and roll" -> "twist-and-roll").
std::string aar_word(AarCase c) {
  std::string w = to_string(c);
  std::replace(w.begin(), w.end(), ' ', '-');
  return w;
}

}  // namespace

std::string file_fnv1a64(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return "";
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64 offset basis
  for (std::istreambuf_iterator<char> it(f), end; it != end; ++it) {
    h ^= static_cast<unsigned char>(*it);
    h *= 1099511628211ull;  // FNV prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string reproduce_json(const CaseOptions& o, const AssemblySpec& spec, const std::string& kernel) {
  std::ostringstream j;
  j << "{\"railcar_version\": " << json_string(RAILCAR_VERSION)
    << ", \"git_revision\": " << json_string(RAILCAR_GIT_REVISION)
    << ", \"assembly\": " << json_string(o.file) << ", \"assembly_fnv1a64\": " << json_string(file_fnv1a64(o.file))
    << ", \"options\": {\"set\": " << json_strings(o.load.sets) << ", \"track\": " << json_string(o.load.track)
    << ", \"track_param\": " << json_strings(o.load.track_params) << ", \"speed\": " << json_optional(o.speed)
    << ", \"duration\": " << json_optional(o.duration) << ", \"dt\": " << json_optional(o.dt)
    << ", \"numerics\": " << json_string(o.numerics) << ", \"kernel\": " << json_string(o.kernel)
    << ", \"ramp_in\": " << json_optional(o.ramp_in) << ", \"settle_time\": " << json_optional(o.settle_time_s)
    << ", \"aar\": " << json_string(aar_word(o.aar)) << ", \"allow_unstable_step\": " << (o.unstable_step ? "true" : "false")
    << "}, \"resolved\": {\"speed\": " << json_number(spec.solver.speed) << ", \"dt\": " << json_number(spec.solver.step)
    << ", \"duration\": " << json_number(spec.solver.duration) << ", \"numerics\": " << json_string(spec.solver.numerics)
    << ", \"start\": " << json_string(spec.solver.start) << ", \"ramp_in_m\": " << json_number(ramp_in_distance(spec, o.ramp_in))
    << ", \"settle_time_s\": " << json_number(settle_time(o)) << ", \"kernel\": " << json_string(kernel)
    << ", \"plugins\": " << json_strings(spec.plugin_libraries) << "}}";
  return j.str();
}

}  // namespace railcar
