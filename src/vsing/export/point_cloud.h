// A point cloud with named float fields (the metrics at each sample), and its writers: binary PCD v0.7
// through PCL, PLY with `property float scalar_<name>` (CloudCompare), CSV (ParaView, pandas). All atomic.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vsing/core/types.h"

namespace vsing {

struct PointCloud {
  std::vector<float> xyz;                 ///< 3 per point
  std::vector<std::string> field_names;   ///< e.g. "sigma_min", "trace_F"
  std::vector<float> fields;              ///< field_names.size() per point, point-major

  std::size_t size() const { return xyz.size() / 3; }
  std::size_t field_count() const { return field_names.size(); }
  void reserve(std::size_t n) {
    xyz.reserve(3 * n);
    fields.reserve(field_names.size() * n);
  }
  /// Appends a point; `values` must hold field_count() numbers.
  void add(const Vec3& p, const double* values);
  /// Index of a field, or -1.
  int field_index(const std::string& name) const;
  float field(std::size_t point, std::size_t f) const { return fields[point * field_names.size() + f]; }
};

/// Binary (default) or ASCII PCD v0.7 with fields x y z and one FLOAT32 per field, written by PCL.
void write_pcd(const std::filesystem::path& file, const PointCloud& cloud, bool binary = true);
/// Reads back a PCD written by write_pcd (any field set, FLOAT32 fields), through PCL.
PointCloud read_pcd(const std::filesystem::path& file);

/// PLY (binary little-endian by default) with one `vertex` element: float x, y, z and `float scalar_<name>`
/// per field; no list properties, no extra elements.
void write_ply(const std::filesystem::path& file, const PointCloud& cloud, bool binary = true);
/// Reads a PLY written by write_ply (binary or ASCII); field names lose their scalar_ prefix.
PointCloud read_ply(const std::filesystem::path& file);

/// CSV with header x,y,z,<fields>, 9 significant digits (the floats' precision).
void write_cloud_csv(const std::filesystem::path& file, const PointCloud& cloud);

}  // namespace vsing
