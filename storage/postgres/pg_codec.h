// Conversions between store records and the text forms PostgreSQL parameters and results use:
// array literals ('{1.5,NaN}', '{"a\"b",NULL}') and the JSON of parameter/metric maps.
//
// Doubles round-trip exactly: arrays use the shortest representation that reads back as the
// same double (and PostgreSQL's NaN/Infinity spellings); JSON, which has no NaN or infinity,
// carries those three values as the strings "NaN", "Infinity" and "-Infinity".
#ifndef SPRUNG_STORAGE_POSTGRES_PG_CODEC_H_
#define SPRUNG_STORAGE_POSTGRES_PG_CODEC_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace sprung::storage::pg {

// '{1.5,NaN,-Infinity}'
std::string Float8ArrayLiteral(const std::vector<double>& values);
// '{1,2,3}'
std::string Int64ArrayLiteral(const std::vector<int64_t>& values);
// '{"a","b\"c",NULL}': every element quoted, backslash and double quote escaped.
std::string TextArrayLiteral(const std::vector<std::optional<std::string>>& values);

// Parse PostgreSQL's output of a one-dimensional float8[] / bigint[] without NULLs.
absl::StatusOr<std::vector<double>> ParseFloat8Array(std::string_view text);
absl::StatusOr<std::vector<int64_t>> ParseInt64Array(std::string_view text);

// {"name": value, ...}. INVALID_ARGUMENT when a name is not valid UTF-8.
absl::StatusOr<std::string> DoubleMapToJson(const std::map<std::string, double>& values);
absl::StatusOr<std::map<std::string, double>> DoubleMapFromJson(std::string_view json);

}  // namespace sprung::storage::pg

#endif  // SPRUNG_STORAGE_POSTGRES_PG_CODEC_H_
