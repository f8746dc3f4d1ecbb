#include "storage/postgres/testing/local_postgres.h"

#include <libpq-fe.h>

#include <filesystem>

#include "gtest/gtest.h"

namespace sprung::pgtest {
namespace {

// SELECT 1 through a fresh connection; the error message when it fails.
std::string QueryOne(const std::string& conninfo) {
  PGconn* conn = PQconnectdb(conninfo.c_str());
  std::string answer;
  if (PQstatus(conn) != CONNECTION_OK) {
    answer = std::string("connect: ") + PQerrorMessage(conn);
  } else {
    PGresult* result = PQexec(conn, "SELECT 1");
    answer = PQresultStatus(result) == PGRES_TUPLES_OK ? PQgetvalue(result, 0, 0)
                                                       : PQresultErrorMessage(result);
    PQclear(result);
  }
  PQfinish(conn);
  return answer;
}

TEST(LocalPostgres, StartedServerAcceptsConnectionsOnItsDatabase) {
  absl::StatusOr<std::unique_ptr<LocalPostgres>> pg = LocalPostgres::Start();
  ASSERT_TRUE(pg.ok()) << pg.status();
  EXPECT_TRUE((*pg)->running());
  EXPECT_GT((*pg)->port(), 0);
  EXPECT_EQ(QueryOne((*pg)->ConnectionString()), "1");
  EXPECT_EQ(QueryOne((*pg)->Url()), "1");
}

TEST(LocalPostgres, RestartKeepsThePortAndTheData) {
  absl::StatusOr<std::unique_ptr<LocalPostgres>> pg = LocalPostgres::Start();
  ASSERT_TRUE(pg.ok()) << pg.status();
  const int port = (*pg)->port();
  ASSERT_TRUE((*pg)->CreateDatabase("kept").ok());
  ASSERT_TRUE((*pg)->Restart().ok()) << (*pg)->LogTail();
  EXPECT_EQ((*pg)->port(), port);
  EXPECT_EQ(QueryOne((*pg)->ConnectionString("kept")), "1");
}

TEST(LocalPostgres, KilledServerRefusesConnectionsUntilRestarted) {
  absl::StatusOr<std::unique_ptr<LocalPostgres>> pg = LocalPostgres::Start();
  ASSERT_TRUE(pg.ok()) << pg.status();
  (*pg)->Kill();
  EXPECT_FALSE((*pg)->running());
  EXPECT_NE(QueryOne((*pg)->ConnectionString()), "1");
  ASSERT_TRUE((*pg)->Restart().ok()) << (*pg)->LogTail();
  EXPECT_EQ(QueryOne((*pg)->ConnectionString()), "1");
}

TEST(LocalPostgres, DestructorRemovesTheDirectory) {
  std::string dir;
  {
    absl::StatusOr<std::unique_ptr<LocalPostgres>> pg = LocalPostgres::Start();
    ASSERT_TRUE(pg.ok()) << pg.status();
    dir = (*pg)->directory();
    EXPECT_TRUE(std::filesystem::exists(dir));
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(LocalPostgres, DatabaseNamesOutsideTheSafeAlphabetAreRefused) {
  absl::StatusOr<LocalPostgres*> pg = LocalPostgres::Shared();
  ASSERT_TRUE(pg.ok()) << pg.status();
  EXPECT_EQ((*pg)->CreateDatabase("x\"; DROP DATABASE postgres; --").status().code(),
            absl::StatusCode::kInvalidArgument);
  absl::StatusOr<std::string> unique = (*pg)->CreateUniqueDatabase("unique");
  ASSERT_TRUE(unique.ok()) << unique.status();
  EXPECT_EQ(QueryOne(*unique), "1");
}

}  // namespace
}  // namespace sprung::pgtest
