// The user's private cache folder and the files railcar keeps in it
// (docs/robustness.md, "The compiled kernel's cache" and "Results kept across processes"):
// the compiled kernels (core/kernel/compiled_kernel.cpp) and the static
// equilibria (core/analysis/static_equilibrium.cpp). Whoever can write the
// folder can plant a library railcar runs or a rest it would take for its own,
// so the folder is used only if it is this user's and writable by no one else,
// and a file in it only if it is a regular file (not a link) that only this
// user can write.
#pragma once

#include <sys/stat.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace railcar {

/// Why there is no private cache folder (its message is the whole reason).
class NoPrivateCache : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// RAILCAR_CACHE_DIR, else $XDG_CACHE_HOME/railcar, else ~/.cache/railcar,
/// its last component created with mode 0700. Nothing else: a fixed folder in
/// the temp folder is one another local user can create first. Throws
/// NoPrivateCache unless it is a folder this user owns and can write, and that
/// neither its group nor others can write.
std::filesystem::path private_cache_dir();

/// Why `st` (of `what`) is not this user's alone, or "".
std::string not_private(const struct stat& st, const std::string& what);

/// The content of `file` if it is a regular file (opened without following a
/// link) that this user owns and no one else can write, of at most `max_bytes`;
/// nothing otherwise (missing, a link, another's, too large, unreadable).
std::optional<std::string> read_private_file(const std::filesystem::path& file, std::uintmax_t max_bytes);

/// Writes `text` to `file` in the cache folder as this user's alone (mode
/// 0600): through a temporary of this process's own name, created exclusively,
/// and a rename, so that a concurrent reader sees the old file or the whole new
/// one. False if it could not (nothing is left behind).
bool write_private_file(const std::filesystem::path& file, const std::string& text);

/// The code this process runs, as bytes: the GNU build-id of every object
/// loaded when the program started (the executable and its shared libraries:
/// libm, libstdc++, libc, ...; a build-id is a hash of the object's whole
/// content, so a rebuilt object has another), and the CPU features by which
/// those libraries choose their implementations (libm's FMA and AVX2 variants).
/// Empty if an object has no build-id: then nothing computed by this code may
/// be taken from a file another process wrote.
const std::string& code_identity();

/// Results kept across processes (docs/robustness.md, "Results kept across
/// processes"): DIR/KIND-HASH.bin in the private cache folder, holding the
/// whole key (code_identity(), then `key`) and the payload. read_kept returns
/// the payload only from a file read_private_file accepts whose key is this
/// one byte for byte (the hash names the file, never decides), and refreshes
/// its time; nothing when there is no identity or folder, or when
/// RAILCAR_RESULT_CACHE=0 (every process computes everything itself).
/// write_kept writes it (write_private_file) and keeps the `keep` most
/// recently used files of its kind. Both are silent: a result not kept is
/// computed again.
std::optional<std::string> read_kept(const std::string& kind, const std::string& key, std::uintmax_t max_bytes);
/// Whether results may be kept at all (an identity, RAILCAR_RESULT_CACHE is not
/// 0): a caller need not gather what write_kept would drop.
bool results_kept();
void write_kept(const std::string& kind, const std::string& key, const std::string& payload, std::size_t keep);

/// This machine's name ('/' made '_'), in temporary file names: in a cache
/// folder shared by machines (a network file system), two processes may have
/// the same pid.
std::string host_name();

/// std::hash of `bytes` as 16 hex digits (a file name; a hit is confirmed by
/// comparing the whole key, never by the hash alone).
std::string hex_hash(const std::string& bytes);

}  // namespace railcar
