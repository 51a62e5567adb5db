#include "core/run/acceleration.hpp"

#include "core/kernel/force_kernel.hpp"

namespace railcar {

const std::vector<double>& AccelerationProbe::operator()(const Model& m, const Data& d, const std::vector<double>& y) {
  scratch_ = d;  // copy-assignment: the vectors keep their capacity, no allocation after the first call
  ydot_.resize(y.size());
  derivative(m, scratch_, y.data(), ydot_.data());
  return ydot_;
}

}  // namespace railcar
