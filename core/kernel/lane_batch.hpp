// W cases of one layout, evaluated together by a lane kernel
// (core/kernel/compiled_kernel.hpp's compile_lane_kernel, docs/model.md "The
// lane kernel"): the lanes' memories, lags, rail inputs and forces held
// [index][lane], each lane's parameters read from its own Model. A lane's
// results are the scalar compiled kernel's bits for its case; a lane whose
// plugin law throws is reported for that lane alone (failure()), the others
// carry on.
#pragma once

#include <exception>
#include <memory>
#include <vector>

#include "core/assembler/model.hpp"
#include "core/kernel/compiled_kernel.hpp"

namespace railcar {

/// Why `m` cannot share a batch with `first`, or "" if it can: the same
/// layout (the same generated kernel source) and the same plugin laws.
std::string lane_mismatch(const Model& first, const Model& m);

/// Why lanes do not pay for m's layout (sweep --lanes auto runs its cases one
/// at a time), or "" if they do: every connector law is lane ready
/// (connector_law.hpp), so that the whole derivative runs on vectors. A law
/// that is not, or a plugin law, is called once per lane, and such a lane
/// step costs more per case than the scalar step (docs/performance.md).
std::string lanes_do_not_pay(const Model& m);

/// `--lanes auto` (sweep, periodic): the CPU's register width (native_lanes)
/// where the lanes pay for m's layout, else 1 and *why says why (no AVX2 or
/// RAILCAR_KERNEL_PORTABLE; lanes_do_not_pay). m with the compiled kernel
/// attached (the generic kernel has no lanes: 1, and *why says so).
int auto_lanes(const Model& m, std::string* why = nullptr);

/// How a batch of `models` may read its constants: shared where every model's
/// packed constants (pack_kernel_constants) are the same bits, else
/// interleaved (kernel_codegen.hpp's LaneConstants).
LaneConstants lane_constants_of(const std::vector<const Model*>& models);

class LaneBatch {
 public:
  /// One lane per model (at most kernel->lanes, each of one layout with the
  /// kernel's: lane_mismatch). Lanes past models.size() evaluate lane 0's
  /// values and are never active. The models must outlive the batch and stay
  /// as they are (their parameters are packed here). A kernel reading shared
  /// constants needs models whose packs are the same bits (lane_constants_of;
  /// else std::logic_error).
  LaneBatch(std::shared_ptr<const LaneKernel> kernel, const std::vector<const Model*>& models);
  LaneBatch(const LaneBatch&) = delete;
  LaneBatch& operator=(const LaneBatch&) = delete;

  int lanes() const { return w_; }
  int cases() const { return static_cast<int>(models_.size()); }
  const Model& model(int l) const { return *models_[l]; }

  /// ydot = f(y) for every lane, y and ydot [index][lane] (2 nq W doubles), as
  /// derivative() (core/kernel/force_kernel.hpp) on each lane's Data.
  void derivative(const double* y, double* ydot);
  /// commit_step() for every lane.
  void commit(const double* y);

  /// Element i of lane l of one of the arrays below.
  static double& at(std::vector<double>& a, int w, int i, int l) { return a[static_cast<size_t>(i) * w + l]; }

  /// Lane l from d (memories, lag, rail inputs, plugin memories and forces), and back
  /// (the rail inputs too: a lane-wide rail update, RailInput::update_lanes,
  /// writes them into the batch alone).
  void gather(int l, const Data& d);
  void scatter(int l, Data& d) const;
  /// Lane l's rail inputs from d (after its rail input's update into d).
  void gather_rails(int l, const Data& d);

  /// Bit l: lane l is evaluated (its plugin laws run). A lane that left the
  /// batch is cleared.
  unsigned active = 0;
  /// The plugin connector whose law threw in lane l in the last call (-1:
  /// none), and the exception, as the scalar kernel would rethrow it
  /// (rethrow_failure).
  int failed_connector(int l) const { return failed_[l]; }
  /// Bit l: lane l has a plugin failure (failed_connector(l) >= 0).
  unsigned failed_lanes() const { return failed_lanes_; }
  [[noreturn]] void rethrow_failure(int l) const;

  // [index][lane], as Data's arrays of the same names.
  std::vector<double> slip, slip_trial, slip_rate, qdd_prev, rail_z, rail_zd, rail_y, rail_yd, force, plugin_force;
  std::vector<std::vector<double>> plugin_memory;  // lane l's, as Data::plugin_memory

 private:
  static void caught(void* host, int lane, int connector);
  void bind();

  std::shared_ptr<const LaneKernel> kernel_;
  std::vector<const Model*> models_;
  int w_;
  std::vector<double> constants_;                 // every lane's pack, interleaved; or the one shared pack
  std::vector<std::vector<double>> packs_;         // each lane's pack
  std::vector<const double*> pack_ptr_, plugin_params_;
  std::vector<double*> plugin_memory_ptr_;
  std::vector<int> failed_;
  unsigned failed_lanes_ = 0;
  std::vector<std::exception_ptr> failure_;
  RailcarLaneData data_{};
};

}  // namespace railcar
