// PLY and CSV writers and the PLY reader (PCD, through PCL, is in pcd.cpp).
#include "vsing/export/point_cloud.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "vsing/io/atomic_file.h"
#include "vsing/io/input_error.h"
#include "vsing/io/input_file.h"

namespace vsing {

namespace {
// One point as text: x, y, z and its fields with 9 significant digits (a float's precision).
void write_text_row(std::ostream& o, const PointCloud& cloud, std::size_t i, char sep) {
  const std::size_t nf = cloud.field_count();
  char buf[32];
  for (std::size_t k = 0; k < 3 + nf; ++k) {
    const float v = k < 3 ? cloud.xyz[3 * i + k] : cloud.fields[nf * i + (k - 3)];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    if (k) o << sep;
    o << buf;
  }
  o << '\n';
}
}  // namespace

void PointCloud::add(const Vec3& p, const double* values) {
  xyz.push_back(static_cast<float>(p.x()));
  xyz.push_back(static_cast<float>(p.y()));
  xyz.push_back(static_cast<float>(p.z()));
  for (std::size_t i = 0; i < field_names.size(); ++i) fields.push_back(static_cast<float>(values[i]));
}

int PointCloud::field_index(const std::string& name) const {
  for (std::size_t i = 0; i < field_names.size(); ++i)
    if (field_names[i] == name) return static_cast<int>(i);
  return -1;
}

void write_ply(const std::filesystem::path& file, const PointCloud& cloud, bool binary) {
  AtomicFile f(file, std::ios::binary);
  auto& o = f.stream();
  const std::size_t n = cloud.size(), nf = cloud.field_count();
  o << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
    << "comment written by vsing\nelement vertex " << n << "\n"
    << "property float x\nproperty float y\nproperty float z\n";
  for (const auto& name : cloud.field_names) o << "property float scalar_" << name << "\n";
  o << "end_header\n";
  if (binary) {
    static_assert(sizeof(float) == 4, "PLY float is 4 bytes");
    std::vector<float> row(3 + nf);
    for (std::size_t i = 0; i < n; ++i) {
      std::memcpy(row.data(), &cloud.xyz[3 * i], 3 * sizeof(float));
      if (nf) std::memcpy(row.data() + 3, &cloud.fields[nf * i], nf * sizeof(float));
      o.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(float)));
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) write_text_row(o, cloud, i, ' ');
  }
  f.commit();
}

PointCloud read_ply(const std::filesystem::path& file) {
  const std::uintmax_t file_size = check_regular_input(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot read the file");
  std::string line;
  bool binary = false, ended = false;
  std::size_t n = 0;
  std::uintmax_t header_bytes = 0;
  std::vector<std::string> props;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    header_bytes += line.size() + 1;
    if (lineno > 4096) throw InputError(file.string(), lineno, "", "no end_header in the first 4096 lines");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ss(line);
    std::string w;
    ss >> w;
    if (lineno == 1 && w != "ply") throw InputError(file.string(), 1, "", "not a PLY file");
    if (w == "format") {
      std::string fmt;
      ss >> fmt;
      binary = fmt == "binary_little_endian";
      if (!binary && fmt != "ascii") throw InputError(file.string(), lineno, "format", "unsupported PLY format " + fmt);
    } else if (w == "element") {
      std::string what;
      std::string count;
      ss >> what >> count;
      if (what != "vertex") throw InputError(file.string(), lineno, "element", "expected only a vertex element");
      char* e = nullptr;
      errno = 0;
      const unsigned long long v = std::strtoull(count.c_str(), &e, 10);
      if (count.empty() || *e || count[0] == '-' || errno == ERANGE || v > (1ull << 40))
        throw InputError(file.string(), lineno, "element vertex", "expected a vertex count in [0, 2^40], found '" + count + "'");
      n = static_cast<std::size_t>(v);
    } else if (w == "property") {
      std::string type, name;
      ss >> type >> name;
      if (type != "float") throw InputError(file.string(), lineno, name, "expected float properties");
      props.push_back(name);
    } else if (w == "end_header") {
      ended = true;
      break;
    }
  }
  if (!ended) throw InputError(file.string(), lineno, "", "no end_header line, expected a PLY header");
  if (props.size() > 4096) throw InputError(file.string(), 0, "property", "more than 4096 properties");
  if (props.size() < 3 || props[0] != "x" || props[1] != "y" || props[2] != "z")
    throw InputError(file.string(), 0, "", "expected float x, y, z as the first vertex properties");
  // The vertex count against the bytes that follow the header: a lying header must not make us allocate
  // or loop for data that is not there.
  const std::uintmax_t body = file_size - std::min(file_size, header_bytes);
  const std::uintmax_t need = static_cast<std::uintmax_t>(n) * props.size() * (binary ? 4 : 2);
  if (need > body + (binary ? 0 : 1))
    throw InputError(file.string(), 0, "element vertex",
                     std::to_string(n) + " vertices of " + std::to_string(props.size()) + " properties need " +
                         (binary ? "" : "at least ") + std::to_string(need) + " bytes, the file has " + std::to_string(body) +
                         " after its header (truncated?)");
  PointCloud c;
  c.field_names.reserve(props.size());
  for (std::size_t i = 3; i < props.size(); ++i)
    c.field_names.push_back(props[i].rfind("scalar_", 0) == 0 ? props[i].substr(7) : props[i]);
  std::vector<float> row(props.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (binary) {
      in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(float)));
    } else {
      for (auto& v : row) {  // operator>> rejects "nan": parse tokens with strtof
        std::string tok;
        in >> tok;
        char* e = nullptr;
        v = std::strtof(tok.c_str(), &e);
        if (tok.empty() || *e) in.setstate(std::ios::failbit);
      }
    }
    if (!in) throw InputError(file.string(), 0, "", "truncated: expected " + std::to_string(n) + " vertices");
    c.xyz.insert(c.xyz.end(), row.begin(), row.begin() + 3);
    c.fields.insert(c.fields.end(), row.begin() + 3, row.end());
  }
  return c;
}

void write_cloud_csv(const std::filesystem::path& file, const PointCloud& cloud) {
  AtomicFile f(file);
  auto& o = f.stream();
  o << "x,y,z";
  for (const auto& name : cloud.field_names) o << ',' << name;
  o << '\n';
  for (std::size_t i = 0; i < cloud.size(); ++i) write_text_row(o, cloud, i, ',');
  f.commit();
}

}  // namespace vsing
