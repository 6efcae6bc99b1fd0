#include "poise/core/check.hpp"

namespace poise::detail {

namespace {
// "…/lib/poise/stability/stability_at.cpp" → "stability_at.cpp": messages never show build paths
std::string base_name(const char* file) {
  const std::string f = file;
  const std::size_t slash = f.find_last_of("/\\");
  return slash == std::string::npos ? f : f.substr(slash + 1);
}
}  // namespace

void throw_invalid_argument(const char* /*cond*/, const std::string& hint, const char* /*file*/, int /*line*/) {
  // the hint is the whole message: it is written for the caller, who cannot act on poise's source location
  throw InvalidArgument(hint);
}


void throw_internal_error(const char* cond, const char* file, int line) {
  throw InternalError(std::string("internal error: '") + cond + "' failed (" + base_name(file) + ":" +
                      std::to_string(line) + ")");
}

}  // namespace poise::detail
