#include "coordinator/analysis/csv_table.h"

#include "gtest/gtest.h"

namespace sprung::analysis {
namespace {

TEST(CsvTable, SkipsCommentsAndBlankLinesAndTrimsCells) {
  const CsvTable table =
      ParseCsv("# provenance\n\n, a , \"b\"\r\nx, 1.5 ,2\n# more\ny,3,4\n", "m.csv").value();
  EXPECT_EQ(table.header, (std::vector<std::string>{"", "a", "b"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0][0], "x");
  EXPECT_EQ(table.lines, (std::vector<int>{4, 6}));
  EXPECT_EQ(table.Number(0, 1).value(), 1.5);
  EXPECT_EQ(table.Column("b").value(), 2);
}

TEST(CsvTable, NamesTheLineAndColumnOfABadNumber) {
  const CsvTable table = ParseCsv("n,a\nx,1\ny,one\n", "m.csv").value();
  absl::StatusOr<double> value = table.Number(1, 1);
  ASSERT_EQ(value.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(value.status().message(), "m.csv:3: column a: 'one' is not a finite number");
  EXPECT_EQ(table.Column("z").status().code(), absl::StatusCode::kNotFound);
}

TEST(CsvTable, RefusesRaggedRowsAndRepeatedHeadings) {
  EXPECT_FALSE(ParseCsv("n,a\nx,1,2\n", "m.csv").ok());
  EXPECT_FALSE(ParseCsv("n,a,a\n", "m.csv").ok());
  EXPECT_FALSE(ParseCsv("n,,a\n", "m.csv").ok());
  EXPECT_FALSE(ParseCsv("# only a comment\n", "m.csv").ok());
}

}  // namespace
}  // namespace sprung::analysis
