#include "core/output/bad_input_report.hpp"

#include <algorithm>

#include "core/util/exit_codes.hpp"
#include "core/util/shown_text.hpp"

namespace railcar {

std::string bad_input_report(const std::exception& e) {
  const std::string what = e.what();
  if (!dynamic_cast<const DiagnosedInput*>(&e)) return "railcar: error: " + shown_text(what) + "\n";
  std::string text;  // the newlines between railcar's lines are kept; any other control character is shown
  for (size_t from = 0; from < what.size();) {
    const size_t end = std::min(what.find('\n', from), what.size());
    text += shown_text(what.substr(from, end - from)) + "\n";
    from = end + 1;
  }
  return text;
}

}  // namespace railcar
