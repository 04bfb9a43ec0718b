// The streaming PCD / PLY / CSV writers; their bytes are those of point_cloud.cpp's writers (test_cloud_stream).
#include "vsing/export/cloud_stream.h"

#include <cstdio>
#include <sstream>

#include "vsing/core/types.h"
#include "vsing/io/atomic_file.h"

namespace vsing {

namespace {
// A float as write_cloud_csv prints it: 9 significant digits (a float's precision).
void put_csv_float(std::string& line, float v) {
  char buf[32];
  const int k = std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  line.append(buf, static_cast<std::size_t>(k));
}
}  // namespace

CloudStreamWriter::CloudStreamWriter(const std::filesystem::path& base, std::uint64_t points,
                                     std::vector<std::string> fields, CloudFormats formats)
    : points_(points), record_(3 + fields.size()) {
  const auto open = [&](const char* ext) {
    std::filesystem::path p = base;
    p += ext;
    return std::make_unique<AtomicFile>(p, std::ios::out | std::ios::binary);
  };
  if (formats.pcd) pcd_ = open(".pcd"), pcd_->stream() << pcd_header(points, fields);
  if (formats.ply) ply_ = open(".ply"), ply_->stream() << ply_header(points, fields);
  if (formats.csv) {
    csv_ = open(".csv");
    csv_->stream() << "x,y,z";
    for (const auto& f : fields) csv_->stream() << ',' << f;
    csv_->stream() << '\n';
  }
}

CloudStreamWriter::~CloudStreamWriter() = default;

void CloudStreamWriter::write(const float* records, std::uint64_t count) {
  static_assert(sizeof(float) == 4, "PCD FLOAT32 and PLY float are 4 bytes");
  const auto bytes = static_cast<std::streamsize>(count * record_ * sizeof(float));
  const char* raw = reinterpret_cast<const char*>(records);
  // Binary PCD and binary little-endian PLY store the records as they are in memory (x86-64, aarch64: LE).
  if (pcd_) pcd_->stream().write(raw, bytes);
  if (ply_) ply_->stream().write(raw, bytes);
  if (csv_) {
    for (std::uint64_t i = 0; i < count; ++i) {
      line_.clear();
      for (std::size_t k = 0; k < record_; ++k) {
        if (k) line_ += ',';
        put_csv_float(line_, records[i * record_ + k]);
      }
      line_ += '\n';
      csv_->stream().write(line_.data(), static_cast<std::streamsize>(line_.size()));
    }
  }
  written_ += count;
}

std::vector<std::string> CloudStreamWriter::commit() {
  if (written_ != points_)
    throw Error("point cloud stream: " + std::to_string(written_) + " points written, the header announced " +
                std::to_string(points_));
  std::vector<std::string> out;
  if (pcd_) pcd_->commit(), out.emplace_back("pcd");
  if (ply_) ply_->commit(), out.emplace_back("ply");
  if (csv_) csv_->commit(), out.emplace_back("csv");
  return out;
}

std::string pcd_header(std::uint64_t n, const std::vector<std::string>& fields) {
  std::ostringstream o;
  o << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z";
  for (const auto& f : fields) o << ' ' << f;
  o << "\nSIZE 4 4 4";
  for (std::size_t i = 0; i < fields.size(); ++i) o << " 4";
  o << "\nTYPE F F F";
  for (std::size_t i = 0; i < fields.size(); ++i) o << " F";
  o << "\nCOUNT 1 1 1";
  for (std::size_t i = 0; i < fields.size(); ++i) o << " 1";
  o << "\nWIDTH " << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA binary\n";
  return o.str();
}

std::string ply_header(std::uint64_t n, const std::vector<std::string>& fields) {
  std::ostringstream o;
  o << "ply\nformat binary_little_endian 1.0\ncomment written by vsing\nelement vertex " << n << "\n"
    << "property float x\nproperty float y\nproperty float z\n";
  for (const auto& f : fields) o << "property float scalar_" << f << "\n";
  o << "end_header\n";
  return o.str();
}

}  // namespace vsing
