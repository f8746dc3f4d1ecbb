#include "coordinator/analysis/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "common/text/suggest.h"

namespace sprung::analysis {
namespace {

std::vector<std::string> SplitCells(absl::string_view line) {
  std::vector<std::string> cells;
  for (absl::string_view cell : absl::StrSplit(line, ',')) {
    cell = absl::StripAsciiWhitespace(cell);
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') {
      cell = cell.substr(1, cell.size() - 2);
    }
    cells.emplace_back(std::string(cell));
  }
  return cells;
}

}  // namespace

absl::StatusOr<int> CsvTable::Column(const std::string& name) const {
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == name) return static_cast<int>(c);
  }
  return absl::NotFoundError(absl::StrCat(source, ": no column named '", name, "' ",
                                          text::KnownNamesHint(name, header)));
}

absl::StatusOr<double> CsvTable::Number(int row, int column) const {
  const std::string& cell = rows[row][column];
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE ||
      !std::isfinite(value)) {
    return absl::InvalidArgumentError(absl::StrCat(source, ":", lines[row], ": column ",
                                                   header[column], ": '", cell,
                                                   "' is not a finite number"));
  }
  return value;
}

absl::StatusOr<CsvTable> ParseCsv(const std::string& text, const std::string& source) {
  CsvTable table;
  table.source = source;
  int line_number = 0;
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF files
    const absl::string_view stripped = absl::StripAsciiWhitespace(line);
    if (stripped.empty() || stripped.front() == '#') continue;
    std::vector<std::string> cells = SplitCells(stripped);
    if (table.header.empty()) {
      std::set<std::string> seen;
      // The first heading may be blank: it is often the unnamed column of row names.
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if ((cells[c].empty() && c > 0) || !seen.insert(cells[c]).second) {
          return absl::InvalidArgumentError(
              absl::StrCat(source, ":", line_number,
                           ": header cells after the first must be non-empty, and all distinct"));
        }
      }
      table.header = std::move(cells);
      continue;
    }
    if (cells.size() != table.header.size()) {
      return absl::InvalidArgumentError(absl::StrCat(source, ":", line_number, ": ", cells.size(),
                                                     " cells, the header has ",
                                                     table.header.size()));
    }
    table.rows.push_back(std::move(cells));
    table.lines.push_back(line_number);
  }
  if (table.header.empty()) return absl::InvalidArgumentError(absl::StrCat(source, ": no header"));
  return table;
}

}  // namespace sprung::analysis
