#include "core/run/acceleration.hpp"

#include "core/kernel/compiled_kernel.hpp"
#include "core/kernel/force_kernel.hpp"

namespace railcar {

const std::vector<double>& AccelerationProbe::operator()(const Model& m, const Data& d, const std::vector<double>& y) {
  // Copy-assignment: the vectors keep their capacity, no allocation after the
  // first call. It unbinds scratch_ from the compiled kernel; where nothing
  // moved, the binding of the last call is kept (rebind_after_copy), so
  // that m's constants are not packed again at every sample.
  const void* model = scratch_.kernel_binding.model;
  const void* kernel = scratch_.kernel_binding.kernel;
  scratch_ = d;
  rebind_after_copy(m, scratch_, model, kernel);
  ydot_.resize(y.size());
  derivative(m, scratch_, y.data(), ydot_.data());
  return ydot_;
}

}  // namespace railcar
