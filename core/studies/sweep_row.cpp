#include "core/studies/sweep_row.hpp"

#include <cstring>
#include <stdexcept>

#include "core/output/byte_coding.hpp"

namespace railcar {

namespace {

// "RCR1": a row of this layout. Byte order is the host's: ranks of one job
// share an architecture (a heterogeneous job would need MPI's own types).
constexpr uint32_t kMagic = 0x31524352;

using byte_coding::put;

}  // namespace

bool SweepRow::operator==(const SweepRow& o) const {
  return index == o.index && status == o.status && std::memcmp(&speed, &o.speed, sizeof speed) == 0 &&
         values.size() == o.values.size() &&
         (values.empty() || std::memcmp(values.data(), o.values.data(), values.size() * sizeof(double)) == 0) &&
         reason == o.reason;
}

void append_row_bytes(std::string& b, const SweepRow& r) {
  put(b, kMagic);
  put(b, r.index);
  put(b, static_cast<uint32_t>(r.status));
  put(b, r.speed);
  put(b, static_cast<uint32_t>(r.values.size()));
  put(b, static_cast<uint32_t>(r.reason.size()));
  b.append(reinterpret_cast<const char*>(r.values.data()), r.values.size() * sizeof(double));
  b.append(r.reason);
}

std::string row_bytes(const SweepRow& row) {
  std::string b;
  append_row_bytes(b, row);
  return b;
}

std::vector<SweepRow> rows_from_bytes(std::string_view bytes) {
  std::vector<SweepRow> rows;
  byte_coding::Reader r{bytes, "sweep row"};
  while (r.at < bytes.size()) {
    if (r.get<uint32_t>() != kMagic) throw std::runtime_error("sweep row bytes: not a row (bad magic)");
    SweepRow row;
    row.index = r.get<uint64_t>();
    const uint32_t status = r.get<uint32_t>();
    if (status > static_cast<uint32_t>(RunStatus::interrupted)) throw std::runtime_error("sweep row bytes: bad status");
    row.status = static_cast<RunStatus>(status);
    row.speed = r.get<double>();
    const uint32_t n = r.get<uint32_t>(), reason = r.get<uint32_t>();
    if ((bytes.size() - r.at) / sizeof(double) < n) throw std::runtime_error("sweep row bytes: truncated");
    row.values.resize(n);
    if (n) std::memcpy(row.values.data(), bytes.data() + r.at, n * sizeof(double));
    r.at += n * sizeof(double);
    if (bytes.size() - r.at < reason) throw std::runtime_error("sweep row bytes: truncated");
    row.reason.assign(bytes.data() + r.at, reason);
    r.at += reason;
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace railcar
