// PCD through PCL's PCLPointCloud2 (dynamic field sets) and pcl::io::savePCDFile / loadPCDFile.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "vsing/export/point_cloud.h"
#include "vsing/io/input_error.h"
#include "vsing/io/input_file.h"

namespace vsing {

void write_pcd(const std::filesystem::path& file, const PointCloud& cloud, bool binary) {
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
  const std::string tmp = file.string() + ".tmp-" + std::to_string(::getpid());
  pcl::PCDWriter w;
  const int rc = w.write(tmp, pc, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity(), binary);
  if (rc != 0) {
    std::filesystem::remove(tmp);
    throw Error("PCL could not write '" + file.string() + "'");
  }
  std::filesystem::rename(tmp, file);
}

namespace {
// Checks a PCD header before PCL sees the file: PCL trusts WIDTH/POINTS and the field lists, and reads
// past its buffers (or allocates without bound) on a header that lies about the data.
void check_pcd_header(const std::filesystem::path& file, std::uintmax_t file_size) {
  const std::string f = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(f, 0, "", "cannot read the file");
  std::string line, data;
  std::size_t nfields = 0;
  std::uint64_t width = 0, height = 0, points = 0, point_step = 0;
  bool have_width = false, have_height = false, have_points = false;
  int lineno = 0;
  std::uintmax_t header_bytes = 0;
  while (std::getline(in, line)) {
    ++lineno;
    header_bytes += line.size() + 1;
    if (lineno > 64 || header_bytes > 65536)
      throw InputError(f, lineno, "", "no DATA line in the first 64 lines, expected a PCD v0.7 header");
    if (line.find('\0') != std::string::npos) throw InputError(f, lineno, "", "NUL byte in the header, expected a PCD v0.7 header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    std::vector<std::string> words;
    for (std::string w; ss >> w;) words.push_back(w);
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
      nfields = words.size();
      if (nfields == 0 || nfields > 4096) throw InputError(f, lineno, "FIELDS", "expected 1 to 4096 field names");
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      if (words.size() != nfields)
        throw InputError(f, lineno, key, "expected " + std::to_string(nfields) + " entries (one per field), found " + std::to_string(words.size()));
      for (const auto& w : words) {
        const char* want = key == "SIZE" ? "4" : key == "TYPE" ? "F" : "1";
        if (w != want) throw InputError(f, lineno, key, std::string("expected ") + want + " for every field (FLOAT32 values of count 1), found '" + w + "'");
      }
      point_step = 4 * nfields;
    } else if (key == "WIDTH") {
      width = count("WIDTH"), have_width = true;
    } else if (key == "HEIGHT") {
      height = count("HEIGHT"), have_height = true;
    } else if (key == "VIEWPOINT") {
      continue;
    } else if (key == "POINTS") {
      points = count("POINTS"), have_points = true;
    } else if (key == "DATA") {
      if (words.size() != 1 || (words[0] != "ascii" && words[0] != "binary" && words[0] != "binary_compressed"))
        throw InputError(f, lineno, "DATA", "expected ascii, binary or binary_compressed");
      data = words[0];
      break;
    } else {
      throw InputError(f, lineno, "", "unknown header line '" + key + "', expected a PCD v0.7 header");
    }
  }
  if (data.empty()) throw InputError(f, lineno, "", "no DATA line, expected a PCD v0.7 header");
  if (!nfields || !point_step) throw InputError(f, lineno, "FIELDS", "expected FIELDS, SIZE, TYPE and COUNT before DATA");
  if (!have_width || !have_height || !have_points) throw InputError(f, lineno, "", "expected WIDTH, HEIGHT and POINTS before DATA");
  std::uint64_t wh = 0;
  if (__builtin_mul_overflow(width, height, &wh) || wh != points)
    throw InputError(f, lineno, "POINTS", "WIDTH × HEIGHT = " + std::to_string(width) + " × " + std::to_string(height) +
                                              " differs from POINTS = " + std::to_string(points));
  const std::uintmax_t body = file_size - std::min(file_size, header_bytes);
  if (data == "binary" && points * point_step > body)
    throw InputError(f, lineno, "POINTS", std::to_string(points) + " points of " + std::to_string(point_step) +
                                              " bytes need " + std::to_string(points * point_step) + " bytes of data, the file has " +
                                              std::to_string(body) + " after its header (truncated?)");
  // An ASCII point takes at least 2 bytes per value ("0 "); compressed data at least its 8-byte sizes.
  if (data == "ascii" && points * nfields * 2 > body + 1)
    throw InputError(f, lineno, "POINTS", std::to_string(points) + " points cannot fit in the " + std::to_string(body) +
                                              " bytes after the header (truncated?)");
  if (data == "binary_compressed" && body < 8)
    throw InputError(f, lineno, "DATA", "binary_compressed data without its sizes (truncated?)");
}
}  // namespace

PointCloud read_pcd(const std::filesystem::path& file) {
  const std::uintmax_t size = check_regular_input(file);
  check_pcd_header(file, size);
  pcl::PCLPointCloud2 pc;
  pcl::PCDReader r;
  if (r.read(file.string(), pc) != 0) throw InputError(file.string(), 0, "", "PCL could not read the PCD file");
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
