// A small reader for the CSV files the offline analyses take (a decision matrix, measured
// DOE runs): a header row, then rows of cells. Lines starting with '#' and blank lines are
// skipped, cells are trimmed, and a cell wholly inside double quotes loses them (no embedded
// commas or quotes: these are tables of numbers and names). Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_ANALYSIS_CSV_TABLE_H_
#define SPRUNG_COORDINATOR_ANALYSIS_CSV_TABLE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace sprung::analysis {

struct CsvTable {
  std::string source;  // names the input in messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as wide as the header
  std::vector<int> lines;                      // the 1-based line of each row, for messages

  // The index of the column named `name`; NOT_FOUND naming it and the source otherwise.
  absl::StatusOr<int> Column(const std::string& name) const;

  // The cell as a finite number; INVALID_ARGUMENT "<source>:<line>: column <name>: ...".
  absl::StatusOr<double> Number(int row, int column) const;
};

// INVALID_ARGUMENT "<source>:<line>: ..." when there is no header, a header cell other than
// the first (the column of row names may be unnamed) is empty, a header cell is repeated, or
// a row's width differs from the header's.
absl::StatusOr<CsvTable> ParseCsv(const std::string& text, const std::string& source);

}  // namespace sprung::analysis

#endif  // SPRUNG_COORDINATOR_ANALYSIS_CSV_TABLE_H_
