#include "core/spec/diagnostics.hpp"

namespace railcar {

std::string Diagnostic::format() const {
  std::string s = pos.file + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": error: ";
  if (!subject.empty()) s += subject + ": ";
  return s + message;
}

std::string Diagnostics::text() const {
  std::string s;
  for (const auto& d : list_) s += d.format() + "\n";
  return s;
}

}  // namespace railcar
