// One case's row of `railcar sweep` (core/studies/sweep_runner.hpp) and its
// compact byte form, in which MPI ranks (core/studies/mpi_sweep.cpp) and Dask
// workers hand rows back: the doubles travel as their 8 bytes, so a gathered
// row writes the same %.17g text, bit for bit, as the row it was made from.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/run/run.hpp"

namespace railcar {

/// What sweep.csv writes of a case, beyond what its index gives in the plan
/// (the grid point's values): the status, every value column
/// (case_columns(): steps, t_end_s, results, metrics.*, aar_pass) and the reason.
struct SweepRow {
  uint64_t index = 0;  // the case's row in sweep.csv, 0-based
  RunStatus status = RunStatus::interrupted;
  double speed = 0;    // m/s (also in the plan: a check that a row comes home to its case)
  std::vector<double> values;
  std::string reason;
  bool operator==(const SweepRow& o) const;  // bitwise on the doubles (NaN equals the same NaN)
};

/// Appends the row's bytes to `bytes`: a little header (magic, index, status,
/// speed, value count, reason length), the doubles' bytes, the reason. About
/// 8 bytes per value plus 32 and the reason: the listing car's 125 values make 1 032 bytes.
void append_row_bytes(std::string& bytes, const SweepRow& row);
std::string row_bytes(const SweepRow& row);

/// Every row of a concatenation of append_row_bytes() outputs, in order.
/// Throws std::runtime_error on bytes that are not such rows (truncated,
/// another format).
std::vector<SweepRow> rows_from_bytes(std::string_view bytes);

}  // namespace railcar
