#include "cli/errors.hpp"

#include <new>

namespace orient::cli {

int unexpected_failure(std::exception_ptr error, std::string& message) {
  try {
    std::rethrow_exception(error);
  } catch (const std::bad_alloc&) {
    message = "out of memory";
  } catch (const std::exception& e) {
    message = std::string("internal error: ") + e.what() + " (a bug: please report it)";
  } catch (...) {
    message = "internal error: an unknown exception (a bug: please report it)";
  }
  return kInternal;
}

}  // namespace orient::cli
