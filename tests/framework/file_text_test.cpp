// core/util/file_text.hpp in-process: the cap, the kinds of file refused and
// the exclusive creation (the commands' end-to-end tests: tests/cli/file_io_test.cpp).
#include "core/util/file_text.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

namespace railcar {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("railcar-file-text-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string refusal(const fs::path& p, std::uintmax_t cap = kMaxTextFileBytes) {
  try {
    read_file_text(p, cap);
  } catch (const UnreadableFile& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read '" + p.string() + "': " + e.reason());
    return e.reason();
  }
  return "(read)";
}

TEST(FileText, ARegularFileOrALinkToOneIsReadWhole) {
  const fs::path d = scratch("read");
  std::ofstream(d / "a.txt") << "abc\n";
  fs::create_symlink("a.txt", d / "link.txt");
  EXPECT_EQ(read_file_text(d / "a.txt"), "abc\n");
  EXPECT_EQ(read_file_text(d / "link.txt"), "abc\n");
  EXPECT_EQ(read_file_text(d / "a.txt", 4), "abc\n");  // the cap itself is allowed
  EXPECT_EQ(refusal(d / "a.txt", 3), "it is larger than the 3 bytes railcar reads from such a file");
  fs::remove_all(d.parent_path());
}

TEST(FileText, EverythingButARegularFileIsRefusedNamingWhatItIs) {
  const fs::path d = scratch("kinds");
  ASSERT_EQ(mkfifo((d / "fifo").c_str(), 0644), 0);
  fs::create_symlink("/dev/zero", d / "zero");
  EXPECT_EQ(refusal(d / "fifo"), "not a regular file (it is a FIFO, a named pipe)");
  EXPECT_EQ(refusal(d / "zero"), "not a regular file (it is a character device)");
  EXPECT_EQ(refusal(d), "it is a directory, not a regular file");
  EXPECT_EQ(refusal(d / "none"), kNoSuchFile);
  EXPECT_THROW(require_regular_file(d / "fifo"), UnreadableFile);
  EXPECT_NO_THROW(require_regular_file("/proc/self/exe"));
  fs::remove_all(d.parent_path());
}

TEST(FileText, ANewFileIsNeverWrittenThroughWhatIsThere) {
  const fs::path d = scratch("write");
  std::ofstream(d / "victim.txt") << "mine\n";
  fs::create_symlink("victim.txt", d / "planted");
  EXPECT_THROW(write_new_file(d / "planted", "theirs"), UnwritableFile);
  EXPECT_THROW(write_new_file(d / "victim.txt", "theirs"), UnwritableFile);
  EXPECT_EQ(read_file_text(d / "victim.txt"), "mine\n");
  write_new_file(d / "new.txt", "text");
  EXPECT_EQ(read_file_text(d / "new.txt"), "text");
  fs::remove_all(d.parent_path());
}

}  // namespace
}  // namespace railcar
