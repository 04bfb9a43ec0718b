// PCD through PCL's PCLPointCloud2 (dynamic field sets) and pcl::io::savePCDFile / loadPCDFile.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <vector>
#include <unistd.h>

#include "vsing/export/point_cloud.h"
#include "vsing/io/atomic_file.h"
#include "vsing/io/input_error.h"
#include "vsing/io/input_file.h"

namespace vsing {

void write_pcd(const std::filesystem::path& file, const PointCloud& cloud, bool binary) {
  check_output_file(file);  // PCL's writer is not an AtomicFile: the same rules, by hand
  pcl::PCLPointCloud2 pc;
  const std::size_t n = cloud.size(), nf = cloud.field_count();
  std::vector<std::string> names = {"x", "y", "z"};
  names.insert(names.end(), cloud.field_names.begin(), cloud.field_names.end());
  for (std::size_t i = 0; i < names.size(); ++i) {
    pcl::PCLPointField f;
    f.name = names[i];
    f.offset = static_cast<std::uint32_t>(4 * i);
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    pc.fields.push_back(f);
  }
  pc.height = 1;
  pc.width = static_cast<std::uint32_t>(n);
  pc.point_step = static_cast<std::uint32_t>(4 * names.size());
  pc.row_step = pc.point_step * pc.width;
  pc.is_dense = false;  // invalid samples carry NaN fields
  pc.data.resize(static_cast<std::size_t>(pc.row_step));
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t* dst = pc.data.data() + i * pc.point_step;
    std::memcpy(dst, &cloud.xyz[3 * i], 12);
    if (nf) std::memcpy(dst + 12, &cloud.fields[nf * i], 4 * nf);
  }
  const std::string tmp = temporary_path_for(file).string();
  pcl::PCDWriter w;
  const int rc = w.write(tmp, pc, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity(), binary);
  std::error_code ec;
  if (rc != 0) {
    std::filesystem::remove(tmp, ec);
    throw Error("PCL could not write '" + file.string() + "'");
  }
  try {
    check_output_file(file);  // something may have appeared there meanwhile
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw Error("cannot rename the temporary of '" + file.string() + "' into place: " + why);
  }
}

namespace {
// The header lines of PCD v0.7 in the order the format prescribes (PCL's writer writes exactly these);
// VERSION, COUNT and VIEWPOINT may be left out.
constexpr const char* kPcdKeys[] = {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
constexpr int kPcdKeyCount = sizeof(kPcdKeys) / sizeof(kPcdKeys[0]);
// The words PCL's header loop acts on: it compares only a word's beginning, and knows COLUMNS as FIELDS.
constexpr const char* kPclHeaderWords[] = {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};

std::string hex_byte(unsigned char ch) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", ch);
  return hex;
}

std::uint32_t le32(const unsigned char* b) {
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

// PCL's ASCII reader reads a cell it cannot parse ("inf", "1e39", "foo", a missing one) as 0 without a word,
// so the rows are checked here: one row per point, one number (or "nan", as PCL writes it) per field.
void check_pcd_ascii_rows(std::istream& in, const std::string& f, int lineno, const std::vector<std::string>& fields,
                          std::uint64_t points) {
  std::uint64_t rows = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineno;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const unsigned char ch = static_cast<unsigned char>(line[i]);
      if ((ch < 0x20 && ch != '\t' && ch != '\r') || ch > 0x7e)
        throw InputError(f, lineno, "", "byte " + hex_byte(ch) + " at column " + std::to_string(i + 1) +
                                            ", expected ASCII numbers separated by spaces");
    }
    std::istringstream ss(line);
    std::vector<std::string> cells;
    for (std::string w; ss >> w;) cells.push_back(w);
    if (line.empty()) continue;  // PCL skips empty lines
    if (++rows > points)
      throw InputError(f, lineno, "POINTS", "more rows than POINTS = " + std::to_string(points) + ", expected one row per point");
    if (cells.size() != fields.size())
      throw InputError(f, lineno, "", std::to_string(cells.size()) + " values, expected " + std::to_string(fields.size()) +
                                          " (one per name of FIELDS)");
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& w = cells[c];
      if (w == "nan") continue;
      // Decimal numbers only: PCL's stream parse knows neither hexadecimal nor "inf".
      const bool decimal = w.find_first_not_of("0123456789+-.eE") == std::string::npos;
      char* e = nullptr;
      const float v = std::strtof(w.c_str(), &e);
      if (!decimal || *e || std::isinf(v))
        throw InputError(f, lineno, fields[c], "expected a number within the float range or nan, found '" + w + "'");
    }
  }
  if (rows < points)
    throw InputError(f, lineno, "POINTS", "the data has " + std::to_string(rows) + " rows, expected POINTS = " + std::to_string(points) +
                                              " (truncated?)");
}

// Checks a PCD file before PCL sees it. PCL 1.13's PCDReader trusts its input: it reads past its buffers on
// a header that lies about the data, allocates whatever POINTS or the compressed sizes say, throws
// std::out_of_range on a DATA line it splits differently, follows a null pointer on binary_compressed data
// whose sizes say 0 bytes, and keeps reading header lines after DATA (so data starting with "DATA ..." or
// "POINTS ..." redefines the cloud). So the header is parsed here as strictly as the format is written: one
// line per key, in the prescribed order, printable ASCII only, FLOAT32 fields of count 1, and sizes that
// agree with each other and with the file.
void check_pcd_header(const std::filesystem::path& file, std::uintmax_t file_size) {
  const std::string f = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(f, 0, "", "cannot read the file");
  std::string line, data;
  std::vector<std::string> fields;
  std::uint64_t width = 0, height = 0, points = 0;
  int last_key = -1;  // index in kPcdKeys of the last key read: keys come once each, in order
  bool have[kPcdKeyCount] = {};
  int lineno = 0;
  std::uintmax_t header_bytes = 0;
  while (std::getline(in, line)) {
    ++lineno;
    header_bytes += line.size() + 1;
    if (lineno > 64 || header_bytes > 65536)
      throw InputError(f, lineno, "", "no DATA line in the first 64 lines, expected a PCD v0.7 header");
    if (line.empty()) continue;  // PCL skips empty lines too
    if (line.back() == '\r') line.pop_back();
    for (std::size_t i = 0; i < line.size(); ++i) {
      const unsigned char ch = static_cast<unsigned char>(line[i]);
      if (ch == 0) throw InputError(f, lineno, "", "NUL byte in the header, expected a PCD v0.7 header");
      // PCL splits header lines at spaces, tabs and CRs only, the checks below at any white space: with
      // printable ASCII alone both see the same words.
      if ((ch < 0x20 && ch != '\t') || ch > 0x7e) {
        throw InputError(f, lineno, "", "byte " + hex_byte(ch) + " at column " + std::to_string(i + 1) +
                                            " of the header, expected printable ASCII (a PCD v0.7 header)");
      }
    }
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    // A line of only blanks ends PCL's header early (it reads the data from the file's start then).
    if (key.empty()) throw InputError(f, lineno, "", "a line of only white space in the header, expected a PCD v0.7 header line");
    if (key[0] == '#') continue;
    std::vector<std::string> words;
    for (std::string w; ss >> w;) words.push_back(w);
    const int k = static_cast<int>(std::find_if(kPcdKeys, kPcdKeys + kPcdKeyCount, [&](const char* s) { return key == s; }) - kPcdKeys);
    if (k == kPcdKeyCount) throw InputError(f, lineno, "", "unknown header line '" + key + "', expected a PCD v0.7 header");
    if (have[k]) throw InputError(f, lineno, key, "a second " + key + " line, expected each header line once");
    if (k < last_key)
      throw InputError(f, lineno, key, key + " after " + kPcdKeys[last_key] +
                                           ", expected the PCD v0.7 order VERSION FIELDS SIZE TYPE COUNT WIDTH HEIGHT VIEWPOINT POINTS DATA");
    // SIZE, TYPE and COUNT describe the fields, WIDTH to DATA need them (PCL sizes its buffer on POINTS).
    if (k >= 2 && !have[1]) throw InputError(f, lineno, key, "expected FIELDS before " + key);
    if (k >= 5 && (!have[2] || !have[3])) throw InputError(f, lineno, key, "expected SIZE and TYPE before " + key);
    have[k] = true;
    last_key = k;
    auto count = [&](const char* field) -> std::uint64_t {
      if (words.size() != 1) throw InputError(f, lineno, field, "expected one non-negative integer");
      const char* b = words[0].c_str();
      char* e = nullptr;
      errno = 0;
      const unsigned long long v = std::strtoull(b, &e, 10);
      if (*e || words[0][0] == '-' || errno == ERANGE || v > (1ull << 40))
        throw InputError(f, lineno, field, "expected an integer in [0, 2^40], found '" + words[0] + "'");
      return v;
    };
    if (key == "VERSION") continue;
    if (key == "FIELDS") {
      fields = words;
      if (fields.empty() || fields.size() > 4096) throw InputError(f, lineno, "FIELDS", "expected 1 to 4096 field names");
      for (std::size_t i = 0; i < fields.size(); ++i)
        if (std::find(fields.begin(), fields.begin() + static_cast<std::ptrdiff_t>(i), fields[i]) != fields.begin() + static_cast<std::ptrdiff_t>(i))
          throw InputError(f, lineno, "FIELDS", "'" + fields[i] + "' appears twice, expected each field name once");
      for (const char* xyz : {"x", "y", "z"})
        if (std::find(fields.begin(), fields.end(), xyz) == fields.end())
          throw InputError(f, lineno, "FIELDS", std::string("no field '") + xyz + "', expected fields x, y and z");
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      if (words.size() != fields.size())
        throw InputError(f, lineno, key, "expected " + std::to_string(fields.size()) + " entries (one per field), found " + std::to_string(words.size()));
      for (const auto& w : words) {
        const char* want = key == "SIZE" ? "4" : key == "TYPE" ? "F" : "1";
        if (w != want) throw InputError(f, lineno, key, std::string("expected ") + want + " for every field (FLOAT32 values of count 1), found '" + w + "'");
      }
    } else if (key == "WIDTH") {
      width = count("WIDTH");
    } else if (key == "HEIGHT") {
      height = count("HEIGHT");
    } else if (key == "VIEWPOINT") {
      if (words.size() != 7) throw InputError(f, lineno, "VIEWPOINT", "expected 7 numbers (tx ty tz qw qx qy qz), found " + std::to_string(words.size()));
      for (const auto& w : words) {
        char* e = nullptr;
        errno = 0;
        const float v = std::strtof(w.c_str(), &e);
        if (*e || errno == ERANGE || !std::isfinite(v))
          throw InputError(f, lineno, "VIEWPOINT", "expected finite numbers (tx ty tz qw qx qy qz), found '" + w + "'");
      }
    } else if (key == "POINTS") {
      points = count("POINTS");
    } else {  // DATA
      if (words.size() != 1 || (words[0] != "ascii" && words[0] != "binary" && words[0] != "binary_compressed"))
        throw InputError(f, lineno, "DATA", "expected ascii, binary or binary_compressed");
      data = words[0];
      break;
    }
  }
  if (data.empty()) throw InputError(f, lineno, "", "no DATA line, expected a PCD v0.7 header");
  if (!have[1] || !have[2] || !have[3]) throw InputError(f, lineno, "FIELDS", "expected FIELDS, SIZE and TYPE before DATA");
  if (!have[5] || !have[6] || !have[8]) throw InputError(f, lineno, "", "expected WIDTH, HEIGHT and POINTS before DATA");
  const int data_line = lineno;
  const std::uint64_t point_step = 4 * fields.size();
  std::uint64_t wh = 0;
  if (__builtin_mul_overflow(width, height, &wh) || wh != points)
    throw InputError(f, data_line, "POINTS", "WIDTH × HEIGHT = " + std::to_string(width) + " × " + std::to_string(height) +
                                              " differs from POINTS = " + std::to_string(points));
  // PCL counts points in an int and sizes its buffer in 32 bits.
  if (points > 0x7fffffffu || points * point_step > 0xffffffffu)
    throw InputError(f, data_line, "POINTS", std::to_string(points) + " points of " + std::to_string(point_step) +
                                                 " bytes, expected at most 4 GiB of point data (PCL's limit): split the cloud");
  // The data starts after the DATA line's newline; a file ending on the DATA line has none.
  const std::uintmax_t data_offset = in.eof() ? file_size : std::min(file_size, header_bytes);
  const std::uintmax_t body = file_size - data_offset;
  if (data == "binary" && points * point_step > body)
    throw InputError(f, data_line, "POINTS", std::to_string(points) + " points of " + std::to_string(point_step) +
                                              " bytes need " + std::to_string(points * point_step) + " bytes of data, the file has " +
                                              std::to_string(body) + " after its header (truncated?)");
  // An ASCII point takes at least 2 bytes per value ("0 ").
  if (data == "ascii" && points * fields.size() * 2 > body + 1)
    throw InputError(f, data_line, "POINTS", std::to_string(points) + " points cannot fit in the " + std::to_string(body) +
                                              " bytes after the header (truncated?)");
  in.clear();
  if (data == "binary_compressed") {
    // The data is: compressed size, uncompressed size (both 32-bit little-endian), then the LZF stream.
    unsigned char sizes[8];
    in.seekg(static_cast<std::streamoff>(data_offset));
    if (body < 8 || !in.read(reinterpret_cast<char*>(sizes), 8))
      throw InputError(f, data_line, "DATA", "binary_compressed data without its sizes (truncated?)");
    const std::uint64_t packed = le32(sizes), unpacked = le32(sizes + 4);
    if (unpacked != points * point_step)
      throw InputError(f, data_line, "DATA", "the compressed data unpacks to " + std::to_string(unpacked) + " bytes, expected " +
                                                 std::to_string(points) + " points × " + std::to_string(point_step) + " bytes = " +
                                                 std::to_string(points * point_step));
    if (packed > body - 8)
      throw InputError(f, data_line, "DATA", "the compressed data has " + std::to_string(packed) + " bytes, the file has " +
                                                 std::to_string(body - 8) + " after the sizes (truncated?)");
    // One LZF instruction expands to at most 264 bytes from 3 (a back-reference of the longest length):
    // larger claims are a lie, and PCL would allocate them before finding out.
    if (unpacked > 88 * packed)
      throw InputError(f, data_line, "DATA", std::to_string(packed) + " compressed bytes cannot unpack to " + std::to_string(unpacked) +
                                                 ", expected at most 88 times the compressed size");
  }
  // PCL keeps reading header lines after DATA: past empty lines and comments, a line whose first word starts
  // with a header key would redefine the cloud after the checks above. Find the line PCL stops at.
  in.seekg(static_cast<std::streamoff>(data_offset));
  int n = data_line;
  for (std::string next; std::getline(in, next);) {
    ++n;
    if (next.empty()) continue;
    std::istringstream ss(next);
    ss.imbue(std::locale::classic());
    std::string first;
    ss >> first;
    if (first.empty()) break;
    if (first[0] == '#') continue;
    for (const char* k : kPclHeaderWords)
      if (first.compare(0, std::strlen(k), k) == 0)
        throw InputError(f, n, k, "a header line after DATA (PCL would read it as one), expected the data to start on the line after DATA");
    break;
  }
  if (data == "ascii") {
    in.clear();
    in.seekg(static_cast<std::streamoff>(data_offset));
    check_pcd_ascii_rows(in, f, data_line, fields, points);
  }
}
}  // namespace

PointCloud read_pcd(const std::filesystem::path& file) {
  const std::uintmax_t size = check_regular_input(file);
  check_pcd_header(file, size);
  pcl::PCLPointCloud2 pc;
  pcl::PCDReader r;
  int rc = -1;
  try {
    rc = r.read(file.string(), pc);
  } catch (const std::exception& e) {
    // PCL throws what its parser trips on (std::out_of_range, bad_alloc): the file is what is wrong.
    throw InputError(file.string(), 0, "", std::string("PCL could not read the PCD file (") + e.what() + ")");
  }
  if (rc != 0) throw InputError(file.string(), 0, "", "PCL could not read the PCD file");
  const std::size_t n = static_cast<std::size_t>(pc.width) * pc.height;
  if (pc.data.size() < n * pc.point_step)
    throw InputError(file.string(), 0, "", "PCL read " + std::to_string(pc.data.size()) + " bytes of data, expected " +
                                               std::to_string(n * pc.point_step));
  for (const auto& fl : pc.fields)
    if (static_cast<std::size_t>(fl.offset) + 4 > pc.point_step)
      throw InputError(file.string(), 0, fl.name, "field offset beyond the point's size");
  PointCloud c;
  int ix = -1, iy = -1, iz = -1;
  std::vector<int> fidx;
  for (std::size_t i = 0; i < pc.fields.size(); ++i) {
    const auto& f = pc.fields[i];
    if (f.datatype != pcl::PCLPointField::FLOAT32 || f.count != 1)
      throw InputError(file.string(), 0, f.name, "expected FLOAT32 fields of count 1");
    if (f.name == "x") ix = static_cast<int>(i);
    else if (f.name == "y") iy = static_cast<int>(i);
    else if (f.name == "z") iz = static_cast<int>(i);
    else {
      c.field_names.push_back(f.name);
      fidx.push_back(static_cast<int>(i));
    }
  }
  if (ix < 0 || iy < 0 || iz < 0) throw InputError(file.string(), 0, "", "expected fields x, y, z");
  auto get = [&](std::size_t p, int fi) {
    float v;
    std::memcpy(&v, pc.data.data() + p * pc.point_step + pc.fields[fi].offset, 4);
    return v;
  };
  for (std::size_t p = 0; p < n; ++p) {
    c.xyz.push_back(get(p, ix));
    c.xyz.push_back(get(p, iy));
    c.xyz.push_back(get(p, iz));
    for (int fi : fidx) c.fields.push_back(get(p, fi));
  }
  return c;
}

}  // namespace vsing
