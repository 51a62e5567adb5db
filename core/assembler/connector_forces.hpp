// Every built-in connector row's force of the last evaluation (Data::force), in
// one buffer ordered by connector type and, within a type, by row (instance i,
// row r at i * rows_per + r), viewed per type as d.force[type][row].
//
// One buffer so that the compiled kernel writes all its forces through one
// pointer at offsets fixed by the layout: with a pointer per type, seven of the
// sixteen general registers went to force rows, and the straight-line code
// spilled coordinates to the stack instead (docs/performance.md).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "components/connectors/connector_list.hpp"

namespace railcar {

class ConnectorForces {
 public:
  static constexpr size_t kTypes = static_cast<size_t>(kConnectorTypeCount);

  using Starts = std::array<size_t, kTypes + 1>;

  /// Where each type's rows start in the buffer (the last entry: the total),
  /// given rows[t], the number of force rows of type t (count * rows_per).
  /// The compiled kernel bakes these offsets in (kernel_codegen.cpp).
  static Starts starts(const std::array<size_t, kTypes>& rows) {
    Starts s{};
    for (size_t t = 0; t < kTypes; ++t) s[t + 1] = s[t] + rows[t];
    return s;
  }

  ConnectorForces() = default;
  /// All zero at first; rows as for starts().
  explicit ConnectorForces(const std::array<size_t, kTypes>& rows) : start_(starts(rows)) {
    all_.assign(start_[kTypes], 0.0);
  }

  /// Type t's rows.
  std::span<double> operator[](size_t t) { return {all_.data() + start_[t], start_[t + 1] - start_[t]}; }
  std::span<const double> operator[](size_t t) const {
    return {all_.data() + start_[t], start_[t + 1] - start_[t]};
  }
  static constexpr size_t size() { return kTypes; }  // the number of types

  /// Every row of every type, in the order of starts().
  std::span<double> all() { return all_; }
  std::span<const double> all() const { return all_; }

 private:
  Starts start_{};
  std::vector<double> all_;
};

}  // namespace railcar
