#include "storage/postgres/pg_connection.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace sprung::storage::pg {
namespace {

// Maps a failed result to a status by SQLSTATE (PostgreSQL manual, appendix A).
absl::Status StatusFromError(const char* what, PGconn* conn, const PGresult* result) {
  const char* state = result != nullptr ? PQresultErrorField(result, PG_DIAG_SQLSTATE) : nullptr;
  std::string message = result != nullptr ? PQresultErrorMessage(result) : "";
  if (message.empty()) message = PQerrorMessage(conn);
  while (!message.empty() && message.back() == '\n') message.pop_back();
  const std::string text = absl::StrCat(what, ": ", message);
  const std::string code = state != nullptr ? state : "";
  // No SQLSTATE, or class 08: the connection itself failed. 57P01..57P03: the server is
  // shutting down or starting. All of these pass once a fresh connection gets through.
  if (PQstatus(conn) != CONNECTION_OK || code.empty() || absl::StartsWith(code, "08") ||
      code == "57P01" || code == "57P02" || code == "57P03") {
    return absl::UnavailableError(text);
  }
  if (code == "40001" || code == "40P01") return absl::AbortedError(text);
  // lock_not_available: a lock_timeout ran out on a row another transaction holds.
  if (code == "55P03") return absl::FailedPreconditionError(text);
  if (code == "23505") return absl::AlreadyExistsError(text);
  if (code == "23503") return absl::NotFoundError(text);
  // Class 22 (data exception: bad JSON, bad encoding, out of range) and 23 (other integrity
  // constraints, e.g. CHECK): the caller's data was refused.
  if (absl::StartsWith(code, "22") || absl::StartsWith(code, "23")) {
    return absl::InvalidArgumentError(text);
  }
  return absl::InternalError(absl::StrCat(text, " (SQLSTATE ", code, ")"));
}

}  // namespace

Param Param::Double(double v) {
  if (std::isnan(v)) return Text("NaN");
  if (std::isinf(v)) return Text(v > 0 ? "Infinity" : "-Infinity");
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return Text(std::string(buffer, end));
}

int64_t PgResult::affected() const {
  const char* text = PQcmdTuples(result_.get());
  return text == nullptr || *text == '\0' ? 0 : std::strtoll(text, nullptr, 10);
}

std::string_view PgResult::Text(int row, int col) const {
  return std::string_view(PQgetvalue(result_.get(), row, col),
                          PQgetlength(result_.get(), row, col));
}

int64_t PgResult::Int(int row, int col) const {
  return IsNull(row, col) ? 0 : std::strtoll(PQgetvalue(result_.get(), row, col), nullptr, 10);
}

double PgResult::Double(int row, int col) const {
  // strtod reads PostgreSQL's "NaN", "Infinity" and "-Infinity" as well as its shortest-exact
  // digits (extra_float_digits > 0), so the value is the one that was stored.
  return IsNull(row, col) ? 0.0 : std::strtod(PQgetvalue(result_.get(), row, col), nullptr);
}

std::string PgResult::Bytes(int row, int col) const {
  if (IsNull(row, col)) return std::string();
  size_t length = 0;
  unsigned char* bytes = PQunescapeBytea(
      reinterpret_cast<const unsigned char*>(PQgetvalue(result_.get(), row, col)), &length);
  if (bytes == nullptr) return std::string();
  std::string out(reinterpret_cast<const char*>(bytes), length);
  PQfreemem(bytes);
  return out;
}

absl::StatusOr<std::unique_ptr<PgConnection>> PgConnection::Connect(
    const std::string& conninfo, std::chrono::seconds connect_timeout) {
  // expand_dbname=1: the first "dbname" may be a whole conninfo string or URL; the keys after
  // it override what it says.
  const std::string timeout = std::to_string(connect_timeout.count());
  const char* keys[] = {"dbname", "connect_timeout", "client_encoding", "application_name",
                        nullptr};
  const char* values[] = {conninfo.c_str(), timeout.c_str(), "UTF8", "sprung", nullptr};
  PGconn* conn = PQconnectdbParams(keys, values, /*expand_dbname=*/1);
  if (conn == nullptr) return absl::ResourceExhaustedError("libpq: out of memory");
  std::unique_ptr<PgConnection> connection(new PgConnection(conn));
  // NOTICEs ("relation ... already exists, skipping" from idempotent migrations) are chatter,
  // not errors: libpq would print them on stderr of every process using the store.
  PQsetNoticeProcessor(conn, [](void*, const char*) {}, nullptr);
  if (PQstatus(conn) != CONNECTION_OK) {
    std::string message = PQerrorMessage(conn);
    while (!message.empty() && message.back() == '\n') message.pop_back();
    // Refused, timed out, server starting: all worth another try later.
    return absl::UnavailableError(absl::StrCat("connect to PostgreSQL: ", message));
  }
  // Shortest-exact float output whatever the server's default, so doubles round-trip. A
  // transaction left idle for 5 s is ended by the server: its client was paused or cut off
  // mid-transaction (every transaction here sends its statements back to back), and the rows
  // it holds, such as a lease row inside a fenced commit, must not block a replica taking
  // the study over for longer than that (docs/storage.md, "Leases").
  if (absl::Status s = connection->ExecScript(
          "SET session defaults",
          "SET extra_float_digits = 3; SET idle_in_transaction_session_timeout = 5000");
      !s.ok()) {
    return s;
  }
  return connection;
}

PgConnection::~PgConnection() { PQfinish(conn_); }

absl::Status PgConnection::CheckResult(const char* what, PGresult* result,
                                       ExecStatusType expected_a, ExecStatusType expected_b) {
  const ExecStatusType status = result != nullptr ? PQresultStatus(result) : PGRES_FATAL_ERROR;
  if (status == expected_a || status == expected_b) return absl::OkStatus();
  return StatusFromError(what, conn_, result);
}

absl::StatusOr<PgResult> PgConnection::Exec(const Query& query, const std::vector<Param>& params) {
  std::vector<const char*> values;
  std::vector<int> lengths;
  std::vector<int> formats;
  for (const Param& param : params) {
    // Text parameters travel as C strings: a NUL would silently cut the value short.
    if (param.value.has_value() && !param.binary && param.value->find('\0') != std::string::npos) {
      return absl::InvalidArgumentError(
          absl::StrCat(query.name, ": text values cannot contain NUL bytes"));
    }
    values.push_back(param.value.has_value() ? param.value->data() : nullptr);
    lengths.push_back(param.value.has_value() ? static_cast<int>(param.value->size()) : 0);
    formats.push_back(param.binary ? 1 : 0);
  }
  if (!prepared_.contains(query.name)) {
    // Parameter types come from the casts in the SQL ($1::bigint[] ...).
    PgResult prepared(PQprepare(conn_, query.name, query.sql, 0, nullptr));
    if (absl::Status s =
            CheckResult(query.name, prepared.get(), PGRES_COMMAND_OK, PGRES_COMMAND_OK);
        !s.ok()) {
      return s;
    }
    prepared_.insert(query.name);
  }
  PgResult owned(PQexecPrepared(conn_, query.name, static_cast<int>(params.size()), values.data(),
                                lengths.data(), formats.data(),
                                /*resultFormat=*/0));
  if (absl::Status s = CheckResult(query.name, owned.get(), PGRES_COMMAND_OK, PGRES_TUPLES_OK);
      !s.ok()) {
    return s;
  }
  return owned;
}

absl::Status PgConnection::ExecScript(const char* what, const char* sql) {
  PgResult result(PQexec(conn_, sql));
  return CheckResult(what, result.get(), PGRES_COMMAND_OK, PGRES_TUPLES_OK);
}

}  // namespace sprung::storage::pg
