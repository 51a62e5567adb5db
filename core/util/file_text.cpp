#include "core/util/file_text.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace railcar {

namespace fs = std::filesystem;

namespace {

/// What a file that is neither regular nor a directory is, in words.
std::string kind_of(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO, a named pipe";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "neither a file nor a directory";
}

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= (std::uintmax_t{1} << 20) && bytes % (std::uintmax_t{1} << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

/// A descriptor closed on every path out.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

/// Opens `file` for reading: O_NONBLOCK, so that opening a FIFO does not wait
/// for a writer; fstat on the open descriptor (no race with a rename between
/// a check and the open) refuses anything but a regular file.
int open_regular(const fs::path& file, struct stat& st) {
  int fd;
  do fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  while (fd < 0 && errno == EINTR);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOENT) throw UnreadableFile(file, kNoSuchFile);
    if (e == EACCES) throw UnreadableFile(file, "no read permission");
    throw UnreadableFile(file, std::strerror(e));
  }
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw UnreadableFile(file, std::strerror(e));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw UnreadableFile(file, S_ISDIR(st.st_mode) ? "it is a directory, not a regular file"
                                                   : "not a regular file (it is " + kind_of(st.st_mode) + ")");
  }
  // A regular file never blocks; reads go back to the ordinary mode all the same.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

}  // namespace

UnreadableFile::UnreadableFile(const fs::path& file, const std::string& reason)
    : std::runtime_error("cannot read '" + file.string() + "': " + reason), file_(file), reason_(reason) {}

void read_file_chunks(const fs::path& file, std::uintmax_t max_bytes,
                      const std::function<void(const char*, std::size_t)>& chunk) {
  struct stat st {};
  Fd f{open_regular(file, st)};
  auto too_big = [&] {
    return UnreadableFile(file, "it is larger than the " + size_text(max_bytes) + " railcar reads from such a file");
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw too_big();
  char buffer[1 << 16];
  std::uintmax_t total = 0;
  for (;;) {
    const ssize_t n = ::read(f.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UnreadableFile(file, std::strerror(errno));
    if (n == 0) return;
    total += static_cast<std::uintmax_t>(n);
    if (total > max_bytes) throw too_big();  // it grew while read
    chunk(buffer, static_cast<std::size_t>(n));
  }
}

std::string read_file_text(const fs::path& file, std::uintmax_t max_bytes) {
  std::string text;
  read_file_chunks(file, max_bytes, [&](const char* p, std::size_t n) { text.append(p, n); });
  return text;
}

void require_regular_file(const fs::path& file) {
  struct stat st {};
  Fd f{open_regular(file, st)};
}

void write_new_file(const fs::path& file, const std::string& text) {
  int fd;
  do fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY, 0666);
  while (fd < 0 && errno == EINTR);
  if (fd < 0) {
    const int e = errno;
    throw UnwritableFile("cannot create '" + file.string() + "': " +
                         (e == EEXIST ? "something of that name exists already (railcar writes only files it "
                                        "creates, and follows no link)"
                                      : std::string(std::strerror(e))));
  }
  Fd f{fd};
  const char* p = text.data();
  std::size_t left = text.size();
  int e = 0;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      e = errno;
      break;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  f.fd = -1;
  if (::close(fd) != 0 && e == 0) e = errno;  // a full disk may show only here (NFS)
  if (e == 0) return;
  ::unlink(file.c_str());  // created above: ours to remove
  throw UnwritableFile("cannot write '" + file.string() + "': " + std::strerror(e) +
                       (e == ENOSPC || e == EFBIG || e == EDQUOT ? " (disk full or file size limit)" : ""));
}

}  // namespace railcar
