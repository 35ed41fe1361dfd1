#include "chladni/solver_backend.hpp"

#include <algorithm>
#include <random>
#include <vector>

namespace chladni {

Eigen::VectorXd make_start_vector(Eigen::Index n, const SolverRequest& request) {
  Eigen::VectorXd v(n);
  if (request.start_vector == "ones") {
    v.setOnes();
  } else {
    // mt19937_64's output sequence is fixed by the standard, so a seed gives the same vector on
    // every platform (std::uniform_real_distribution would not).
    std::mt19937_64 engine(request.seed);
    for (Eigen::Index i = 0; i < n; ++i)
      v[i] = static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5;
  }
  const Eigen::MatrixXd& basis = request.start_basis;
  if (basis.rows() == n && basis.cols() > 0 && request.start_vector != "ones") {
    Eigen::VectorXd lean = Eigen::VectorXd::Zero(n);
    for (Eigen::Index k = 0; k < basis.cols(); ++k)
      if (const double norm = basis.col(k).norm(); norm > 0) lean += basis.col(k) / norm;
    if (const double norm = lean.norm(); norm > 0 && v.norm() > 0) v = lean / norm + v / v.norm();
  }
  return v * request.start_scale;
}

double automatic_shift(const GeneralizedProblem& problem) {
  const Eigen::VectorXd k = problem.K.diagonal();
  const Eigen::VectorXd m = problem.M.diagonal();
  std::vector<double> ratios;
  ratios.reserve(static_cast<std::size_t>(k.size()));
  for (Eigen::Index i = 0; i < k.size(); ++i)
    if (m[i] > 0 && k[i] > 0) ratios.push_back(k[i] / m[i]);
  // median(K_ii/M_ii) is of the order of the middle of the spectrum; a tiny negative multiple
  // lies below every eigenvalue of a semi-definite pencil yet keeps K - σM well conditioned. The
  // median, not the mean: four 1e15 springs on a 20 x 20 sheet made the mean 1e13 and σ = -1e6,
  // which squeezed the wanted 1/(λ - σ) within 1e-7 of each other, and Lanczos lost modes.
  double typical = 1.0;
  if (!ratios.empty()) {
    auto middle = ratios.begin() + static_cast<std::ptrdiff_t>(ratios.size() / 2);
    std::nth_element(ratios.begin(), middle, ratios.end());
    typical = *middle;
  }
  return -1e-7 * typical;
}

}  // namespace chladni
