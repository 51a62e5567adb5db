#include "core/kernel/compiled_kernel.hpp"

#include "core/kernel/law_headers.hpp"
#include "core/util/child_process.hpp"
#include "core/util/file_text.hpp"
#include "core/util/private_cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/dll/shared_library.hpp>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#ifndef RAILCAR_CXX_COMPILER
#define RAILCAR_CXX_COMPILER "c++"
#endif


namespace railcar {

namespace fs = std::filesystem;

namespace {

/// The flags the generated unit is compiled with: optimised, but no
/// reassociation and no contraction into fused multiply-adds, exactly like the
/// generic kernel (top-level CMakeLists.txt), so the bits agree.
const char* const kFlags[] = {"-std=c++17", "-O2",     "-ffp-contract=off",   "-fno-fast-math",
                              "-fPIC",      "-shared", "-fvisibility=hidden", "-w"};

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::vector<std::string> compiler_command() {
  std::string s = env("RAILCAR_CXX");
  if (s.empty()) s = RAILCAR_CXX_COMPILER;
  std::vector<std::string> words;
  std::istringstream in(s);
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty()) throw Failure("no compiler: RAILCAR_CXX is blank");
  return words;
}

/// The private cache folder (core/util/private_cache.hpp); otherwise no kernel is
/// compiled or loaded (attach falls back to the generic kernel, saying why).
fs::path cache_dir() {
  try {
    return private_cache_dir();
  } catch (const NoPrivateCache& e) {
    throw Failure(e.what());
  }
}

/// A cached source or a compiler log, through the one bounded reader
/// (core/util/file_text.hpp); nothing if it is missing or not a regular file.
std::optional<std::string> read_text(const fs::path& p) {
  try {
    return read_file_text(p);
  } catch (const UnreadableFile&) {
    return std::nullopt;
  }
}

/// A temporary file of this process's own name, created exclusively: a name
/// planted in the cache folder (a link) is refused, never followed.
void write_text(const fs::path& p, const std::string& text) {
  try {
    write_new_file(p, text);
  } catch (const UnwritableFile& e) {
    throw Failure(e.what());
  }
}

std::string first_lines(const std::string& text, int n) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; n > 0 && std::getline(in, line);) {
    if (line.empty()) continue;
    out += (out.empty() ? "" : " | ") + line;
    --n;
  }
  return out;
}

/// Runs `argv` with stdout and stderr to `log` (created exclusively), through
/// the one spawner (core/util/child_process.hpp: SIGPIPE back to its default);
/// throws Failure unless it exits with 0.
void run_compiler(const std::vector<std::string>& argv, const fs::path& log) {
  ChildStreams streams;
  streams.out = log;
  streams.err_to_out = true;
  streams.out_exclusive = true;
  const ChildEnd end = spawn_child(argv, streams);
  if (end.start_error != 0) throw Failure("cannot run the compiler '" + argv[0] + "': " + std::strerror(end.start_error));
  if (end.wait_error != 0) throw Failure("lost the compiler process: " + std::string(std::strerror(end.wait_error)));
  if (end.exited && end.status == 0) return;
  const std::string out = first_lines(read_text(log).value_or(""), 2);
  if (end.exited && end.status == 127)
    throw Failure("cannot run the compiler '" + argv[0] + "'" + (out.empty() ? "" : ": " + out));
  throw Failure("the compiler '" + argv[0] + "' failed (" +
                (end.exited ? "exit status " + std::to_string(end.status) : "signal " + std::to_string(end.signal)) +
                ")" + (out.empty() ? "" : ": " + out));
}

std::atomic<int> g_compilations{0};

/// An exclusive flock(2) on `path` (created) for the object's life; nothing if
/// the file cannot be opened or locked. The file is removed before the lock is
/// released, so the cache folder holds no lock files: a process already
/// waiting on it gets the lock and finds the library (renamed in before), one
/// arriving later finds the library before it looks for a lock. Only after a
/// failed compilation may two then compile at once, which the renames keep safe.
class CacheLock {
 public:
  explicit CacheLock(fs::path path) : path_(std::move(path)), fd_(::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ >= 0)
      while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
      }
  }
  ~CacheLock() {
    if (fd_ < 0) return;
    ::unlink(path_.c_str());
    ::close(fd_);  // releases the lock
  }
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

 private:
  fs::path path_;
  int fd_;
};

/// The law headers, written once per distinct text into DIR/laws-HASH (each file
/// through a temporary and a rename, so that concurrent runs never see half a
/// header); returns that folder and the hash, which is part of the cache key.
std::pair<fs::path, std::string> law_include_dir(const fs::path& dir) {
  std::string all;
  for (const EmbeddedHeader& h : law_headers()) all += std::string(h.path) + '\n' + h.text + '\n';
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016zx", std::hash<std::string>{}(all));
  const fs::path root = dir / ("laws-" + std::string(hash));
  for (const EmbeddedHeader& h : law_headers()) {
    const fs::path file = root / h.path;
    if (read_text(file) == std::optional<std::string>(h.text)) continue;
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    static std::atomic<int> counter{0};  // sweep workers may write the same header at once
    const fs::path tmp = file.string() + ".tmp-" + host_name() + "-" + std::to_string(::getpid()) + "-" +
                         std::to_string(counter++);
    write_text(tmp, h.text);
    fs::rename(tmp, file);
  }
  return {root, hash};
}

/// Keeps at most RAILCAR_CACHE_MAX_KERNELS (default 64) kernels in the folder,
/// removing the least recently used (a hit refreshes a library's time) but
/// never `keep`. Libraries another process has loaded stay mapped when removed.
void prune_cache(const fs::path& dir, const fs::path& keep) {
  long max_kernels = 64;
  if (!env("RAILCAR_CACHE_MAX_KERNELS").empty()) max_kernels = std::max(1L, std::atol(env("RAILCAR_CACHE_MAX_KERNELS").c_str()));
  std::vector<std::pair<fs::file_time_type, fs::path>> libs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("kernel-", 0) != 0 || e.path().extension() != ".so" || name.find(".tmp-") != std::string::npos)
      continue;
    libs.emplace_back(fs::last_write_time(e.path(), ec), e.path());
  }
  if (static_cast<long>(libs.size()) <= max_kernels) return;
  std::sort(libs.begin(), libs.end());
  for (size_t i = 0; i + max_kernels < libs.size(); ++i) {
    if (libs[i].second == keep) continue;
    fs::path src = libs[i].second;
    src.replace_extension(".cpp");
    fs::remove(src, ec);  // the source first: a source without its library is never trusted
    fs::remove(libs[i].second, ec);
  }
}

/// One generated unit, compiled and loaded (a scalar kernel or a lane kernel).
struct LoadedUnit {
  boost::dll::shared_library library;
  std::string file;
};

/// The library `so` of the cache, if it is a regular file (not a link) that
/// only this user can write; throws Failure otherwise, before anything of it runs.
std::shared_ptr<const LoadedUnit> load(const fs::path& so) {
  struct stat st {};
  if (::lstat(so.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    throw Failure("'" + so.string() + "' is not a regular file: not loaded");
  if (const std::string why = not_private(st, "'" + so.string() + "'"); !why.empty()) throw Failure(why + ": not loaded");
  auto u = std::make_shared<LoadedUnit>();
  u->library = boost::dll::shared_library(so, boost::dll::load_mode::rtld_local | boost::dll::load_mode::rtld_now);
  const int abi = u->library.get<int()>("railcar_generated_abi")();
  if (abi != kGeneratedKernelAbi)
    throw Failure("'" + so.string() + "' has interface version " + std::to_string(abi) + ", expected " +
                  std::to_string(kGeneratedKernelAbi));
  u->file = so.string();
  return u;
}

/// The instruction-set level the kernel is built for: "-march=x86-64-v3"
/// (AVX2, FMA, BMI1/2, ...) where this CPU has it, else "" (the x86-64
/// baseline). The kernel is compiled on the machine that runs it, so it may use
/// what this CPU has: AVX's three-operand encodings take a fifth of the listing
/// car's derivative instructions away, with the same bits (-ffp-contract=off
/// keeps FMA out). A fixed level rather than -march=native, so that the
/// compile command, and so the cache key, says what the library needs (a cache
/// folder shared by machines gives a v3 kernel only to a v3 CPU), and so that
/// valgrind, which does not decode AVX-512, still runs it.
/// RAILCAR_KERNEL_PORTABLE (any value) asks for the baseline.
std::string instruction_level() {
  if (!env("RAILCAR_KERNEL_PORTABLE").empty()) return "";
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v3")) return "-march=x86-64-v3";
#endif
  return "";
}

/// Finds the unit `source` for `level` (instruction_level) in the cache or compiles it
/// there; throws on any failure.
std::shared_ptr<const LoadedUnit> build(const std::string& source, const std::string& level) {
  const std::vector<std::string> cxx = compiler_command();
  std::vector<std::string> flags(std::begin(kFlags), std::end(kFlags));
  if (!level.empty()) flags.push_back(level);
  std::string command;
  for (const auto& w : cxx) command += w + " ";
  for (const auto& f : flags) command += f + " ";
  const fs::path dir = cache_dir();
  const auto [laws, laws_hash] = law_include_dir(dir);
  // The cached source records the command and the law headers' hash, so
  // another compiler, other flags, another instruction-set level or another
  // law gives another file. It holds no parameter value: models that differ
  // only in values share it.
  const std::string content =
      "// " + command + "\n// laws " + laws_hash + "\n" + source;
  static std::mutex loaded_mutex;
  // This process's kernels, by cache folder and source.
  static std::map<std::string, std::weak_ptr<const LoadedUnit>> loaded;
  std::lock_guard<std::mutex> lock(loaded_mutex);
  const std::string key = dir.string() + '\n' + content;
  if (auto k = loaded[key].lock()) return k;
  flags.push_back("-I" + laws.string());
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016zx", std::hash<std::string>{}(content));
  static std::atomic<int> counter{0};
  // kernel-HASH.{cpp,so}; a different source under the same hash (a collision) goes to kernel-HASH-N.
  for (int n = 0; n < 8; ++n) {
    const std::string name = "kernel-" + std::string(hash) + (n ? "-" + std::to_string(n) : "");
    const fs::path src = dir / (name + ".cpp"), so = dir / (name + ".so");
    std::error_code ec;
    // The cached library if its source matches; false if another source holds the name.
    auto cached = [&](std::shared_ptr<const LoadedUnit>& k) {
      const std::optional<std::string> text = read_text(src);
      if (text && *text != content) return false;
      if (text && fs::exists(fs::symlink_status(so, ec))) {  // load() refuses a link or another's file
        try {
          k = load(so);
          fs::last_write_time(so, fs::file_time_type::clock::now(), ec);  // recently used
          loaded[key] = k;
        } catch (const std::exception&) {
          k.reset();  // a damaged cache entry: compiled again below
        }
      }
      return true;
    };
    std::shared_ptr<const LoadedUnit> k;
    if (!cached(k)) continue;
    if (k) return k;
    // Other processes using this cache folder (the MPI ranks of a node, runs in
    // parallel) wait here while one compiles, then find its library: one
    // compilation per folder. Without a lock (a file system that refuses
    // flock) each compiles, which the renames below keep safe.
    const CacheLock lock_file(dir / (name + ".lock"));
    if (!cached(k)) continue;
    if (k) return k;
    const std::string tmp = name + ".tmp-" + host_name() + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const fs::path tmp_src = dir / (tmp + ".cpp"), tmp_so = dir / (tmp + ".so"), log = dir / (tmp + ".log");
    auto clean = [&] {
      fs::remove(tmp_src, ec);
      fs::remove(tmp_so, ec);
      fs::remove(log, ec);
    };
    try {
      write_text(tmp_src, content);
      std::vector<std::string> argv = cxx;
      argv.insert(argv.end(), flags.begin(), flags.end());
      argv.insert(argv.end(), {"-o", tmp_so.string(), tmp_src.string()});
      run_compiler(argv, log);
      ++g_compilations;
      // Only this user may write it (the compiler's mode follows the umask); the
      // library first, then its source: a matching source always has its library.
      fs::permissions(tmp_so, fs::perms::owner_all, fs::perm_options::replace);
      fs::rename(tmp_so, so);
      fs::rename(tmp_src, src);
    } catch (...) {
      clean();
      throw;
    }
    clean();
    k = load(so);
    loaded[key] = k;
    prune_cache(dir, so);
    return k;
  }
  throw Failure("too many cache entries with the hash " + std::string(hash) + " in '" + dir.string() + "'");
}

/// `source` built for this CPU's level, else for the baseline (a compiler that
/// does not know the level).
std::shared_ptr<const LoadedUnit> build_for_cpu(const std::string& source, const std::string& level) {
  try {
    return build(source, level);
  } catch (const Failure&) {
    if (level.empty()) throw;
    return build(source, "");
  }
}

}  // namespace

int compiled_kernel_compilations() { return g_compilations.load(); }

bool attach_compiled_kernel(Model& m, std::string* why) {
  m.compiled_kernel.reset();
  if (env("RAILCAR_COMPILED_KERNEL") == "0") {
    if (why) *why = "disabled by RAILCAR_COMPILED_KERNEL=0";
    return false;
  }
  try {
    const std::shared_ptr<const LoadedUnit> u = build_for_cpu(generate_kernel_source(m), instruction_level());
    auto k = std::make_shared<CompiledKernel>();
    k->derivative = &u->library.get<void(const double*, double*, RailcarGeneratedData*)>("railcar_generated_derivative");
    k->commit = &u->library.get<void(const double*, RailcarGeneratedData*)>("railcar_generated_commit");
    k->file = u->file;
    k->library = u;
    m.compiled_kernel = std::move(k);
    if (why) why->clear();
    return true;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    std::fprintf(stderr, "railcar: warning: compiled kernel unavailable, using the generic kernel: %s\n", e.what());
    return false;
  }
}

std::shared_ptr<const LaneKernel> compile_lane_kernel(const Model& m, int lanes, std::string* why,
                                                      LaneConstants constants) {
  if (why) why->clear();
  if (env("RAILCAR_COMPILED_KERNEL") == "0") {
    if (why) *why = "disabled by RAILCAR_COMPILED_KERNEL=0";
    return nullptr;
  }
  try {
    if (lanes != 4 && lanes != 8) throw Failure("a lane kernel has 4 or 8 lanes, not " + std::to_string(lanes));
    // 8 lanes are one AVX-512 register (x86-64-v4), 4 one AVX2 register (v3);
    // without them (or RAILCAR_KERNEL_PORTABLE) the same source at the
    // baseline, where GCC splits each vector into SSE2 pairs: the same bits.
    std::string level = instruction_level();
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
    if (lanes == 8 && !level.empty()) level = __builtin_cpu_supports("x86-64-v4") ? "-march=x86-64-v4" : "";
#endif
    const std::shared_ptr<const LoadedUnit> u = build_for_cpu(generate_lane_kernel_source(m, lanes, constants), level);
    if (u->library.get<int()>("railcar_generated_lane_abi")() != kLaneKernelAbi ||
        u->library.get<int()>("railcar_generated_lanes")() != lanes)
      throw Failure("'" + u->file + "' is not this lane kernel's interface");
    auto k = std::make_shared<LaneKernel>();
    k->derivative = &u->library.get<void(const double*, double*, RailcarLaneData*)>("railcar_generated_lane_derivative");
    k->commit = &u->library.get<void(const double*, RailcarLaneData*)>("railcar_generated_lane_commit");
    k->lanes = lanes;
    k->constants = constants;
    k->file = u->file;
    k->library = u;
    return k;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return nullptr;
  }
}

int native_lanes() {
  if (instruction_level().empty()) return 0;
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
  return __builtin_cpu_supports("x86-64-v4") ? 8 : 4;
#else
  return 0;
#endif
}

void rethrow_plugin_failure(const Model& m, int i) {
  const PluginConnectorBatch& pb = m.plugin_connectors;
  try {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error("connector '" + pb.names[i] + "' (" + pb.label[i] + "): " + e.what());
  } catch (...) {
    throw std::runtime_error("connector '" + pb.names[i] + "' (" + pb.label[i] + "): unknown exception");
  }
}

}  // namespace railcar
