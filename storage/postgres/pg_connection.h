// PgConnection: one libpq connection that runs named, parameterised queries.
//
// Every statement the store runs is a `Query` constant (queries.h) with $n parameters; it is
// prepared on first use on each connection and then executed with PQexecPrepared, so values
// never become part of SQL text. Errors come back as absl::Status:
//   UNAVAILABLE  the connection is gone or the server is shutting down / starting (retryable)
//   ABORTED      serialization failure or deadlock (retryable)
//   ALREADY_EXISTS, NOT_FOUND (foreign key), INVALID_ARGUMENT (bad data), INTERNAL otherwise.
//
// Thread safety: none; a connection is used by one thread at a time (ConnectionPool leases).
#ifndef SPRUNG_STORAGE_POSTGRES_PG_CONNECTION_H_
#define SPRUNG_STORAGE_POSTGRES_PG_CONNECTION_H_

#include <libpq-fe.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace sprung::storage::pg {

// A named SQL statement. `name` is the prepared-statement name and must be unique.
struct Query {
  const char* name;
  const char* sql;
};

// One query parameter: text (the usual case), binary bytes (bytea), or NULL.
struct Param {
  std::optional<std::string> value;
  bool binary = false;

  static Param Text(std::string text) { return Param{std::move(text), false}; }
  static Param Bytes(std::string bytes) { return Param{std::move(bytes), true}; }
  static Param Null() { return Param{std::nullopt, false}; }
  static Param Int(int64_t v) { return Text(std::to_string(v)); }
  static Param Double(double v);  // exact: shortest round-trip text, NaN and ±Infinity
};

// Owns a PGresult; typed accessors over its text-format cells.
class PgResult {
 public:
  explicit PgResult(PGresult* result) : result_(result, &PQclear) {}
  PGresult* get() const { return result_.get(); }
  int rows() const { return PQntuples(result_.get()); }
  // Rows an INSERT/UPDATE/DELETE touched.
  int64_t affected() const;
  bool IsNull(int row, int col) const { return PQgetisnull(result_.get(), row, col) != 0; }
  std::string_view Text(int row, int col) const;
  int64_t Int(int row, int col) const;
  double Double(int row, int col) const;
  std::string Bytes(int row, int col) const;  // a bytea column (text format, hex)

 private:
  std::unique_ptr<PGresult, decltype(&PQclear)> result_;
};

class PgConnection {
 public:
  // `conninfo` is a libpq key/value string or a postgresql:// URL.
  static absl::StatusOr<std::unique_ptr<PgConnection>> Connect(
      const std::string& conninfo, std::chrono::seconds connect_timeout);
  ~PgConnection();
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  absl::StatusOr<PgResult> Exec(const Query& query, const std::vector<Param>& params = {});
  // Runs trusted, static SQL (a migration file: several statements, no parameters).
  absl::Status ExecScript(const char* what, const char* sql);
  // True once the connection is unusable; the pool then drops it instead of reusing it.
  bool broken() const { return PQstatus(conn_) != CONNECTION_OK; }

 private:
  explicit PgConnection(PGconn* conn) : conn_(conn) {}
  absl::Status CheckResult(const char* what, PGresult* result, ExecStatusType expected_a,
                           ExecStatusType expected_b);

  PGconn* conn_;
  std::unordered_set<std::string> prepared_;  // statement names prepared on this connection
};

// True for errors worth retrying on a fresh connection after a back-off.
inline bool IsTransient(const absl::Status& status) {
  return status.code() == absl::StatusCode::kUnavailable ||
         status.code() == absl::StatusCode::kAborted;
}

}  // namespace sprung::storage::pg

#endif  // SPRUNG_STORAGE_POSTGRES_PG_CONNECTION_H_
