// Text echoed from user input (a command-line argument, a record's value, a
// name in a file) into a diagnostic: its control characters are shown as
// escapes, so that it can neither break the one-line message nor reach the
// terminal as a control sequence (an ESC from a hostile summary.json).
#pragma once

#include <string>
#include <string_view>

namespace railcar {

/// `text` with '\n' as "\n" and every other control byte (and DEL) as "\xNN".
std::string shown_text(std::string_view text);

}  // namespace railcar
