// RK4 of a lane batch (core/kernel/lane_batch.hpp): Rk4::step's operations
// (core/integrator/rk4.cpp: the same stage sums in the same order, x / 2 as
// x * 0.5, the rail input's stage rule, the integrated slider memories riding
// along), done for every lane of the batch at once, each lane with its own
// time, step and rail input. So each lane's step is its scalar step bit for bit.
#pragma once

#include <exception>
#include <vector>

#include "core/kernel/lane_batch.hpp"
#include "core/rail/rail_input.hpp"

namespace railcar {

struct LaneRk4 {
  std::vector<double> k1, k2, k3, k4, ytemp;  // [index][lane]
  std::vector<double> s0, r1, r2, r3;          // integrated slider memories, [slot][lane]
  explicit LaneRk4(const LaneBatch& b);
  // Whether the last step's active lanes' rail inputs had one type and no
  // track curve (their lane form may be called), for those inputs and Data.
  struct RailKind {
    unsigned active = 0;
    std::vector<RailInput*> rails;
    std::vector<Data*> data;
    RailInput* first = nullptr;
    bool one_kind = false;
  } kind;

  /// One step of every active lane l of `b` from (t[l], y) of size h[l]; t[l]
  /// is advanced by h[l]. y is [index][lane]. rails[l] is lane l's rail input,
  /// updated into data[l] (then into the batch), as Rk4::step does. A lane
  /// whose rail input or plugin law throws leaves b.active, its exception in
  /// error[l]; the other lanes' step goes on. Not the first step of a run
  /// (start_run, then LaneBatch::gather, prepares that).
  void step(LaneBatch& b, double* t, double* y, const double* h, const std::vector<RailInput*>& rails,
            const std::vector<Data*>& data, std::vector<std::exception_ptr>& error);
};

}  // namespace railcar
