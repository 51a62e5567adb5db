// Every file railcar reads goes through here (docs/robustness.md): records,
// CSV files, TOML files, markers, track files, the kernel cache. A file is read
// only if it is a regular file (a FIFO would block for ever, /dev/zero never
// end, a folder is not text) and not larger than a cap (a huge file must not
// become std::bad_alloc). Symbolic links to regular files are fine: a user's
// input may be one. The error names the file and says what was expected.
//
// Every temporary file railcar writes is created here too, exclusively
// (O_CREAT|O_EXCL|O_NOFOLLOW): a name planted in advance, such as a symbolic
// link to a file outside the output folder, is refused, never followed.
//
// The lowest library of all (railcar_util): the core, the command line and the
// plugins (statically, hidden) may use it; it uses only the standard library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace railcar {

/// A file that cannot be read as railcar reads files. what() is
/// "cannot read 'FILE': REASON"; reason() alone, for messages that name the
/// file in their own words.
class UnreadableFile : public std::runtime_error {
 public:
  UnreadableFile(const std::filesystem::path& file, const std::string& reason);
  const std::string& reason() const { return reason_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::string reason_;
};

/// UnreadableFile::reason() of a file that is not there.
inline constexpr const char* kNoSuchFile = "no such file";

/// A file that cannot be written (exclusively) where railcar wanted to.
class UnwritableFile : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The caps, by kind of file: beyond them a file is refused, not read.
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{1} << 30;  // CSV outputs, hashed files: 1 GiB
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{1} << 28;  // records, track files: 256 MiB
inline constexpr std::uintmax_t kMaxAssemblyFileBytes = std::uintmax_t{1} << 24;  // TOML files: 16 MiB

/// The whole content of `file`; throws UnreadableFile if it is not a regular
/// file, cannot be opened or read, or holds more than `max_bytes`.
std::string read_file_text(const std::filesystem::path& file, std::uintmax_t max_bytes = kMaxTextFileBytes);

/// Hands the content of `file` to `chunk` piece by piece (hashing a file
/// without holding it); throws UnreadableFile as read_file_text.
void read_file_chunks(const std::filesystem::path& file, std::uintmax_t max_bytes,
                      const std::function<void(const char*, std::size_t)>& chunk);

/// Throws UnreadableFile unless `file` is a regular file that can be opened
/// for reading (without blocking: a FIFO is refused, not waited on).
void require_regular_file(const std::filesystem::path& file);

/// Creates `file`, which must not exist (not even as a symbolic link), and
/// writes `text` into it (permissions 0666 less the umask, as any new file).
/// Throws UnwritableFile naming the file and why (it exists, disk full, ...);
/// a file left half-written is removed.
void write_new_file(const std::filesystem::path& file, const std::string& text);

}  // namespace railcar
