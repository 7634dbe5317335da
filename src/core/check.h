// Invariant checks: a failed check is a bug in urbanray, never a user error, so it aborts
// with the source file and line instead of throwing.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace urbanray::detail {
[[noreturn]] inline void check_failed(const char* condition, const char* message, const char* file,
                                      int line) {
  std::fprintf(stderr, "%s:%d: invariant violated: %s (%s)\n", file, line, condition, message);
  std::abort();
}
}  // namespace urbanray::detail

// UR_CHECK(condition, "what must hold"): always on, also in release builds.
#define UR_CHECK(condition, message)                                                             \
  do {                                                                                           \
    if (!(condition)) ::urbanray::detail::check_failed(#condition, message, __FILE__, __LINE__); \
  } while (false)
