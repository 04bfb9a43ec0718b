// Map and table comparison.
#include "vsing/map/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "vsing/export/point_cloud.h"
#include "vsing/io/csv.h"
#include "vsing/io/input_error.h"

namespace vsing::map {

namespace fs = std::filesystem;

namespace {
bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

Table from_cloud(const PointCloud& c, const std::string& source) {
  Table t;
  t.source = source;
  t.columns = {"x", "y", "z"};
  t.columns.insert(t.columns.end(), c.field_names.begin(), c.field_names.end());
  const std::size_t nf = c.field_count();
  t.rows.resize(c.size());
  t.text.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    auto& r = t.rows[i];
    r.reserve(3 + nf);
    for (int k = 0; k < 3; ++k) r.push_back(c.xyz[3 * i + k]);
    for (std::size_t f = 0; f < nf; ++f) r.push_back(c.field(i, f));
    t.text[i].assign(3 + nf, "");
  }
  return t;
}
}  // namespace

Table read_table(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (!fs::exists(file)) throw InputError(file.string(), 0, "", "no such file");
  if (ext == ".pcd") return from_cloud(read_pcd(file), file.string());
  if (ext == ".ply") return from_cloud(read_ply(file), file.string());
  if (ext != ".csv") throw InputError(file.string(), 0, "", "expected a .csv, .pcd or .ply file");
  const CsvTable csv = CsvTable::read(file);
  Table t;
  t.source = file.string();
  t.columns = csv.header();
  t.rows.resize(csv.rows());
  t.text.resize(csv.rows());
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    auto& r = t.rows[i];
    auto& x = t.text[i];
    r.resize(t.columns.size());
    x.resize(t.columns.size());
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
      const std::string& cell = csv.cell(i, k);
      if (!parse_number(cell, r[k])) {
        r[k] = std::numeric_limits<double>::quiet_NaN();
        x[k] = cell.empty() ? std::string(" ") : cell;
      }
    }
  }
  return t;
}

CompareResult compare_tables(const Table& ref, const Table& test, double rtol, double atol,
                             const std::vector<std::string>& columns, std::size_t keep_worst) {
  CompareResult res;
  res.ref = ref.source, res.test = test.source, res.rows = ref.rows.size();
  if (ref.columns != test.columns) {
    std::string a, b;
    for (const auto& c : ref.columns) a += (a.empty() ? "" : ",") + c;
    for (const auto& c : test.columns) b += (b.empty() ? "" : ",") + c;
    res.structural = "the columns differ:\n  " + ref.source + ": " + a + "\n  " + test.source + ": " + b;
    return res;
  }
  if (ref.rows.size() != test.rows.size()) {
    res.structural = "the row counts differ: " + std::to_string(ref.rows.size()) + " in " + ref.source + ", " +
                     std::to_string(test.rows.size()) + " in " + test.source;
    return res;
  }
  std::vector<std::size_t> cols;
  for (std::size_t k = 0; k < ref.columns.size(); ++k)
    if (columns.empty() || std::find(columns.begin(), columns.end(), ref.columns[k]) != columns.end()) cols.push_back(k);
  for (const auto& c : columns)
    if (std::find(ref.columns.begin(), ref.columns.end(), c) == ref.columns.end())
      throw InputError(ref.source, 0, c, "no such column to compare");
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Mismatch> all;
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    for (std::size_t k : cols) {
      ++res.values;
      const double a = ref.rows[i][k], b = test.rows[i][k];
      const std::string &ta = ref.text[i][k], &tb = test.text[i][k];
      double excess = 0;
      if (!ta.empty() || !tb.empty()) {
        excess = ta == tb ? 0 : inf;
      } else if (std::isnan(a) || std::isnan(b)) {
        excess = std::isnan(a) && std::isnan(b) ? 0 : inf;
      } else if (std::isinf(a) || std::isinf(b)) {
        excess = a == b ? 0 : inf;
      } else {
        const double tol = atol + rtol * std::abs(a);
        const double d = std::abs(a - b);
        excess = d == 0 ? 0 : (tol > 0 ? d / tol : inf);
      }
      if (excess > 1) ++res.beyond;
      res.worst_excess = std::max(res.worst_excess, excess);
      if (excess > 0) all.push_back({i, ref.columns[k], a, b, excess});
    }
  }
  const std::size_t keep = std::min(keep_worst, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(keep), all.end(), [](const Mismatch& x, const Mismatch& y) {
    return x.excess > y.excess || (x.excess == y.excess && x.row < y.row);
  });
  all.resize(keep);
  res.worst = std::move(all);
  return res;
}

std::vector<CompareResult> compare_paths(const fs::path& ref, const fs::path& test, double rtol, double atol,
                                         const std::vector<std::string>& columns, std::size_t keep_worst) {
  std::vector<CompareResult> out;
  if (!fs::is_directory(ref)) {
    out.push_back(compare_tables(read_table(ref), read_table(test), rtol, atol, columns, keep_worst));
    return out;
  }
  if (!fs::is_directory(test)) throw InputError(test.string(), 0, "", "expected a directory, like " + ref.string());
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(ref))
    if (e.is_regular_file() && (e.path().extension() == ".pcd" || e.path().extension() == ".csv")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(ref.string(), 0, "", "the directory has no .pcd or .csv file to compare");
  for (const auto& f : files) {
    const fs::path t = test / f.filename();
    if (!fs::exists(t)) {
      CompareResult r;
      r.ref = f.string(), r.test = t.string();
      r.structural = "missing in " + test.string();
      out.push_back(r);
      continue;
    }
    out.push_back(compare_tables(read_table(f), read_table(t), rtol, atol, columns, keep_worst));
  }
  return out;
}

}  // namespace vsing::map
