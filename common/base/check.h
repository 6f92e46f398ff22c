// CHECK macros for programming errors: a violated invariant is a bug, not an
// input error, so it logs where it happened and aborts. Input from files, the
// network or users is validated with Status (status.h) and never reaches a
// CHECK.

#ifndef REMPS_COMMON_BASE_CHECK_H_
#define REMPS_COMMON_BASE_CHECK_H_

namespace remps::internal {
[[noreturn]] void CheckFailed(const char* file, int line,
                              const char* condition);
}  // namespace remps::internal

#define REMPS_CHECK(condition)                                        \
  do {                                                                \
    if (!(condition)) [[unlikely]] {                                  \
      ::remps::internal::CheckFailed(__FILE__, __LINE__, #condition); \
    }                                                                 \
  } while (false)

// Checks only in debug builds: for hot paths whose callers validated the input
// once.
#ifdef NDEBUG
#define REMPS_DCHECK(condition) \
  do {                          \
  } while (false && (condition))
#else
#define REMPS_DCHECK(condition) REMPS_CHECK(condition)
#endif

#endif  // REMPS_COMMON_BASE_CHECK_H_
