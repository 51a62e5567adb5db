#include "core/app/case_files.hpp"

#include <cstring>
#include <stdexcept>

namespace railcar {

namespace {

// "RCF1": case files of this layout; the host's byte order, as sweep rows (core/app/sweep_row.cpp).
constexpr uint32_t kMagic = 0x31464352;

template <class T>
void put(std::string& b, const T& v) {
  char raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  b.append(raw, sizeof(T));
}

void put_text(std::string& b, const std::string& s, bool wide) {
  if (wide)
    put(b, static_cast<uint64_t>(s.size()));
  else
    put(b, static_cast<uint32_t>(s.size()));
  b.append(s);
}

struct Reader {
  std::string_view b;
  size_t at = 0;
  template <class T>
  T get() {
    if (b.size() - at < sizeof(T)) throw std::runtime_error("case file bytes: truncated");
    T v;
    std::memcpy(&v, b.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::string text(bool wide) {
    const uint64_t n = wide ? get<uint64_t>() : get<uint32_t>();
    if (b.size() - at < n) throw std::runtime_error("case file bytes: truncated");
    std::string s(b.data() + at, static_cast<size_t>(n));
    at += static_cast<size_t>(n);
    return s;
  }
};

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
  Reader r{bytes};
  while (r.at < bytes.size()) {
    if (r.get<uint32_t>() != kMagic) throw std::runtime_error("case file bytes: not case files (bad magic)");
    CaseFiles f;
    f.index = r.get<uint64_t>();
    f.folder = r.text(false);
    const uint32_t n = r.get<uint32_t>();
    for (uint32_t k = 0; k < n; ++k) {
      std::string name = r.text(false);
      f.files.emplace_back(std::move(name), r.text(true));
    }
    all.push_back(std::move(f));
  }
  return all;
}

}  // namespace railcar
