#include "core/loader/loader_detail.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "components/schema/number_format.hpp"
#include "components/schema/physical_bounds.hpp"
#include "core/util/shown_text.hpp"

namespace railcar {

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace loader_detail {

// The node's own file when TOML++ knows it (nodes merged from an `extends` base).
SourcePos pos_of(const toml::source_region& r, const std::string& file) {
  return {r.path ? *r.path : file, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)};
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_d = 3;  // suggest only close matches (at most 2 edits)
  for (const auto& c : candidates) {
    const int d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::optional<double> FileReader::toml_number(const toml::node& n, const std::string& subject,
                                              const std::string& key) {
  if (const auto* i = n.as_integer()) {
    // Beyond 2^53 a TOML integer has no exact double (TOML++ gives none at all).
    const std::int64_t x = i->get();
    if (x > kMaxExactInteger || x < -kMaxExactInteger) {
      diag.error(at(n), subject, "key '" + key + "': integer " + std::to_string(x) + " is beyond +-2^53 = " +
                                     std::to_string(kMaxExactInteger) +
                                     " (not exactly a double); expected a number within the key's range");
      return std::nullopt;
    }
    return static_cast<double>(x);
  }
  // TOML allows nan and inf; no railcar number may be either.
  const double v = n.as_floating_point()->get();
  if (std::isfinite(v)) return v;
  diag.error(at(n), subject, "key '" + key + "': value " + exact(v) + " is not a finite number");
  return std::nullopt;
}

std::optional<double> FileReader::number(const toml::node& n, const std::string& subject,
                                         const std::string& key) {
  command_line_note.clear();
  if (n.is_number()) return toml_number(n, subject, key);
  if (const auto* s = n.as_string()) {
    // "$name" or "-$name": a number from the file's [parameters] (or the truck's overrides).
    const std::string& text = s->get();
    const bool negate = text.rfind("-$", 0) == 0;
    if (negate || text.rfind("$", 0) == 0) {
      const std::string name = text.substr(negate ? 2 : 1);
      const auto it = params.find(name);
      if (it != params.end()) {
        if (const auto p = param_pos.find(name); p != param_pos.end() && p->second.file.rfind("--", 0) == 0)
          command_line_note = " (" + name + " = " + exact(it->second) + " from " + p->second.file + ":" +
                              std::to_string(p->second.line) + ":" + std::to_string(p->second.column) + ")";
        return negate ? -it->second : it->second;
      }
      if (refused_params.count(name)) return std::nullopt;  // its value's error is the root one
      std::vector<std::string> names;
      for (const auto& [k, v] : params) names.push_back(k);
      diag.error(at(n), subject, "key '" + key + "': unknown parameter '" + name + "'" + suggestion(name, names));
      return std::nullopt;
    }
  }
  diag.error(at(n), subject, "key '" + key + "': expected a number or \"$parameter\"");
  return std::nullopt;
}

std::optional<std::string> FileReader::word(const toml::node& n, const std::string& subject,
                                            const std::string& key) {
  if (const auto* s = n.as_string()) return s->get();
  diag.error(at(n), subject, "key '" + key + "': expected a string");
  return std::nullopt;
}

std::optional<Eigen::Vector3d> FileReader::vector3(const toml::node& n, const std::string& subject,
                                                   const std::string& key) {
  const auto* arr = n.as_array();
  if (!arr || arr->size() != 3) {
    diag.error(at(n), subject, "key '" + key + "': expected [x, y, z] in metres");
    return std::nullopt;
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const auto x = number(*arr->get(i), subject, key);
    if (!x) return std::nullopt;
    if (std::abs(*x) > bounds::kMaxLength) {
      diag.error(at(*arr->get(i)), subject, "key '" + key + "': coordinate " + exact(*x) + " m is beyond " +
                                                exact(bounds::kMaxLength) + " m from the car centre");
      return std::nullopt;
    }
    v[i] = *x;
  }
  return v;
}

/// Reads `[parameters]` of this file into params (existing entries, i.e. overrides, win).
void FileReader::read_parameters(const toml::table& root) {
  const auto* t = root.get_as<toml::table>("parameters");
  if (!t) return;
  for (auto&& [k, v] : *t) {
    const std::string key(k.str());
    if (params.count(key)) continue;
    if (!v.is_number()) {
      diag.error(at(v), "parameters", "key '" + key + "': expected a number");
      refused_params.insert(key);
      continue;
    }
    const auto read = toml_number(v, "parameters", key);
    if (!read) {
      refused_params.insert(key);
      continue;
    }
    const double x = *read;
    if (std::abs(x) > bounds::kMaxParameter) {
      diag.error(at(v), "parameters", "key '" + key + "': value " + exact(x) + " is beyond the bound |x| <= " +
                                          exact(bounds::kMaxParameter) + " of any parameter (SI units)");
      refused_params.insert(key);
    } else
      params[key] = x, param_pos[key] = at(v);
  }
}

void FileReader::check_keys(const toml::table& t, const std::string& subject,
                            const std::vector<std::string>& allowed) {
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      diag.error(pos_of(k.source(), file), subject, "unknown key '" + key + "'" + suggestion(key, allowed));
  }
}

bool FileReader::check_name(const toml::node& n, const std::string& name, const std::string& kind_word) {
  // A body's (and so a truck's suffix) names its DOFs `<body>.<dof>`: no dot there.
  const bool dot_ok = kind_word == "connector" || kind_word == "constraint";
  const bool fine = !name.empty() && std::all_of(name.begin(), name.end(), [&](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || (dot_ok && ch == '.');
  });
  if (!fine) {
    const std::string shown = shown_text(name);  // control characters visible: the message stays one line
    diag.error(at(n), kind_word, "key 'name': '" + shown + "' is not a name: expected letters, digits, '_', '-'" +
                                     (dot_ok ? ", '.'" : "") + " only, not empty (names head the CSV columns" +
                                     (dot_ok ? ")" : "; a dot would split the DOF names <body>.<dof>)"));
    return false;
  }
  if (kind_word == "body" && name == "ground") {
    diag.error(at(n), kind_word, "key 'name': 'ground' is reserved for the fixed ground that a connector's b "
                                 "may name; call the body something else");
    return false;
  }
  return true;
}

void FileReader::add_schema_keys(const ComponentSchema& schema, std::vector<std::string>& allowed) {
  for (const auto& p : schema.parameters) allowed.push_back(p.key);
  for (const auto& [key, words] : schema.choices) allowed.push_back(key);
  for (const auto& x : schema.texts) allowed.push_back(x.key);
}

void FileReader::schema_values(const toml::table& t, const ComponentSchema& schema, const std::string& subject,
                               const SourcePos& table_pos, ParameterValues& out) {
  for (const auto& p : schema.parameters) {
    const auto* n = t.get(p.key);
    if (!n) {
      if (p.required()) diag.error(table_pos, subject, "missing required parameter '" + p.key + "' [" + p.unit + "]: " + p.doc);
      continue;
    }
    const auto v = number(*n, subject, p.key);
    if (!v) continue;
    if (!p.in_range(*v)) {
      diag.error(at(*n), subject, "key '" + p.key + "': value " + exact(*v) + " out of range " +
                                      range_text(p.min, p.max, p.unit) + command_line_note);
      continue;
    }
    if (p.integer && std::floor(*v) != *v) {
      diag.error(at(*n), subject, "key '" + p.key + "': expected a whole number, got " + exact(*v));
      continue;
    }
    out.numbers[p.key] = *v;
  }
  for (const auto& [key, words] : schema.choices) {
    const auto* n = t.get(key);
    if (!n) continue;
    std::optional<std::string> w;
    if (const auto* b = n->as_boolean()) w = b->get() ? "true" : "false";  // `vertical = false`
    else w = word(*n, subject, key);
    if (!w) continue;
    if (std::find(words.begin(), words.end(), *w) == words.end()) {
      std::string list;
      for (const auto& x : words) list += (list.empty() ? "" : ", ") + x;
      diag.error(at(*n), subject, "key '" + key + "': '" + *w + "' is not one of " + list);
      continue;
    }
    out.words[key] = *w;
  }
  for (const auto& x : schema.texts) {
    const auto* n = t.get(x.key);
    if (!n) {
      if (!x.fallback) diag.error(table_pos, subject, "missing required parameter '" + x.key + "' (text): " + x.doc);
      continue;
    }
    auto w = word(*n, subject, x.key);
    if (!w) continue;
    if (x.is_path) {
      // Relative to the file holding the key; command-line values ("--track-param") to the working directory.
      const std::string holder = at(*n).file;
      const fs::path path(*w);
      if (path.is_relative() && holder.rfind("--", 0) != 0) w = (origin.dir_of(holder) / path).string();
    }
    out.words[x.key] = *w;
  }
  fill_defaults(schema, out);
}
}  // namespace loader_detail
}  // namespace railcar
