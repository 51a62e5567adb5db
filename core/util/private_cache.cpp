#include "core/util/private_cache.hpp"

#include <fcntl.h>
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <utility>
#include <vector>

#include "core/util/file_text.hpp"

namespace railcar {

namespace fs = std::filesystem;

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

/// The build-ids of the loaded objects, each with its length first; not
/// complete when an object had none.
struct Identity {
  std::string bytes;
  bool complete = true;
};

/// dl_iterate_phdr's callback: the build-id note of one loaded object.
int add_object(struct dl_phdr_info* info, size_t, void* data) {
  auto* id = static_cast<Identity*>(data);
  bool found = false;
  for (int i = 0; i < info->dlpi_phnum && !found; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
    const char* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      ElfW(Nhdr) n;
      std::memcpy(&n, p, sizeof n);
      const char* name = p + sizeof n;
      const char* desc = name + ((n.n_namesz + 3) & ~3u);
      const char* next = desc + ((n.n_descsz + 3) & ~3u);
      if (next > end) break;
      if (n.n_type == NT_GNU_BUILD_ID && n.n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0 && n.n_descsz > 0) {
        id->bytes.append(reinterpret_cast<const char*>(&n.n_descsz), sizeof n.n_descsz);
        id->bytes.append(desc, n.n_descsz);
        found = true;
        break;
      }
      p = next;
    }
  }
  // The kernel's virtual object (clock_gettime and the like) computes no result.
  const bool vdso = info->dlpi_name && std::strstr(info->dlpi_name, "linux-vdso") != nullptr;
  if (!found && !vdso) id->complete = false;
  return 0;
}

std::string startup_identity() {
  Identity id;
  ::dl_iterate_phdr(add_object, &id);
  if (!id.complete || id.bytes.empty()) return "";
  std::string cpu = "cpu";
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  cpu += __builtin_cpu_supports("sse4.1") ? " sse4.1" : "";
  cpu += __builtin_cpu_supports("avx") ? " avx" : "";
  cpu += __builtin_cpu_supports("avx2") ? " avx2" : "";
  cpu += __builtin_cpu_supports("fma") ? " fma" : "";
  cpu += __builtin_cpu_supports("fma4") ? " fma4" : "";
  cpu += __builtin_cpu_supports("avx512f") ? " avx512f" : "";
#else
  return "";  // no known list of the features libm chooses by: no identity, no shared results
#endif
  return id.bytes + cpu;
}

/// Taken while the program starts (static initialisation), before any plugin
/// or compiled kernel is loaded: the objects that hold railcar's own code and
/// the libraries it was linked with.
const std::string g_startup_identity = startup_identity();

}  // namespace

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || !name[0]) return "host";
  for (char* c = name; *c; ++c)
    if (*c == '/') *c = '_';
  return name;
}

std::string not_private(const struct stat& st, const std::string& what) {
  char buf[160];
  if (st.st_uid != ::geteuid())
    std::snprintf(buf, sizeof buf, "%s is owned by uid %ld, not by this user (uid %ld)", what.c_str(),
                  static_cast<long>(st.st_uid), static_cast<long>(::geteuid()));
  else if (st.st_mode & (S_IWGRP | S_IWOTH))
    std::snprintf(buf, sizeof buf, "%s is writable by its group or by others (mode %04o)", what.c_str(),
                  static_cast<unsigned>(st.st_mode & 07777));
  else
    return "";
  return buf;
}

fs::path private_cache_dir() {
  fs::path dir;
  if (!env("RAILCAR_CACHE_DIR").empty()) dir = env("RAILCAR_CACHE_DIR");
  else if (!env("XDG_CACHE_HOME").empty()) dir = fs::path(env("XDG_CACHE_HOME")) / "railcar";
  else if (!env("HOME").empty()) dir = fs::path(env("HOME")) / ".cache" / "railcar";
  else throw NoPrivateCache("no cache folder: RAILCAR_CACHE_DIR, XDG_CACHE_HOME and HOME are all unset (set "
                            "RAILCAR_CACHE_DIR to a folder of your own)");
  dir = dir.lexically_normal();
  if (dir.filename().empty() && dir.has_parent_path()) dir = dir.parent_path();  // "cache/": its parent is not it
  std::error_code ec;
  fs::create_directories(dir.parent_path(), ec);
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST)
    throw NoPrivateCache("cannot create the cache folder '" + dir.string() + "': " + std::strerror(errno) +
                         " (RAILCAR_CACHE_DIR chooses another)");
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || ::access(dir.c_str(), W_OK | X_OK) != 0)
    throw NoPrivateCache("the cache folder '" + dir.string() +
                         "' is not a folder this user can write (RAILCAR_CACHE_DIR chooses another)");
  if (const std::string why = not_private(st, "the cache folder '" + dir.string() + "'"); !why.empty())
    throw NoPrivateCache(why + ": no kernel is loaded from it (RAILCAR_CACHE_DIR names a folder of your own)");
  return dir;
}

std::optional<std::string> read_private_file(const fs::path& file, std::uintmax_t max_bytes) {
  int fd;
  do fd = ::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  while (fd < 0 && errno == EINTR);
  if (fd < 0) return std::nullopt;
  Fd f{fd};
  struct stat st {};  // of the file opened, not of whatever the name points at by now
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || !not_private(st, "").empty() ||
      static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    return std::nullopt;
  std::string text(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;  // shorter than its size said: being replaced, not used
    got += static_cast<size_t>(n);
  }
  return text;
}

bool write_private_file(const fs::path& file, const std::string& text) {
  static std::atomic<int> counter{0};
  const fs::path tmp = file.string() + ".tmp-" + host_name() + "-" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter++);
  std::error_code ec;
  try {
    write_new_file(tmp, text);
  } catch (const UnwritableFile&) {
    return false;
  }
  fs::permissions(tmp, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace, ec);
  if (!ec) fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

const std::string& code_identity() { return g_startup_identity; }

namespace {

/// The file of `kind` and `key` and its whole key, or nothing (turned off, no identity, no folder).
std::optional<std::pair<fs::path, std::string>> kept_file(const std::string& kind, const std::string& key) {
  if (!results_kept()) return std::nullopt;
  try {
    std::string full = "railcar " + kind + " 1\n";
    const size_t n = code_identity().size();
    full.append(reinterpret_cast<const char*>(&n), sizeof n).append(code_identity()).append(key);
    const fs::path dir = private_cache_dir();
    return std::make_pair(dir / (kind + "-" + hex_hash(full) + ".bin"), std::move(full));
  } catch (const NoPrivateCache&) {
    return std::nullopt;  // the compiled kernel's lookup says why, once
  }
}

/// Keeps the `keep` most recently used files KIND-*.bin of the folder.
void prune_kept(const fs::path& dir, const std::string& kind, std::size_t keep) {
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  std::error_code ec;
  const std::string prefix = kind + "-";
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || e.path().extension() != ".bin" || name.find(".tmp-") != std::string::npos)
      continue;
    files.emplace_back(fs::last_write_time(e.path(), ec), e.path());
  }
  if (files.size() <= keep) return;
  std::sort(files.begin(), files.end());
  for (size_t i = 0; i + keep < files.size(); ++i) fs::remove(files[i].second, ec);
}

}  // namespace

bool results_kept() { return env("RAILCAR_RESULT_CACHE") != "0" && !code_identity().empty(); }

std::optional<std::string> read_kept(const std::string& kind, const std::string& key, std::uintmax_t max_bytes) {
  const auto file = kept_file(kind, key);
  if (!file) return std::nullopt;
  const std::string& full = file->second;
  std::optional<std::string> text = read_private_file(file->first, max_bytes);
  size_t n = 0;
  if (!text || text->size() < sizeof n) return std::nullopt;
  std::memcpy(&n, text->data(), sizeof n);
  if (n != full.size() || text->size() - sizeof n < n || text->compare(sizeof n, n, full) != 0)
    return std::nullopt;  // another key under this hash, or not one of these files
  std::error_code ec;
  fs::last_write_time(file->first, fs::file_time_type::clock::now(), ec);  // recently used
  text->erase(0, sizeof n + n);
  return text;
}

void write_kept(const std::string& kind, const std::string& key, const std::string& payload, std::size_t keep) {
  const auto file = kept_file(kind, key);
  if (!file) return;
  const std::string& full = file->second;
  std::string text;
  const size_t n = full.size();
  text.reserve(sizeof n + n + payload.size());
  text.append(reinterpret_cast<const char*>(&n), sizeof n).append(full).append(payload);
  if (write_private_file(file->first, text)) prune_kept(file->first.parent_path(), kind, keep);
}

std::string hex_hash(const std::string& bytes) {
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016zx", std::hash<std::string>{}(bytes));
  return hash;
}

}  // namespace railcar
