#include "core/app/staged_output.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "core/app/exit_codes.hpp"

namespace railcar {

namespace fs = std::filesystem;

namespace {

fs::path sibling(const fs::path& dir, const std::string& tag) {
  fs::path d = dir;
  if (!d.has_filename()) d = d.parent_path();  // "out/" names the folder "out"
  return d.string() + "." + tag + "-" + std::to_string(getpid());
}

}  // namespace

StagedOutput::StagedOutput(const fs::path& dir) : dir_(dir.has_filename() ? dir : dir.parent_path()) {
  staging_ = sibling(dir_, "tmp");
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw BadInput("output directory '" + dir_.string() + "' exists and is not a directory");
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  std::ofstream probe(staging_ / ".probe");
  if (ec || !probe)
    throw BadInput("output directory '" + dir_.string() + "' cannot be written (could not create '" +
                   staging_.string() + "'" + (ec ? ": " + ec.message() : std::string()) + ")");
  probe.close();
  fs::remove(staging_ / ".probe", ec);
}

StagedOutput::~StagedOutput() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedOutput::write(const std::string& name, const std::string& text) const {
  std::ofstream f(path(name), std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) throw std::runtime_error("cannot write " + path(name).string());
}

void StagedOutput::commit() {
  const fs::path old = sibling(dir_, "old");
  std::error_code ec;
  fs::remove_all(old, ec);
  const bool had_old = fs::exists(dir_, ec);
  if (had_old) fs::rename(dir_, old);
  try {
    fs::rename(staging_, dir_);
  } catch (...) {
    if (had_old) fs::rename(old, dir_, ec);  // put the previous output back
    throw;
  }
  committed_ = true;
  if (had_old) fs::remove_all(old, ec);
}

}  // namespace railcar
