#include "core/loader/loader_detail.hpp"
#include "core/loader/set_override.hpp"

#include "core/util/file_text.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace railcar {
namespace loader_detail {

namespace {

/// TOML++'s description of a syntax error, in the words of our other messages:
/// "Error while parsing table header: expected ']', saw '\n'" becomes
/// "table header: expected ']', saw the end of the line". The position is the
/// diagnostic's own.
std::string syntax_message(std::string_view description) {
  std::string d(description);
  const std::string lead = "Error while parsing ";
  if (d.rfind(lead, 0) == 0) d.erase(0, lead.size());
  for (const auto& [raw, words] : {std::pair<std::string, std::string>{"'\\n'", "the end of the line"},
                                   {"'\\r'", "a carriage return"},
                                   {"'\\t'", "a tab"}})
    for (size_t at; (at = d.find(raw)) != std::string::npos;) d.replace(at, raw.size(), words);
  // A consist that kept its [car] description beside its [[car]] entries (TOML allows one of the two).
  if (d.find("existing table 'car' as array-of-tables") != std::string::npos)
    d += "; a consist's description is [consist] description = \"...\" ([car] is then the list of [[car]] entries)";
  return "TOML syntax: " + d;
}
thread_local ReadFiles* g_read_files = nullptr;
}  // namespace

ReadFiles::ReadFiles() : outer_(g_read_files) { g_read_files = this; }
ReadFiles::~ReadFiles() { g_read_files = outer_; }

std::optional<toml::table> parse(const fs::path& path, const std::string& shown, Diagnostics& diag,
                                 const SourcePos& referenced_at) {
  const SourcePos where = referenced_at.file.empty() ? SourcePos{shown, 1, 1} : referenced_at;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    // ec: why it cannot even be looked at (a symbolic link loop); else it is not there.
    diag.error(where, "", "cannot open assembly file '" + shown + "'" + (ec ? ": " + ec.message() : ""));
    return std::nullopt;
  }
  // The one bounded reader (core/util/file_text.hpp): a directory, a pipe or a
  // device is refused (reading one could block or never end), as is a huge file.
  std::string text;
  try {
    text = read_file_text(path, kMaxAssemblyFileBytes);
  } catch (const UnreadableFile& e) {
    diag.error(where, "", "cannot read assembly file '" + shown + "': " + e.reason());
    return std::nullopt;
  }
  try {
    toml::table t = toml::parse(text, path.string());
    if (g_read_files) g_read_files->files.push_back(path.string());
    return t;
  } catch (const toml::parse_error& e) {
    diag.error(pos_of(e.source(), shown), "", syntax_message(e.description()));
    return std::nullopt;
  }
}

/// `extends = "base.toml"`: the base is read first and this file's tables are
/// merged over it (tables key by key, arrays such as [[truck]] replaced whole).
/// Nodes are moved, not copied: a TOML++ copy loses the node's source position.
/// `top`: an overlay's [rail] that names a `type` or `generator` replaces the
/// base's whole (a new rail input; the base's keys belong to the old one).
void merge_into(toml::table& base, toml::table& over, bool top = true) {
  for (auto&& [k, v] : over) {
    if (k.str() == "extends" || k.str() == "remove") continue;
    auto* bt = base.get_as<toml::table>(k.str());
    const bool new_rail = top && k.str() == "rail" && v.is_table() &&
                          (v.as_table()->contains("type") || v.as_table()->contains("generator"));
    if (bt && v.is_table() && !new_rail)
      merge_into(*bt, *v.as_table(), false);
    else
      base.insert_or_assign(k, std::move(v));
  }
}

/// The file's identity for cycle checks: the same file by any path.
fs::path identity(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

/// " -> " joined file names of a chain, for cycle messages.
std::string chain_text(const std::vector<fs::path>& chain, const fs::path& last) {
  std::string s;
  for (const auto& p : chain) s += p.filename().string() + " -> ";
  return s + last.filename().string();
}

namespace {

/// A key path in the --set syntax (`initial_state."carbody.bending"`), by the
/// one parser of dotted paths (core/loader/set_override.hpp); empty on a malformed path.
std::vector<std::string> split_key_path(const std::string& text) {
  DottedPath p = parse_dotted_path(text, false);
  return p.ok ? std::move(p.segments) : std::vector<std::string>{};
}

/// The names of the entries of an array of tables, for messages.
std::string entry_list(const toml::array& arr) {
  std::string s;
  for (const auto& el : arr)
    if (const auto* t = el.as_table())
      if (const auto* n = t->get_as<std::string>("name")) s += (s.empty() ? "" : ", ") + n->get();
  return s;
}

/// An overlay's `remove = ["PATH", ...]`: each key (or table, or named entry of
/// an array of tables: `connector.sidebearer_left_lead`) is erased from the
/// base before the overlay's own tables are merged over it. A path the base
/// does not have is an error at the path's position in the overlay.
void remove_keys(toml::table& base, const toml::node& list, const std::string& shown, Diagnostics& diag) {
  const auto* arr = list.as_array();
  if (!arr) {
    diag.error(pos_of(list.source(), shown), "", "key 'remove': expected an array of key paths, e.g. remove = "
                                                 "['initial_state.\"carbody.bending\"', 'body.carbody.torsion_damping']");
    return;
  }
  for (const auto& el : *arr) {
    const SourcePos at = pos_of(el.source(), shown);
    const auto* str = el.as_string();
    const std::vector<std::string> path = str ? split_key_path(str->get()) : std::vector<std::string>{};
    if (path.empty()) {
      diag.error(at, "", "key 'remove': expected a dotted key path (section.key, body.<name>.<key>)");
      continue;
    }
    const std::string shown_path = "'" + str->get() + "'";
    toml::table* t = &base;
    std::string missing;
    for (size_t i = 0; i + 1 < path.size() && missing.empty(); ++i) {
      toml::node* child = t->get(path[i]);
      if (!child) {
        missing = "the base has no '" + path[i] + "'";
      } else if (auto* entries = child->as_array(); entries && entries->is_array_of_tables()) {
        toml::table* entry = nullptr;
        for (auto& e : *entries)
          if (auto* et = e.as_table())
            if (const auto* n = et->get_as<std::string>("name"); n && n->get() == path[i + 1]) entry = et;
        if (!entry) {
          missing = "the base's [[" + path[i] + "]] has no entry named '" + path[i + 1] + "' (it has: " +
                    entry_list(*entries) + "; a truck's components are in its own file)";
        } else if (i + 2 == path.size()) {  // the entry itself
          for (auto it = entries->begin(); it != entries->end(); ++it)
            if (it->as_table() == entry) {
              entries->erase(it);
              break;
            }
          t = nullptr;
          break;
        } else {
          t = entry;
          ++i;
        }
      } else if (child->is_table()) {
        t = child->as_table();
      } else {
        missing = "'" + path[i] + "' is a value, not a table";
      }
    }
    if (!missing.empty()) {
      diag.error(at, "", "key 'remove': cannot remove " + shown_path + ": " + missing);
      continue;
    }
    if (!t) continue;  // a whole entry, removed above
    if (!t->erase(path.back()))
      diag.error(at, "", "key 'remove': cannot remove " + shown_path + ": the base has no key '" + path.back() + "' there");
  }
}

/// Follows `root`'s chain of `extends` (each relative to the folder of the file
/// holding it; `dir` for root's), iteratively, and merges every overlay over its
/// base. `chain` holds the files already on the chain (identities): a file that
/// extends one of them is a cycle, reported before it is read again. Linear in
/// the chain's length (a set for the cycle check, no recursion).
std::optional<toml::table> follow_extends(toml::table root, const std::string& shown, const fs::path& dir,
                                          Diagnostics& diag, std::vector<fs::path>& chain) {
  std::set<fs::path> seen(chain.begin(), chain.end());
  std::vector<toml::table> overlays;  // root first, then each file's base
  std::vector<std::string> overlay_shown;
  toml::table current = std::move(root);
  std::string current_shown = shown;
  fs::path current_dir = dir;
  while (const auto* ext = current.get("extends")) {
    const SourcePos ext_pos = pos_of(ext->source(), current_shown);
    if (!ext->is_string()) {
      diag.error(ext_pos, "", "key 'extends': expected a file name");
      return std::nullopt;
    }
    if (chain.size() >= kMaxExtendsChain) {
      diag.error(ext_pos, "", "key 'extends': the chain of overlays has more than " +
                                  std::to_string(kMaxExtendsChain) + " files (the limit)");
      return std::nullopt;
    }
    const fs::path next = current_dir / ext->as_string()->get();
    const fs::path id = identity(next);
    if (seen.count(id)) {
      diag.error(ext_pos, "", "key 'extends': a cycle of overlays (" + chain_text(chain, id) + ")");
      return std::nullopt;
    }
    seen.insert(id);
    chain.push_back(id);
    auto base = parse(next, next.string(), diag, ext_pos);
    if (!base) return std::nullopt;
    overlays.push_back(std::move(current));
    overlay_shown.push_back(current_shown);
    current = std::move(*base);
    current_shown = next.string();
    current_dir = next.parent_path();
  }
  // `current` is the deepest base: each overlay goes over it, nearest first.
  // An overlay's `remove` applies to the base as merged so far, before its own tables.
  if (const auto* r = current.get("remove")) {
    diag.error(pos_of(r->source(), current_shown), "",
               "key 'remove': only an overlay (a file with `extends`) removes keys, from its base");
    return std::nullopt;
  }
  const size_t errors = diag.list().size();
  for (size_t k = overlays.size(); k-- > 0;) {
    if (const auto* r = overlays[k].get("remove")) remove_keys(current, *r, overlay_shown[k], diag);
    merge_into(current, overlays[k]);
  }
  if (diag.list().size() != errors) return std::nullopt;
  return current;
}

}  // namespace

std::optional<toml::table> parse_with_extends(const fs::path& path, Diagnostics& diag, const SourcePos& at,
                                              std::vector<fs::path>& chain) {
  chain.push_back(identity(path));
  auto root = parse(path, path.string(), diag, at);
  if (!root) return std::nullopt;
  return follow_extends(std::move(*root), path.string(), path.parent_path(), diag, chain);
}

std::optional<toml::table> parse_text_with_extends(std::string_view text, const Origin& origin, Diagnostics& diag,
                                                   std::vector<fs::path>& chain) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(origin.text_name));
  } catch (const toml::parse_error& e) {
    diag.error(pos_of(e.source(), origin.text_name), "", syntax_message(e.description()));
    return std::nullopt;
  }
  return follow_extends(std::move(root), origin.text_name, origin.text_dir, diag, chain);
}

}  // namespace loader_detail
}  // namespace railcar
