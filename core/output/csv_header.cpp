#include "core/output/csv_header.hpp"

namespace railcar {

std::string csv_header(const std::string& name, const std::string& unit) {
  if (unit.empty()) return name;
  std::string h = name;  // appended piece by piece (GCC 12's false -Wrestrict on "a" + b + "c")
  h += " [";
  h += unit;
  h += ']';
  return h;
}


CsvHeaderField split_csv_header(const std::string& field) {
  const size_t open = field.rfind(" [");
  if (open == std::string::npos || field.empty() || field.back() != ']' || open + 3 > field.size())
    return {field, ""};
  return {field.substr(0, open), field.substr(open + 2, field.size() - open - 3)};
}

std::string csv_stat_header(const std::string& header, const std::string& stat) {
  const CsvHeaderField f = split_csv_header(header);
  return csv_header(f.name + "." + stat, f.unit);
}

}  // namespace railcar
