// Point files (X,Y,Z) and pose files (optional id, then cx,cy,cz,qw,qx,qy,qz) as docs/conventions.md fixes them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vsing/core/pose.h"

namespace vsing {

class CsvTable;

/// Reads object points from a CSV with columns X,Y,Z. Throws InputError (file, line, column).
Points3 read_points_csv(const std::filesystem::path& path);
/// The same from a table already read.
Points3 points_from_table(const CsvTable& t);

struct PoseRecord {
  std::string id;  ///< empty when the file has no id column
  Pose w_T_c;
};

/// Reads camera poses: header row, columns cx,cy,cz,qw,qx,qy,qz (w_R_c as a unit quaternion), optional id
/// first. A quaternion whose norm is off by more than 1e-6 is an error (file, line, column qw).
std::vector<PoseRecord> read_poses_csv(const std::filesystem::path& path, bool* has_id = nullptr);
/// The same from a table already read.
std::vector<PoseRecord> poses_from_table(const CsvTable& t, bool* has_id = nullptr);

/// Writes poses in the same format (atomically).
void write_poses_csv(const std::filesystem::path& path, const std::vector<PoseRecord>& poses, bool with_id);

}  // namespace vsing
