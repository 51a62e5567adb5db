#include "core/output/failure_report.hpp"

#include <cstdio>
#include <string>

#include "core/output/bad_input_report.hpp"
#include "core/util/exit_codes.hpp"
#include "core/util/stop_signals.hpp"
#include "core/util/file_text.hpp"
#include "core/util/shown_text.hpp"

namespace railcar {

int report_failure(const std::exception_ptr& failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const BadInput& e) {  // railcar's diagnostics as they are, other messages prefixed (bad_input_report.hpp)
    std::fputs(bad_input_report(e).c_str(), stderr);
    return kExitBadInput;
  } catch (const UnreadableFile& e) {  // an input file of the wrong kind (core/util/file_text.hpp)
    std::fputs(bad_input_report(e).c_str(), stderr);
    return kExitBadInput;
  } catch (const UnwritableFile& e) {  // an output that cannot be written
    std::fputs(bad_input_report(e).c_str(), stderr);
    return kExitBadInput;
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "railcar: %s\n", shown_text(e.what()).c_str());
    return interrupted_exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railcar: internal error: %s\n", e.what());
    return kExitInternal;
  } catch (...) {  // e.g. plugin code throwing something that is not a std::exception
    std::fprintf(stderr, "railcar: internal error: an exception that is not a std::exception\n");
    return kExitInternal;
  }
}

}  // namespace railcar
