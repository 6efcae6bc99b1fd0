#pragma once
// Argument checks that throw (never abort in lib/), after CGAL's and Pinocchio's checking macros.

#include <stdexcept>
#include <string>

namespace poise {

/// Bad caller input at a public boundary: a precondition of the documented contract does not hold.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// An internal invariant failed: a bug in poise, never the user's fault.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace detail {
[[noreturn]] void throw_invalid_argument(const char* cond, const std::string& hint, const char* file,
                                         int line);
[[noreturn]] void throw_internal_error(const char* cond, const char* file, int line);
}  // namespace detail

}  // namespace poise

/// Throws poise::InvalidArgument naming the failed condition and a hint for the caller.
#define POISE_CHECK_ARG(cond, hint)                                                 \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      ::poise::detail::throw_invalid_argument(#cond, (hint), __FILE__, __LINE__);   \
    }                                                                               \
  } while (false)

/// Throws poise::InvalidArgument when a size differs from the expected one.
#define POISE_CHECK_SIZE(got, expected)                                                        \
  POISE_CHECK_ARG((got) == (expected), "expected size " + std::to_string(expected) + ", got " + \
                                           std::to_string(got))

/// Internal invariant, checked in every build type (they are cheap); throws poise::InternalError.
#define POISE_ASSERT(cond)                                                  \
  do {                                                                      \
    if (!(cond)) {                                                          \
      ::poise::detail::throw_internal_error(#cond, __FILE__, __LINE__);     \
    }                                                                       \
  } while (false)
