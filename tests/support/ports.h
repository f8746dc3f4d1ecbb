// Free loopback TCP ports for multi-process tests. Thread-safe.
#ifndef SPRUNG_TESTS_SUPPORT_PORTS_H_
#define SPRUNG_TESTS_SUPPORT_PORTS_H_

#include "absl/status/statusor.h"

namespace sprung::testing {

// A port on 127.0.0.1 that was free a moment ago (the kernel picked it for a bound socket,
// which is then closed). Another process may take it before the caller does; servers that
// accept port 0 and report the bound port (sprung-worker does) avoid that race entirely.
absl::StatusOr<int> PickFreeLoopbackPort();

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_PORTS_H_
