// A sweep case's own files (`--case-outputs`: DIR/cases/NNN-speed-V/
// {history.csv,ymax.csv,summary.json}) as bytes: SweepPlan::run() makes them,
// write_case_files() (core/studies/sweep_runner.hpp) alone writes them, whether
// the case ran on one of this process's threads or on another MPI rank, whose
// bytes came to rank 0 in the byte form below (core/studies/mpi_sweep.cpp): no
// shared file system is needed, and the files are the same bit for bit.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace railcar {

struct CaseFiles {
  uint64_t index = 0;  // the case's row in sweep.csv, 0-based
  std::string folder;  // "cases/001-speed-6", inside the output folder
  /// Name in the folder and content, in the order they are written. Empty for
  /// a case that made no files (its rail could not be made): no folder then.
  std::vector<std::pair<std::string, std::string>> files;
  bool operator==(const CaseFiles& o) const {
    return index == o.index && folder == o.folder && files == o.files;
  }
};

/// Appends the case's files to `bytes`: magic, index, folder, file count, then
/// each name and content with its length: 20 bytes and the folder's name, then
/// 12 bytes and the name per file, beyond the contents.
void append_case_files_bytes(std::string& bytes, const CaseFiles& files);

/// Every CaseFiles of a concatenation of append_case_files_bytes() outputs, in
/// order. Throws std::runtime_error on bytes that are not such records.
std::vector<CaseFiles> case_files_from_bytes(std::string_view bytes);

}  // namespace railcar
