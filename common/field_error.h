// The one shape of a user-input error: "FIELD: WHAT", with FIELD the dotted path of the
// offending field as the user wrote it (e.g. "scenarios[2].road.class") and WHAT what is wrong
// with it and, where it helps, what would be accepted.
#ifndef SPRUNG_COMMON_FIELD_ERROR_H_
#define SPRUNG_COMMON_FIELD_ERROR_H_

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace sprung {

inline absl::Status FieldError(absl::string_view field, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat(field, ": ", what));
}

}  // namespace sprung

#endif  // SPRUNG_COMMON_FIELD_ERROR_H_
