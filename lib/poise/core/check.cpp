#include "poise/core/check.hpp"

namespace poise::detail {

void throw_invalid_argument(const char* cond, const std::string& hint, const char* file, int line) {
  throw InvalidArgument(hint + " (check '" + cond + "' failed at " + file + ":" + std::to_string(line) +
                        ")");
}


void throw_internal_error(const char* cond, const char* file, int line) {
  throw InternalError(std::string("internal error: '") + cond + "' failed at " + file + ":" +
                      std::to_string(line));
}

}  // namespace poise::detail
