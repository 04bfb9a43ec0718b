// A small strict CSV reader (header row, numeric cells, errors with file/line/column) and number formatting.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vsing/io/input_error.h"

namespace vsing {

/// A CSV table: the header and the raw cells, with the 1-based file line of each row.
/// Blank lines and lines starting with '#' are skipped; cells are trimmed.
class CsvTable {
 public:
  /// Throws InputError for a missing or unreadable file, an empty file, or a row whose cell count differs
  /// from the header's.
  static CsvTable read(const std::filesystem::path& path);
  static CsvTable parse(const std::string& text, const std::string& source_name);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return cells_.size(); }
  int line_of(std::size_t row) const { return lines_[row]; }
  const std::string& cell(std::size_t row, std::size_t col) const { return cells_[row][col]; }

  /// Index of `name` in the header, or -1.
  int find(const std::string& name) const;
  /// Index of `name`; throws InputError ("missing column 'name', header has ...") when absent.
  int require(const std::string& name) const;
  /// The cell parsed as a finite double; throws InputError naming file, line and column otherwise.
  double number(std::size_t row, int col) const;

 private:
  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<int> lines_;
};

/// Shortest round-trip form is not needed: 17 significant digits ("%.17g"), "nan", "inf", "-inf".
std::string format_double(double v);

/// Splits one CSV line on commas (no quoting: vsing's files never need it) and trims each cell.
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace vsing
