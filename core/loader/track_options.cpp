#include <algorithm>
#include <cctype>

#include "core/loader/loader_detail.hpp"
#include "core/loader/set_override.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/util/shown_text.hpp"

namespace railcar {
namespace loader_detail {

/// --track NAME and --track-param key=value (cli/): written into the [rail]
/// table as if the file had them, with source positions "--track:1:C" and
/// "--track-param:N:C" (N = which --track-param, C = the column in its text).
void apply_track_options(toml::table& root, const LoadOptions& o, Diagnostics& diag) {
  if (!o.track.empty()) {
    // Checked before it is written into TOML text: a quote could add keys, a path would name a file.
    if (!plain_plugin_name(o.track)) {
      // Appended, not "'" + shown_text(...): GCC 12 warns falsely (-Wrestrict) on a literal plus a temporary string.
      std::string why = "'";
      why += shown_text(o.track);
      why += "' is not a track generator's name: expected the name a plugin registers (letters, digits, '_', '-'), not a path";
      diag.error({"--track", 1, 1}, "", why);
      return;
    }
    toml::table rail;
    try {
      rail = toml::parse("generator = \"" + o.track + "\"", std::string_view("--track"));
    } catch (const toml::parse_error& e) {
      diag.error({"--track", 1, 1}, "", "bad generator name '" + o.track + "'");
      return;
    }
    // The file's [[rail.overlay]] (defects) stay on top of the new track.
    if (const auto* old = root.get_as<toml::table>("rail"))
      if (const auto* overlay = old->get("overlay")) rail.insert_or_assign("overlay", *overlay);
    root.insert_or_assign("rail", std::move(rail));
  }
  if (o.track_params.empty()) return;
  if (!root.get_as<toml::table>("rail")) root.insert_or_assign("rail", toml::table{});
  toml::table& rail = *root.get_as<toml::table>("rail");
  for (size_t i = 0; i < o.track_params.size(); ++i) {
    const std::string& kv = o.track_params[i];
    const int line = static_cast<int>(i) + 1;
    const size_t eq = kv.find('=');
    const std::string key = kv.substr(0, eq);
    const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
    if (eq == std::string::npos || !bare) {
      diag.error({"--track-param", line, 1}, "rail", "expected key=value, got '" + kv + "'");
      continue;
    }
    // Lines before it make the parsed node's line the option's number.
    const std::string pad(i, '\n');
    toml::table one;
    try {
      one = toml::parse(pad + kv, std::string_view("--track-param"));
    } catch (const toml::parse_error&) {
      // Not a TOML value (a bare file name): the text itself, as a string.
      const std::string quoted = toml_string_body(kv.substr(eq + 1));
      try {
        one = toml::parse(pad + key + "=\"" + quoted + "\"", std::string_view("--track-param"));
      } catch (const toml::parse_error&) {
        diag.error({"--track-param", line, 1}, "rail", "cannot read '" + kv + "'");
        continue;
      }
    }
    for (auto&& [k, v] : one) rail.insert_or_assign(k, std::move(v));  // a copy would lose the source position
  }
  if (!rail.get("generator"))
    diag.error({"--track-param", 1, 1}, "rail", "--track-param needs a track generator (--track NAME or [rail] generator)");
}
}  // namespace loader_detail
}  // namespace railcar
