// The compiled kernel (docs/model.md, "The compiled kernel"): the Model's
// generated force kernel (core/kernel/kernel_codegen.hpp) compiled at run time
// into a shared library in a cache folder and loaded, so that derivative() and
// commit_step() run straight-line code for the Model's layout (its parameters
// are read from the Model at run time, so models that differ in parameter
// values only share one kernel). Same bits as the generic kernel; optional: if
// anything fails, the generic kernel is used.
//
// Environment:
//   RAILCAR_COMPILED_KERNEL=0  never compile (attach returns false, with a note)
//   RAILCAR_CXX                the compiler command (default: the one railcar was
//                              built with); words split at spaces
//   RAILCAR_CACHE_DIR          the cache folder (default $XDG_CACHE_HOME/railcar,
//                              else ~/.cache/railcar; none: no cache), used only if
//                              this user's and writable by no one else
//   RAILCAR_CACHE_MAX_KERNELS  how many kernels the folder keeps (default 64); past
//                              that, the least recently used are removed
#pragma once

#include <memory>
#include <string>

#include "core/assembler/model.hpp"
#include "core/kernel/kernel_codegen.hpp"

namespace railcar {

/// One loaded generated kernel. `library` (a boost::dll::shared_library) keeps
/// the code loaded as long as this object lives; Model::compiled_kernel shares it.
struct CompiledKernel {
  std::shared_ptr<const void> library;
  std::string file;  // the loaded library, for messages
  void (*derivative)(const double*, double*, RailcarGeneratedData*) = nullptr;
  void (*commit)(const double*, RailcarGeneratedData*) = nullptr;
};

/// Generates m's kernel, compiles it (or finds it in the cache), loads it and
/// stores it in m.compiled_kernel. Returns false, leaving m on the generic
/// kernel, if it is disabled (RAILCAR_COMPILED_KERNEL=0) or anything fails; a
/// failure is reported by one warning line on stderr naming the reason (the
/// reason is also left in *why if given). The kernel bakes in the layout
/// (which connectors, coordinates and mass blocks there are, and the geometry)
/// but reads parameter values from m: editing a value keeps it valid, editing
/// the layout needs a new attach. Kernels are shared within the process and
/// across processes through the cache folder.
bool attach_compiled_kernel(Model& m, std::string* why = nullptr);

/// How many times this process has run the compiler for a kernel (tests: a
/// sweep over a parameter value compiles once).
int compiled_kernel_compilations();

/// One loaded lane kernel (kernel_codegen.hpp's generate_lane_kernel_source):
/// W cases of one layout a call. core/kernel/lane_batch.hpp runs it.
struct LaneKernel {
  std::shared_ptr<const void> library;
  std::string file;
  int lanes = 0;
  LaneConstants constants = LaneConstants::interleaved;  // how it reads RailcarLaneData::constants
  void (*derivative)(const double*, double*, RailcarLaneData*) = nullptr;
  void (*commit)(const double*, RailcarLaneData*) = nullptr;
};

/// m's layout's lane kernel of `lanes` (4 or 8) lanes, compiled (or found in
/// the cache folder) as the scalar kernel is: 8 lanes for x86-64-v4
/// (AVX-512), 4 for x86-64-v3 (AVX2), else (or RAILCAR_KERNEL_PORTABLE) the
/// baseline. nullptr, with the reason in *why, if it is disabled
/// (RAILCAR_COMPILED_KERNEL=0) or anything fails; nothing is printed (the
/// caller runs its cases scalar and says so). `constants`: each lane its own
/// pack, or one pack for every lane (kernel_codegen.hpp's LaneConstants; two
/// units, each compiled when first asked for).
std::shared_ptr<const LaneKernel> compile_lane_kernel(const Model& m, int lanes, std::string* why = nullptr,
                                                      LaneConstants constants = LaneConstants::interleaved);

/// The lanes whose kernel is one register on this CPU: 8 with AVX-512
/// (x86-64-v4), 4 with AVX2 (v3); 0 without either, or with
/// RAILCAR_KERNEL_PORTABLE, where a lane kernel is the baseline's SSE2 pairs
/// and does not pay (sweep --lanes auto).
int native_lanes();

/// Back to the generic kernel.
inline void detach_compiled_kernel(Model& m) { m.compiled_kernel.reset(); }

/// g pointed into m and d: the pointers the generated functions read (d's
/// arrays, m's plugin laws), with `constants` the pack. The one list of them:
/// bind_generated_data sets them, rebind_after_copy compares them.
inline RailcarGeneratedData generated_data_of(const Model& m, Data& d, const double* constants) {
  RailcarGeneratedData g{};
  g.constants = constants;
  g.slip = d.slip.data();
  g.slip_trial = d.slip_trial.data();
  g.slip_rate = d.slip_rate.data();
  g.qdd_prev = d.qdd_prev.data();
  g.rail_z = d.rail_z.data();
  g.rail_zd = d.rail_zd.data();
  g.rail_y = d.rail_y.data();
  g.rail_yd = d.rail_yd.data();
  g.force = d.force.all().data();
  g.plugin_memory = d.plugin_memory.data();
  g.plugin_force = d.plugin_force.data();
  g.plugin_params = m.plugin_connectors.params.data();
  g.plugin_law = m.plugin_connectors.force.data();
  g.plugin_failed = -1;
  return g;
}

/// d's binding to m's compiled kernel: the pointers the generated functions
/// read, into m and d, and the packed constants. Made when d first meets m
/// (or m's kernel; a copy of d is unbound), then reused: the run holds m const, and
/// binding per call cost an eighth of the derivative.
inline RailcarGeneratedData& bind_generated_data(const Model& m, Data& d) {
  GeneratedBinding& b = d.kernel_binding;
  if (b.model == &m && b.kernel == m.compiled_kernel.get()) return b.data;
  b.constants = pack_kernel_constants(m);
  b.data = generated_data_of(m, d, b.constants.data());
  b.model = &m;
  b.kernel = m.compiled_kernel.get();
  return b.data;
}

/// After d was copy-assigned (which unbinds it, kernel_binding.hpp, but
/// leaves its pack and pointers as they were): d bound again to m as
/// bind_generated_data bound it before the copy, without packing m's
/// constants again, where it was bound to m and m's kernel then (`model`,
/// `kernel`: d.kernel_binding's model and kernel before the copy) and none
/// of the pointers has moved (the same list as bind_generated_data's: none of
/// d's arrays reallocated by the copy). Returns whether it did; else d stays
/// unbound and the next derivative binds it. For a Data copied once a sample
/// from a run's own (AccelerationProbe), whose Model stays as it is.
inline bool rebind_after_copy(const Model& m, Data& d, const void* model, const void* kernel) {
  GeneratedBinding& b = d.kernel_binding;
  if (model != &m || !kernel || kernel != m.compiled_kernel.get() || b.constants.empty()) return false;
  const RailcarGeneratedData now = generated_data_of(m, d, b.constants.data()), &g = b.data;
  const bool holds = g.constants == now.constants && g.slip == now.slip && g.slip_trial == now.slip_trial &&
                     g.slip_rate == now.slip_rate && g.qdd_prev == now.qdd_prev && g.rail_z == now.rail_z &&
                     g.rail_zd == now.rail_zd && g.rail_y == now.rail_y && g.rail_yd == now.rail_yd &&
                     g.force == now.force && g.plugin_memory == now.plugin_memory &&
                     g.plugin_force == now.plugin_force && g.plugin_params == now.plugin_params &&
                     g.plugin_law == now.plugin_law && g.plugin_failed == -1;
  if (!holds) return false;
  b.model = &m;
  b.kernel = kernel;
  return true;
}

/// Called in a handler: rethrows the current exception as the generic kernel
/// reports a plugin law's exception (naming plugin connector i).
[[noreturn]] void rethrow_plugin_failure(const Model& m, int i);

/// The compiled kernel's derivative and commit (force_kernel.cpp dispatches
/// here when m.compiled_kernel is set).
inline void compiled_derivative(const Model& m, Data& d, const double* y, double* ydot) {
  RailcarGeneratedData& g = bind_generated_data(m, d);
  try {
    m.compiled_kernel->derivative(y, ydot, &g);
  } catch (...) {
    const int failed = g.plugin_failed;
    g.plugin_failed = -1;
    if (failed >= 0) rethrow_plugin_failure(m, failed);
    throw;
  }
}
inline void compiled_commit_step(const Model& m, Data& d, const double* y) {
  m.compiled_kernel->commit(y, &bind_generated_data(m, d));
}

}  // namespace railcar
