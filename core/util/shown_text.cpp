#include "core/util/shown_text.hpp"

namespace railcar {

std::string shown_text(std::string_view text) {
  static const char hex[] = "0123456789abcdef";
  std::string shown;
  shown.reserve(text.size());
  for (const char ch : text) {
    const auto b = static_cast<unsigned char>(ch);
    if (ch == '\n') shown += "\\n";
    else if (b < 0x20 || b == 0x7f) shown += std::string("\\x") + hex[b >> 4] + hex[b & 15];
    else shown += ch;  // bytes >= 0x80 are UTF-8 of a name, kept
  }
  return shown;
}

}  // namespace railcar
