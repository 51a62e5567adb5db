#include "core/run/json_text.hpp"

#include <cmath>

namespace railcar {

std::string json_text(const Json& v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string json_string(const std::string& s) { return json_text(Json(s)); }

std::string json_number(double v) { return json_text(json_value(v)); }

Json json_value(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace railcar
