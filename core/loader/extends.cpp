#include "core/loader/loader_detail.hpp"

#include <algorithm>
#include <fstream>
#include <set>

namespace railcar {
namespace loader_detail {

namespace {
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
  if (fs::is_directory(path, ec)) {
    diag.error(where, "", "cannot read assembly file '" + shown + "': it is a directory");
    return std::nullopt;
  }
  if (!fs::is_regular_file(path, ec)) {  // a pipe or a device: reading could block for ever
    diag.error(where, "", "cannot read assembly file '" + shown + "': not a regular file");
    return std::nullopt;
  }
  if (!std::ifstream(path)) {  // TOML++ would call this a syntax error
    diag.error(where, "", "cannot read assembly file '" + shown + "' (no read permission?)");
    return std::nullopt;
  }
  try {
    toml::table t = toml::parse_file(path.string());
    if (g_read_files) g_read_files->files.push_back(path.string());
    return t;
  } catch (const toml::parse_error& e) {
    diag.error(pos_of(e.source(), shown), "", std::string("TOML syntax: ") + std::string(e.description()));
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
    if (k.str() == "extends") continue;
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

/// Follows `root`'s chain of `extends` (each relative to the folder of the file
/// holding it; `dir` for root's), iteratively, and merges every overlay over its
/// base. `chain` holds the files already on the chain (identities): a file that
/// extends one of them is a cycle, reported before it is read again. Linear in
/// the chain's length (a set for the cycle check, no recursion).
std::optional<toml::table> follow_extends(toml::table root, const std::string& shown, const fs::path& dir,
                                          Diagnostics& diag, std::vector<fs::path>& chain) {
  std::set<fs::path> seen(chain.begin(), chain.end());
  std::vector<toml::table> overlays;  // root first, then each file's base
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
    current = std::move(*base);
    current_shown = next.string();
    current_dir = next.parent_path();
  }
  // `current` is the deepest base: each overlay goes over it, nearest first.
  for (auto it = overlays.rbegin(); it != overlays.rend(); ++it) merge_into(current, *it);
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
    diag.error(pos_of(e.source(), origin.text_name), "", std::string("TOML syntax: ") + std::string(e.description()));
    return std::nullopt;
  }
  return follow_extends(std::move(root), origin.text_name, origin.text_dir, diag, chain);
}

}  // namespace loader_detail
}  // namespace railcar
