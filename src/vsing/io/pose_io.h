// Pose lists in the formats of the field: vsing's pose CSV, TUM, KITTI, and ViSP's vpHomogeneousMatrix and
// vpPoseVector files, read into and written from camera poses w_T_c (world = the object points' frame).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsing/core/pose.h"
#include "vsing/io/pose_csv.h"

namespace vsing {

/// The pose list formats. Every one stores a sequence of rigid transforms; they differ in which transform,
/// how the rotation is written and whether there is a time or an id.
enum class PoseFormat {
  Csv,             ///< vsing's pose CSV: header `[id,]cx,cy,cz,qw,qx,qy,qz` (w_T_c, quaternion of w_R_c), optional `t`
  Tum,             ///< TUM RGB-D / evo: `t tx ty tz qx qy qz qw` per line (w_T_c, qw last)
  Kitti,           ///< KITTI odometry: 12 numbers per line, the 3×4 [w_R_c | w_c] row-major, no time
  VispMatrix,      ///< ViSP vpHomogeneousMatrix::save: 16 numbers per pose (4×4 rows of c_T_o)
  VispPoseVector,  ///< ViSP vpPoseVector::save: 6 numbers per pose `tx ty tz θux θuy θuz` of c_T_o
};

/// The name of a format on the command line and in scenario files: csv, tum, kitti, visp-matrix, visp-pose.
const char* pose_format_name(PoseFormat f);
/// Parses one of the names above; nullopt for anything else ("auto" included: see resolve_pose_format).
std::optional<PoseFormat> parse_pose_format(const std::string& name);
/// The accepted names, "auto, csv, tum, kitti, visp-matrix, visp-pose", for messages and --help.
std::string pose_format_choices();

/// The format of a file: by its extension, .csv, .tum, .kitti, .vpm (ViSP matrices), .vpp (ViSP pose
/// vectors); any other extension (.txt is used by TUM, KITTI and ViSP alike) is read as a pose CSV when its
/// first line that is not blank or a '#' comment has a comma (a CSV header), else as `otherwise` when given
/// (a reader whose files are nearly always one format), else it is an InputError that names the file and
/// asks for the format.
PoseFormat detect_pose_format(const std::filesystem::path& file, std::optional<PoseFormat> otherwise = std::nullopt);

/// `name` ("", "auto" or a format name) resolved for `file`: a bad name is an InputError at
/// (where, 0, field), e.g. ("command line", "--pose-format"); "" and "auto" are detect_pose_format(file).
PoseFormat resolve_pose_format(const std::string& name, const std::filesystem::path& file,
                               const std::string& where, const std::string& field);

/// A pose list as read from a file.
struct PoseList {
  std::vector<PoseRecord> poses;  ///< camera poses w_T_c, in file order; ids only from a CSV id column
  bool has_id = false;            ///< the CSV had an id column
  std::vector<double> t;          ///< one time per pose (TUM, a CSV with a `t` column); else empty
  std::vector<int> lines;         ///< the file line (from 1) where each pose starts, for later errors
};

/// Reads a pose list (detect_pose_format when `format` is empty). Errors are InputErrors naming the file,
/// the line and the field (CSV: the column; TUM: t, tx … qw; KITTI m00 … m23 and ViSP m00 … m33: the
/// matrix entry, row and column from 0; ViSP pose vectors: tx, ty, tz, tux, tuy, tuz): a value that is not a
/// finite number, a line or block with the wrong count of numbers, a quaternion whose norm is off by more
/// than 1e-6, a rotation block that is not orthonormal within 1e-6 or is a reflection, a bottom row other
/// than 0 0 0 1, an empty list. Rotations within the tolerances are re-orthonormalized (ViSP writes 10
/// significant digits). ViSP files hold c_T_o, the object in the camera frame: they are inverted to w_T_c.
PoseList read_pose_list(const std::filesystem::path& file, std::optional<PoseFormat> format = std::nullopt);

/// Writes a pose list atomically, 17 significant digits (format by extension when `format` is empty; an
/// unknown extension is an InputError).
/// TUM takes its times from `list.t` (t_k = k when empty); the CSV keeps ids when `list.has_id`; KITTI and
/// ViSP drop both. ViSP files receive c_T_o = w_T_c⁻¹, one pose per line (vpPoseVector) or per four lines
/// followed by a blank line (vpHomogeneousMatrix), which ViSP's load() reads back.
void write_pose_list(const std::filesystem::path& file, const PoseList& list,
                     std::optional<PoseFormat> format = std::nullopt);

/// Rotation of the θu vector (ViSP's vpThetaUVector, angle θ = ‖θu‖ about the unit axis u): Rodrigues'
/// formula, with its Taylor series for small θ; any θ is accepted.
Mat3 rotation_from_theta_u(const Vec3& theta_u);
/// θu of a rotation matrix, θ in [0, π], accurate near θ = π (computed through the quaternion, not from
/// the antisymmetric part, whose norm sin θ vanishes there). Precondition: R is a rotation.
Vec3 theta_u_from_rotation(const Mat3& R);

}  // namespace vsing
