// The byte form the sweep's pieces travel in between processes (MPI ranks,
// Dask workers): sweep rows (sweep_row.hpp) and case files (case_files.hpp).
// Values are copied as the host lays them out: the ranks of one job share an
// architecture (a heterogeneous job would need MPI's own types).
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace railcar::byte_coding {

/// Appends v's bytes.
template <class T>
void put(std::string& b, const T& v) {
  char raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  b.append(raw, sizeof(T));
}

/// Reads values back in order; throws std::runtime_error("<what> bytes: truncated")
/// rather than read past the end.
struct Reader {
  std::string_view b;
  const char* what;  // "sweep row", "case file": the messages' subject
  size_t at = 0;

  template <class T>
  T get() {
    if (b.size() - at < sizeof(T)) truncated();
    T v;
    std::memcpy(&v, b.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  /// The next n bytes as text.
  std::string text(uint64_t n) {
    if (b.size() - at < n) truncated();
    std::string s(b.data() + at, static_cast<size_t>(n));
    at += static_cast<size_t>(n);
    return s;
  }
  [[noreturn]] void truncated() const { throw std::runtime_error(std::string(what) + " bytes: truncated"); }
};

}  // namespace railcar::byte_coding
