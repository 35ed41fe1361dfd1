#pragma once
// Dense matrices in NumPy's .npy format (version 1.0, little-endian float64, column-major), so
// that a sweep point's mode vectors load with numpy.load and come back here exactly.
#include <Eigen/Dense>
#include <string>

namespace chladni {

/// Throws std::runtime_error naming the path when it cannot be written.
void write_npy(const Eigen::MatrixXd& matrix, const std::string& path);

/// Reads what write_npy wrote (or any 2-D little-endian float64 .npy, either order). Throws
/// std::runtime_error naming the path and what is wrong.
Eigen::MatrixXd read_npy(const std::string& path);

}  // namespace chladni
