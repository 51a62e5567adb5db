#include "core/output/json_text.hpp"

#include <cmath>

namespace railcar {

std::string json_text(const Json& v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string json_string(const std::string& s) { return json_text(Json(s)); }

std::string json_inline(const Json& v) {
  if (v.is_object()) {
    std::string s = "{";
    bool first = true;
    for (const auto& [key, value] : v.items()) {
      s += (first ? "" : ", ") + json_string(key) + ": " + json_inline(value);
      first = false;
    }
    return s + "}";
  }
  if (v.is_array()) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_inline(v[i]);
    return s + "]";
  }
  return json_text(v);
}

std::string json_lines(const Json& object) {
  std::string s = "{";
  bool first = true;
  for (const auto& [key, value] : object.items()) {
    s += (first ? "\n  " : ",\n  ") + json_string(key) + ": " + json_inline(value);
    first = false;
  }
  return s + "\n}";
}

Json json_value(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace railcar
