// Field-by-field comparison of two maps (PCD, PLY, CSV, or directories of them) or two `vsing eval` CSVs:
// what users put in regression tests, and what the golden tests use.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vsing::map {

/// A table of named columns: numbers (NaN allowed) and, for CSV cells that are not numbers, their text.
struct Table {
  std::string source;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<std::string>> text;  ///< per row: the non-numeric cells (empty string when numeric)
};

/// Reads a .csv, .pcd or .ply by extension. Throws InputError for an unreadable or malformed file.
Table read_table(const std::filesystem::path& file);

struct Mismatch {
  std::size_t row = 0;
  std::string column;
  double ref = 0, test = 0;
  double excess = 0;  ///< |ref − test| / (atol + rtol |ref|); > 1 beyond tolerance; +inf for NaN vs number or text
};

struct CompareResult {
  std::string ref, test;
  std::size_t rows = 0, values = 0, beyond = 0;
  double worst_excess = 0;
  std::vector<Mismatch> worst;  ///< the worst samples, most excessive first
  std::string structural;       ///< non-empty when the tables cannot be compared (columns, row counts)
  bool ok() const { return structural.empty() && beyond == 0; }
};

/// Compares column by column (the same columns in the same order, the same row count): a value passes when
/// |ref − test| <= atol + rtol |ref|, NaN equals NaN, ±inf must match exactly. `columns` restricts the
/// comparison (empty: all). Keeps the `keep_worst` worst mismatches.
CompareResult compare_tables(const Table& ref, const Table& test, double rtol, double atol,
                             const std::vector<std::string>& columns = {}, std::size_t keep_worst = 10);

/// Compares two files, or two directories (every .pcd and .csv of `ref` against the same name in `test`).
std::vector<CompareResult> compare_paths(const std::filesystem::path& ref, const std::filesystem::path& test, double rtol,
                                         double atol, const std::vector<std::string>& columns = {},
                                         std::size_t keep_worst = 10);

}  // namespace vsing::map
