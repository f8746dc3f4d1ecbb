// Small helpers for absl::Status plumbing and programmer-error checks.
// This Abseil (20220623) has no absl/log or absl/check, hence SPRUNG_CHECK.
#ifndef SPRUNG_COMMON_STATUS_MACROS_H_
#define SPRUNG_COMMON_STATUS_MACROS_H_

#include <cstdio>
#include <cstdlib>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

// Aborts with file and line when `cond` is false. For invariants only, never for user input.
#define SPRUNG_CHECK(cond)                                                    \
  do {                                                                        \
    if (!(cond)) {                                                            \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, \
                   #cond);                                                    \
      std::abort();                                                           \
    }                                                                         \
  } while (0)

#define SPRUNG_RETURN_IF_ERROR(expr)             \
  do {                                           \
    ::absl::Status sprung_status_ = (expr);      \
    if (!sprung_status_.ok()) return sprung_status_; \
  } while (0)

#define SPRUNG_CONCAT_INNER_(a, b) a##b
#define SPRUNG_CONCAT_(a, b) SPRUNG_CONCAT_INNER_(a, b)

// SPRUNG_ASSIGN_OR_RETURN(auto x, MakeX()); returns the error status when MakeX fails.
#define SPRUNG_ASSIGN_OR_RETURN(lhs, expr) \
  SPRUNG_ASSIGN_OR_RETURN_IMPL_(SPRUNG_CONCAT_(sprung_or_, __LINE__), lhs, expr)
#define SPRUNG_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                                  \
  if (!tmp.ok()) return tmp.status();                 \
  lhs = std::move(tmp).value()

#endif  // SPRUNG_COMMON_STATUS_MACROS_H_
