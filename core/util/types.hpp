#pragma once
// Fixed-size Eigen types used everywhere (no heap allocation in the hot path).
#include <Eigen/Core>
#include <Eigen/Dense>

namespace ismc {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat36 = Eigen::Matrix<double, 3, 6>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

inline constexpr int kLegs = 6;
inline constexpr double kPi = 3.14159265358979323846;

// Task-space axis names, in the order of X = [x, y, z, alpha, beta, gamma].
inline constexpr const char* kAxisNames[6] = {"x", "y", "z", "alpha", "beta", "gamma"};

}  // namespace ismc
