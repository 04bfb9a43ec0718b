// Streaming point-cloud writers: the binary PCD v0.7, binary PLY and CSV files of point_cloud.h's write_pcd,
// write_ply and write_cloud_csv (the same bytes, bar the zero padding PCL's binary writer leaves after the
// points), fed records of x y z + fields (float32, point-major) a block at a time, so that a cloud larger than
// memory (a sweep's map, assembled chunk by chunk) is written without ever holding it. Each file is atomic:
// nothing appears at its name before commit().
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace vsing {

class AtomicFile;

/// Which of the three files a CloudStreamWriter writes.
struct CloudFormats {
  bool pcd = true, ply = true, csv = true;
};

class CloudStreamWriter {
 public:
  /// Opens <base>.pcd, <base>.ply and <base>.csv (those `formats` selects) for `points` points with fields
  /// x, y, z and `fields`, and writes their headers. Throws vsing::Error as AtomicFile does.
  CloudStreamWriter(const std::filesystem::path& base, std::uint64_t points, std::vector<std::string> fields,
                    CloudFormats formats);
  ~CloudStreamWriter();
  CloudStreamWriter(const CloudStreamWriter&) = delete;
  CloudStreamWriter& operator=(const CloudStreamWriter&) = delete;
  /// Appends `count` records of 3 + fields.size() floats each (x, y, z, then the fields in order).
  void write(const float* records, std::uint64_t count);
  /// Commits the files and returns the extensions written ("pcd", "ply", "csv", in that order). Throws
  /// vsing::Error, committing none, unless exactly `points` records were written (the headers promise them).
  std::vector<std::string> commit();

 private:
  std::uint64_t points_, written_ = 0;
  std::size_t record_;  ///< floats per record
  std::unique_ptr<AtomicFile> pcd_, ply_, csv_;
  std::string line_;
};

/// The header of a binary PCD v0.7 for n points with FLOAT32 fields x y z + `fields` (the one PCL's
/// PCDWriter writes).
std::string pcd_header(std::uint64_t n, const std::vector<std::string>& fields);
/// The header of a binary little-endian PLY for n vertices, `property float scalar_<name>` per field (the
/// one write_ply writes).
std::string ply_header(std::uint64_t n, const std::vector<std::string>& fields);

}  // namespace vsing
