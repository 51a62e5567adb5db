#include "core/loader/set_override.hpp"

#include <algorithm>
#include <cctype>
#include <memory>

#include "core/loader/loader_detail.hpp"
#include "core/loader/toml_loader.hpp"

namespace railcar {

namespace {

const char* const kSource = "--set";
const char* const kUnsetSource = "--unset";
// Arrays of tables entered by an entry's `name`; the first three may also be
// reached in a truck file (as `<name>_<truck>`).
const std::vector<std::string> kNamedSections = {"body", "connector", "constraint", "truck"};

// The assembly's top-level tables: --set names keys inside them, never one whole.
const std::vector<std::string> kSections = {"car",       "parameters", "truck_parameters", "solver",
                                            "rail",      "options",    "initial_state",    "body",
                                            "truck",     "connector",  "constraint",       "plugins"};

// A consist's [[car]] entries are the consist's own (`car.<name>.parameters.<NAME>`), never a truck's.
bool in_trucks_too(const std::string& section) { return section != "truck" && section != "car"; }

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_d = 3;  // as the loader: only close matches (at most 2 edits)
  for (const auto& c : candidates) {
    const int d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

toml::source_region region(int line, int column, size_t length) {
  toml::source_region r;
  r.begin = {static_cast<toml::source_index>(line), static_cast<toml::source_index>(column)};
  r.end = {static_cast<toml::source_index>(line), static_cast<toml::source_index>(column + length)};
  r.path = std::make_shared<const std::string>(kSource);
  return r;
}

/// The first `count` segments, dotted and in quotes ('solver.speed'). Built by
/// appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
std::string joined(const std::vector<std::string>& path, size_t count) {
  std::string s = "'";
  for (size_t i = 0; i < count && i < path.size(); ++i) {
    if (i) s += '.';
    s += path[i];
  }
  return s += "'";
}

/// The name --set enters an entry by: its `name`; a consist's [[car]] also by its prefix (car_address).
std::optional<std::string> entry_key(const toml::table& entry, const std::string& section) {
  if (section == "car") return loader_detail::car_address(entry);
  if (const auto* n = entry.get_as<std::string>("name")) return n->get();
  return std::nullopt;
}

std::vector<std::string> entry_names(const toml::table& root, const std::string& section, const std::string& suffix) {
  std::vector<std::string> names;
  if (const auto* arr = root.get_as<toml::array>(section))
    for (const auto& el : *arr)
      if (const auto* t = el.as_table())
        if (const auto n = entry_key(*t, section)) names.push_back(*n + suffix);
  return names;
}

toml::table* entry_named(toml::array& arr, const std::string& section, const std::string& name) {
  for (auto& el : arr)
    if (auto* t = el.as_table())
      if (const auto n = entry_key(*t, section); n && *n == name) return t;
  return nullptr;
}

}  // namespace

DottedPath parse_dotted_path(const std::string& text, bool until_equals) {
  DottedPath p;
  bool quoted = false, ok = true;
  std::string seg;
  int seg_col = 1;
  for (size_t k = 0; k <= text.size(); ++k) {
    const bool at_end = k == text.size();
    const char ch = at_end ? '.' : text[k];
    if (!at_end && ch == '"') {
      quoted = !quoted;
      continue;
    }
    const bool equals = !at_end && !quoted && ch == '=';
    if (at_end || (!quoted && (ch == '.' || equals))) {
      if ((at_end && until_equals) || (equals && !until_equals)) return p;  // no '=', or one in a lone path
      ok = ok && !seg.empty();
      p.segments.push_back(seg);
      p.columns.push_back(seg_col);
      seg.clear();
      seg_col = static_cast<int>(k) + 2;
      if (equals) {
        p.end = k;
        break;
      }
      continue;
    }
    seg += ch;
  }
  p.ok = ok && !quoted;
  return p;
}

std::string toml_string_body(const std::string& text) {
  std::string body;
  for (char ch : text) body += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  return body;
}

std::string dotted_path_text(const std::vector<std::string>& segments) {
  std::string s;
  for (size_t i = 0; i < segments.size(); ++i) {
    const std::string& seg = segments[i];
    const bool bare = !seg.empty() && std::all_of(seg.begin(), seg.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
    if (i) s += '.';
    s += bare ? seg : "\"" + seg + "\"";
  }
  return s;
}

SetOverrides::SetOverrides(const std::vector<std::string>& texts, Diagnostics& diag,
                           const std::vector<std::string>& unsets)
    : diag_(diag) {
  // --unset PATH: the same path syntax, no value; the key, table or named entry is erased.
  for (size_t i = 0; i < unsets.size(); ++i) {
    Override o;
    o.line = static_cast<int>(i) + 1;
    o.text = unsets[i];
    o.source = kUnsetSource;
    o.remove = true;
    DottedPath p = parse_dotted_path(o.text, false);
    if (!p.ok) {
      diag_.error({kUnsetSource, o.line, 1}, "",
                  "expected a dotted.path (e.g. initial_state.\"carbody.bending\" or body.carbody.torsion_damping), got '" +
                      o.text + "'");
      continue;
    }
    o.path = std::move(p.segments);
    o.column = std::move(p.columns);
    overrides_.push_back(std::move(o));
  }
  for (size_t i = 0; i < texts.size(); ++i) {
    Override o;
    o.line = static_cast<int>(i) + 1;
    o.text = texts[i];
    DottedPath p = parse_dotted_path(o.text, true);
    if (!p.ok) {
      diag_.error({kSource, o.line, 1}, "", "expected dotted.path=value (e.g. solver.speed=12 or body.carbody.mass=9e4), got '" + o.text + "'");
      continue;
    }
    const size_t eq = p.end;
    o.path = std::move(p.segments);
    o.column = std::move(p.columns);
    // The value as TOML, under a stand-in key as long as the path, on line N, so
    // that the value node's position is the option's number and the value's column.
    const std::string pad(i, '\n'), stand_in(eq, 'x');
    try {
      o.holder = toml::parse(pad + stand_in + o.text.substr(eq), std::string_view(kSource));
    } catch (const toml::parse_error&) {
      // Not a TOML value (a bare word or file name): the text itself, as a string.
      const std::string escaped = toml_string_body(o.text.substr(eq + 1));
      try {
        o.holder = toml::parse(pad + stand_in + "=\"" + escaped + "\"", std::string_view(kSource));
      } catch (const toml::parse_error&) {
        diag_.error({kSource, o.line, static_cast<int>(eq) + 2}, "", "cannot read the value in '" + o.text + "'");
        continue;
      }
    }
    overrides_.push_back(std::move(o));
  }
}

SetOverrides::Outcome SetOverrides::apply(toml::table& root, Override& o, const std::vector<std::string>& path) {
  auto fail = [&](size_t seg, const std::string& message) {
    diag_.error({o.source, o.line, o.column[seg]}, "", message);
    return Outcome::error;
  };
  // A whole section or the overlay chain is not one key (docs/assembly-format.md).
  if (!o.remove && path.size() == 1 && path[0] == "extends")
    return fail(0, "'extends' cannot be set: the base file is read before any --set applies (write an overlay "
                   "file that extends this one instead)");
  if (!o.remove && path.size() == 1 && std::find(kSections.begin(), kSections.end(), path[0]) != kSections.end())
    return fail(0, joined(path, 1) + " is a whole table: give a key inside it (" + path[0] + ".<key>=value)");
  toml::table* t = &root;
  bool in_entry = false;  // t is an entry of an array of tables, addressed by its name
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const std::string& seg = path[i];
    const bool named_section =
        t == &root && std::find(kNamedSections.begin(), kNamedSections.end(), seg) != kNamedSections.end();
    toml::node* child = t->get(seg);
    // --unset may name a whole entry (connector.<name>); --set names a key inside one.
    const size_t least = o.remove ? i + 2 : i + 3;
    if (!child && named_section) {
      if (path.size() < least) return fail(i, joined(path, i + 1) + " entries are addressed by name: " + seg + ".<name>.<key>");
      o.section = seg, o.missing_name = path[i + 1];
      return Outcome::missing_entry;
    }
    if (!child && o.remove) return fail(i, "cannot unset " + joined(path, path.size()) + ": the file has no " + joined(path, i + 1));
    if (!child) {
      // A table the file does not have (e.g. [solver]); the loader checks its name.
      t->insert(toml::key(seg, region(o.line, o.column[i], seg.size())), toml::table{});
      child = t->get(seg);
    }
    if (auto* arr = child->as_array()) {
      if (!arr->is_array_of_tables()) return fail(i, joined(path, i + 1) + " is an array of values, not of tables");
      if (path.size() < least) return fail(i, joined(path, i + 1) + " entries are addressed by name: " + seg + ".<name>.<key>");
      toml::table* entry = entry_named(*arr, seg, path[i + 1]);
      if (!entry) {
        o.section = seg, o.missing_name = path[i + 1];
        return Outcome::missing_entry;
      }
      if (o.remove && i + 2 == path.size()) {  // --unset connector.<name>: the whole entry
        for (auto it = arr->begin(); it != arr->end(); ++it)
          if (it->as_table() == entry) {
            arr->erase(it);
            break;
          }
        return Outcome::applied;
      }
      t = entry;
      in_entry = true;
      ++i;
      continue;
    }
    if (!child->is_table()) return fail(i + 1, joined(path, i + 1) + " is a value, not a table");
    t = child->as_table();
    in_entry = false;
  }
  const std::string& key = path.back();
  const size_t last = path.size() - 1;
  if (o.remove) {
    if (path.size() == 1 && path[0] == "extends")
      return fail(0, "'extends' cannot be unset: the base file is read before any --unset applies");
    if (in_entry && key == "name") return fail(last, joined(path, path.size()) + ": an entry's name cannot be unset (unset the entry)");
    if (!t->erase(key)) return fail(last, "cannot unset " + joined(path, path.size()) + ": the file has no key '" + key + "' there");
    return Outcome::applied;
  }
  if (path.size() == 2 && path[0] == "parameters" && !t->get(key)) {
    std::vector<std::string> names;
    for (auto&& [k, v] : *t) names.emplace_back(k.str());
    return fail(last, "unknown parameter '" + key + "'" + did_you_mean(key, names) +
                          " (--set overrides a parameter of the file; it does not add one)");
  }
  if (in_entry && key == "name")
    return fail(last, joined(path, path.size()) + ": an entry is addressed by its name; --set cannot rename it");
  toml::node* value = &o.holder.begin()->second;  // the one stand-in key
  if (value->is_table() || value->is_array_of_tables())
    return fail(last, joined(path, path.size()) + ": a --set value is one key's value, not a table (set the keys "
                      "inside it one by one: " + o.text.substr(0, o.text.find('=')) + ".<key>=value)");
  if (const toml::node* old = t->get(key); old && (old->is_table() || old->is_array_of_tables()) &&
                                             !(value->is_table() || value->is_array_of_tables()))
    return fail(last, joined(path, path.size()) + " is a table: give a key inside it (" + o.text.substr(0, o.text.find('=')) +
                          ".<key>)");
  // Moved, not copied: a TOML++ copy loses the node's source position.
  t->insert_or_assign(toml::key(key, region(o.line, o.column[last], key.size())), std::move(*value));
  return Outcome::applied;
}

void SetOverrides::apply_to_car(toml::table& root) {
  for (const auto& s : kNamedSections)
    for (auto& n : entry_names(root, s, "")) names_[s].push_back(n);
  for (auto& n : entry_names(root, "car", "")) names_["car"].push_back(n);  // a consist's [[car]] (else none)
  for (auto& o : overrides_) o.applied = apply(root, o, o.path) != Outcome::missing_entry;
}

void SetOverrides::apply_to_truck(toml::table& truck_root, const std::string& truck_name) {
  const std::string suffix = "_" + truck_name;
  for (const auto& s : kNamedSections)
    if (in_trucks_too(s))
      for (auto& n : entry_names(truck_root, s, suffix)) names_[s].push_back(n);
  for (auto& o : overrides_) {
    if (o.applied || !in_trucks_too(o.section)) continue;
    const std::string& name = o.missing_name;
    if (name.size() == suffix.size() || !name.ends_with(suffix)) continue;
    std::vector<std::string> path = o.path;
    const auto at = std::find(path.begin(), path.end(), o.section);
    *(at + 1) = name.substr(0, name.size() - suffix.size());
    o.applied = apply(truck_root, o, path) != Outcome::missing_entry;
  }
}

void SetOverrides::report_unapplied() {
  for (auto& o : overrides_) {
    if (o.applied) continue;
    const auto at = std::find(o.path.begin(), o.path.end(), o.section);
    const int column = o.column[static_cast<size_t>(at - o.path.begin()) + 1];
    diag_.error({o.source, o.line, column}, "",
                "no [[" + o.section + "]] named '" + o.missing_name + "'" + did_you_mean(o.missing_name, names_[o.section]));
    o.applied = true;
  }
}

}  // namespace railcar
