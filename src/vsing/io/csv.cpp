// Strict CSV reading and number formatting.
#include "vsing/io/csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
#include <unordered_set>

#include "vsing/io/input_file.h"

namespace vsing {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// The header as a message quotes it: the names up to ~200 bytes, then "… (N columns)" (a 200 000-column
// header made a 1.5 MB error line).
std::string join(const std::vector<std::string>& v) {
  constexpr std::size_t kMax = 200;
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (s.size() + 1 + v[i].size() > kMax) return s + (i ? "," : "") + "\u2026 (" + std::to_string(v.size()) + " columns)";
    s += (i ? "," : "") + v[i];
  }
  return s;
}
}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

CsvTable CsvTable::read(const std::filesystem::path& path) { return parse(read_input_file(path), path.string()); }

CsvTable CsvTable::parse(const std::string& text, const std::string& source_name) {
  CsvTable t;
  t.source_ = source_name;
  // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first column's name.
  const std::size_t start = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  const std::size_t nul = text.find('\0', start);
  if (nul != std::string::npos) {
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n'));
    throw InputError(source_name, line, "", "NUL byte at offset " + std::to_string(nul) + ", expected a text (CSV) file");
  }
  std::istringstream in(text.substr(start));
  std::string line;
  int lineno = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string tl = trim(line);
    if (tl.empty() || tl[0] == '#') continue;
    auto cells = split_csv_line(tl);
    if (!have_header) {
      t.header_ = cells;
      have_header = true;
      std::unordered_set<std::string_view> seen;  // linear in the header's size (a pairwise check took 25 s at 2e5 columns)
      seen.reserve(cells.size());
      for (const auto& c : t.header_) {
        if (c.empty()) throw InputError(source_name, lineno, "", "empty column name in the header");
        if (!seen.insert(c).second)
          throw InputError(source_name, lineno, c, "the column appears twice in the header, expected each name once");
      }
      continue;
    }
    if (cells.size() != t.header_.size())
      throw InputError(source_name, lineno, "",
                       "expected " + std::to_string(t.header_.size()) + " cells (header: " + join(t.header_) +
                           "), found " + std::to_string(cells.size()));
    t.cells_.push_back(std::move(cells));
    t.lines_.push_back(lineno);
  }
  if (!have_header) throw InputError(source_name, 0, "", "the file is empty: expected a header row");
  return t;
}

int CsvTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvTable::require(const std::string& name) const {
  const int i = find(name);
  if (i < 0) throw InputError(source_, 1, name, "missing column (the header has: " + join(header_) + ")");
  return i;
}

double CsvTable::number(std::size_t row, int col) const {
  const std::string& s = cells_[row][col];
  const char* b = s.c_str();
  char* e = nullptr;
  const double v = std::strtod(b, &e);
  if (s.empty() || e != b + s.size())
    throw InputError(source_, lines_[row], header_[col], "expected a number, found '" + s + "'");
  if (!std::isfinite(v))
    throw InputError(source_, lines_[row], header_[col], "expected a finite number, found '" + s + "'");
  return v;
}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace vsing
