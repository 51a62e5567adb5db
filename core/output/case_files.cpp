#include "core/output/case_files.hpp"

#include <stdexcept>

#include "core/output/byte_coding.hpp"

namespace railcar {

namespace {

// "RCF1": case files of this layout; the host's byte order, as sweep rows (core/studies/sweep_row.cpp).
constexpr uint32_t kMagic = 0x31464352;

using byte_coding::put;

void put_text(std::string& b, const std::string& s, bool wide) {
  if (wide)
    put(b, static_cast<uint64_t>(s.size()));
  else
    put(b, static_cast<uint32_t>(s.size()));
  b.append(s);
}

/// A length (4 bytes, or 8 if wide) and that many bytes of text.
std::string get_text(byte_coding::Reader& r, bool wide) { return r.text(wide ? r.get<uint64_t>() : r.get<uint32_t>()); }

}  // namespace

void append_case_files_bytes(std::string& b, const CaseFiles& f) {
  put(b, kMagic);
  put(b, f.index);
  put_text(b, f.folder, false);
  put(b, static_cast<uint32_t>(f.files.size()));
  for (const auto& [name, content] : f.files) {
    put_text(b, name, false);
    put_text(b, content, true);  // a long history.csv may exceed 4 GB
  }
}

std::vector<CaseFiles> case_files_from_bytes(std::string_view bytes) {
  std::vector<CaseFiles> all;
  byte_coding::Reader r{bytes, "case file"};
  while (r.at < bytes.size()) {
    if (r.get<uint32_t>() != kMagic) throw std::runtime_error("case file bytes: not case files (bad magic)");
    CaseFiles f;
    f.index = r.get<uint64_t>();
    f.folder = get_text(r, false);
    const uint32_t n = r.get<uint32_t>();
    for (uint32_t k = 0; k < n; ++k) {
      std::string name = get_text(r, false);
      f.files.emplace_back(std::move(name), get_text(r, true));
    }
    all.push_back(std::move(f));
  }
  return all;
}

}  // namespace railcar
