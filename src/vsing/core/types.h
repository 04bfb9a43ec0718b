// Fixed-size Eigen types and the typed errors shared by every vsing area.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

namespace vsing {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Row6 = Eigen::Matrix<double, 1, 6>;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat26 = Eigen::Matrix<double, 2, 6>;
using MatX6 = Eigen::Matrix<double, Eigen::Dynamic, 6>;
using VecX = Eigen::VectorXd;
using RowX = Eigen::RowVectorXd;
using Points3 = std::vector<Vec3, Eigen::aligned_allocator<Vec3>>;

/// Base of every error vsing throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A geometric precondition does not hold (degenerate points, a point behind the camera, ...).
class GeometryError : public Error {
 public:
  using Error::Error;
};

/// A point has depth Z <= z_min in the camera frame: its projection is undefined.
class BehindCameraError : public GeometryError {
 public:
  BehindCameraError(int point_index, double depth)
      : GeometryError("point " + std::to_string(point_index + 1) + " is behind the camera (Z = " +
                      std::to_string(depth) + ")"),
        point_index_(point_index),
        depth_(depth) {}
  int point_index() const { return point_index_; }
  double depth() const { return depth_; }

 private:
  int point_index_;
  double depth_;
};

}  // namespace vsing
