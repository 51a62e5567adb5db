#include "core/app/failure_report.hpp"

#include <cstdio>
#include <string>

#include "core/app/exit_codes.hpp"
#include "core/app/stop_signals.hpp"
#include "core/util/file_text.hpp"

namespace railcar {

int report_failure(const std::exception_ptr& failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const BadInput& e) {
    const std::string what = e.what();
    // Loader diagnostics are complete lines already (`file:line:col: error: ...`).
    if (what.find(": error: ") != std::string::npos) std::fputs(what.c_str(), stderr);
    else std::fprintf(stderr, "railcar: error: %s\n", what.c_str());
    return kExitBadInput;
  } catch (const UnreadableFile& e) {  // an input file of the wrong kind (core/util/file_text.hpp)
    std::fprintf(stderr, "railcar: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const UnwritableFile& e) {  // an output that cannot be written
    std::fprintf(stderr, "railcar: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "railcar: %s\n", e.what());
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
