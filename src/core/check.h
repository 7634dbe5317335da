// Invariant checks: a failed check is a bug in urbanray, never a user error, so it aborts
// with the source file and line instead of throwing. Always on, also in release builds.
//
//   UR_CHECK(condition, "what must hold")
//   UR_CHECK_EQ(a, b, "what must hold")    and _NE, _LT, _LE, _GT, _GE: as pbrt's CHECK_EQ,
//                                          the message also prints both operands' values
//
// Each operand is evaluated once. Integers compare by value whatever their signedness;
// everything else by the operands' own == and <.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <type_traits>
#include <utility>

namespace urbanray::detail {

[[noreturn]] inline void check_failed(const char* condition, const char* message, const char* file,
                                      int line) {
  std::fprintf(stderr, "%s:%d: invariant violated: %s (%s)\n", file, line, condition, message);
  std::abort();
}

// One operand's value as a check's message prints it.
template <typename T>
void print_check_operand(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    std::fputs(value ? "true" : "false", stderr);
  } else if constexpr (std::is_enum_v<T>) {
    std::fprintf(stderr, "%lld",
                 static_cast<long long>(static_cast<std::underlying_type_t<T>>(value)));
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    std::fprintf(stderr, "%lld", static_cast<long long>(value));
  } else if constexpr (std::is_integral_v<T>) {
    std::fprintf(stderr, "%llu", static_cast<unsigned long long>(value));
  } else if constexpr (std::is_floating_point_v<T>) {
    std::fprintf(stderr, "%.17g", static_cast<double>(value));
  } else if constexpr (std::is_null_pointer_v<T>) {
    std::fputs("nullptr", stderr);
  } else if constexpr (std::is_pointer_v<T>) {
    std::fprintf(stderr, "%p", static_cast<const void*>(value));
  } else if constexpr (std::is_convertible_v<const T&, std::string_view>) {
    const std::string_view text = value;
    std::fprintf(stderr, "\"%.*s\"", static_cast<int>(text.size()), text.data());
  } else {
    std::fputs("(a value that cannot be printed)", stderr);
  }
}

// Integers of different signedness compare by value (std::cmp_less and kin), so that
// UR_CHECK_GE(v.size(), 3, ...) means what it says without a sign-compare warning.
template <typename T>
inline constexpr bool kComparesAsInteger =
    std::is_integral_v<T> && !std::is_same_v<T, bool> && !std::is_same_v<T, char> &&
    !std::is_same_v<T, wchar_t> && !std::is_same_v<T, char8_t> && !std::is_same_v<T, char16_t> &&
    !std::is_same_v<T, char32_t>;

// check_equal, check_not_equal, check_less, ...: the comparison, by value for integers.
#define UR_DEFINE_CHECK_COMPARISON_(name, integer_comparison, operation) \
  template <typename A, typename B>                                      \
  constexpr bool name(const A& a, const B& b) {                          \
    if constexpr (kComparesAsInteger<A> && kComparesAsInteger<B>) {      \
      return std::integer_comparison(a, b);                              \
    } else {                                                             \
      return a operation b;                                              \
    }                                                                    \
  }
UR_DEFINE_CHECK_COMPARISON_(check_equal, cmp_equal, ==)
UR_DEFINE_CHECK_COMPARISON_(check_not_equal, cmp_not_equal, !=)
UR_DEFINE_CHECK_COMPARISON_(check_less, cmp_less, <)
UR_DEFINE_CHECK_COMPARISON_(check_less_equal, cmp_less_equal, <=)
UR_DEFINE_CHECK_COMPARISON_(check_greater, cmp_greater, >)
UR_DEFINE_CHECK_COMPARISON_(check_greater_equal, cmp_greater_equal, >=)
#undef UR_DEFINE_CHECK_COMPARISON_

// "file:line: invariant violated: a < b (message): a = 3, b = 2", then abort.
template <typename A, typename B>
[[noreturn]] void check_comparison_failed(const char* a_text, const char* operation,
                                          const char* b_text, const A& a, const B& b,
                                          const char* message, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: invariant violated: %s %s %s (%s): %s = ", file, line, a_text,
               operation, b_text, message, a_text);
  print_check_operand(a);
  std::fprintf(stderr, ", %s = ", b_text);
  print_check_operand(b);
  std::fputc('\n', stderr);
  std::abort();
}

}  // namespace urbanray::detail

#define UR_CHECK(condition, message)                                                             \
  do {                                                                                           \
    if (!(condition)) ::urbanray::detail::check_failed(#condition, message, __FILE__, __LINE__); \
  } while (false)

// holds: an expression in ur_check_a_ and ur_check_b_ (the operands, each evaluated once).
#define UR_CHECK_COMPARISON_(a, operation, b, holds, message)                                  \
  do {                                                                                         \
    const auto& ur_check_a_ = (a);                                                             \
    const auto& ur_check_b_ = (b);                                                             \
    if (!(holds)) {                                                                            \
      ::urbanray::detail::check_comparison_failed(#a, operation, #b, ur_check_a_, ur_check_b_, \
                                                  message, __FILE__, __LINE__);                \
    }                                                                                          \
  } while (false)

#define UR_CHECK_EQ(a, b, message)                                                            \
  UR_CHECK_COMPARISON_(a, "==", b, ::urbanray::detail::check_equal(ur_check_a_, ur_check_b_), \
                       message)
#define UR_CHECK_NE(a, b, message)                                                                \
  UR_CHECK_COMPARISON_(a, "!=", b, ::urbanray::detail::check_not_equal(ur_check_a_, ur_check_b_), \
                       message)
#define UR_CHECK_LT(a, b, message) \
  UR_CHECK_COMPARISON_(a, "<", b, ::urbanray::detail::check_less(ur_check_a_, ur_check_b_), message)
#define UR_CHECK_LE(a, b, message)                                                                 \
  UR_CHECK_COMPARISON_(a, "<=", b, ::urbanray::detail::check_less_equal(ur_check_a_, ur_check_b_), \
                       message)
#define UR_CHECK_GT(a, b, message)                                                             \
  UR_CHECK_COMPARISON_(a, ">", b, ::urbanray::detail::check_greater(ur_check_a_, ur_check_b_), \
                       message)
#define UR_CHECK_GE(a, b, message) \
  UR_CHECK_COMPARISON_(a, ">=", b, \
                       ::urbanray::detail::check_greater_equal(ur_check_a_, ur_check_b_), message)
