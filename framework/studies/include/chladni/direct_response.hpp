#pragma once
// The direct method: a sparse LU solve of the complex system (a·K + b·M) x = f at each frequency
// (harmonic_damping.hpp gives a and b). The pattern of K + M is analysed once and reused for every
// frequency.
#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <complex>

#include "chladni/generalized_problem.hpp"
#include "chladni/harmonic_damping.hpp"

namespace chladni {

class DirectResponse {
 public:
  DirectResponse(const GeneralizedProblem& problem, HarmonicDamping damping);

  /// Factorizes at ω (unless already factorized there) and solves for each column of `forces`.
  Eigen::MatrixXcd at(double omega, const Eigen::MatrixXd& forces);

 private:
  using ComplexMatrix = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;
  void factorize(double omega);

  HarmonicDamping damping_;
  ComplexMatrix k_, m_, a_;  // K and M on the pattern of K + M, and the dynamic matrix
  Eigen::SparseLU<ComplexMatrix, Eigen::COLAMDOrdering<int>> lu_;
  double factorized_at_ = -1;
};

}  // namespace chladni
