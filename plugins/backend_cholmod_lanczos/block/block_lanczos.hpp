#pragma once
// Block Lanczos with full reorthogonalization and thick restart (the symmetric block
// Krylov–Schur method) for the largest-magnitude eigenvalues of an operator W that is
// self-adjoint in the M inner product, e.g. W = (K − σM)⁻¹M.
#include <Eigen/Dense>
#include <cstdint>
#include <functional>

#include "backend_cholmod_lanczos/block/block_orthogonalizer.hpp"
#include "backend_cholmod_lanczos/block/team_products.hpp"
#include "backend_cholmod_lanczos/factorization/worker_team.hpp"
#include "chladni/generalized_problem.hpp"

namespace chladni::cholmod_lanczos {

struct BlockLanczosSettings {
  Eigen::Index wanted = 20;    ///< eigenpairs wanted
  Eigen::Index block = 8;      ///< block width b
  Eigen::Index max_basis = 0;  ///< basis vectors kept in memory; reaching it triggers a restart
  double tolerance = 1e-10;    ///< ‖residual‖ ≤ tolerance·|ν| for every wanted pair
  int max_restarts = 1000;
  std::uint64_t seed = 1;  ///< seeds the random replacements of deflated columns
  int threads = 1;         ///< threads of the basis products (the BLAS itself on one)
  /// Called after every block step with the pairs converged so far and the steps taken (the
  /// "iteration" phase's status); optional.
  std::function<void(Eigen::Index converged, int block_steps)> on_step;
  /// Optional: the run also ends as soon as the converged leading Ritz values ν (largest |ν|
  /// first, at most `wanted`) satisfy it. Spectrum slicing asks for the eigenvalues on either side
  /// of its shift this way, `wanted` leaving room for the ones beyond, which need not converge.
  std::function<bool(const Eigen::Ref<const Eigen::VectorXd>& converged)> enough;
};

struct BlockLanczosResult {
  Eigen::VectorXd values;    ///< converged ν, largest |ν| first (at most `wanted`)
  Eigen::MatrixXd vectors;   ///< their M-orthonormal Ritz vectors
  bool converged = false;    ///< every wanted pair converged
  int cycles = 0;            ///< restart cycles (1 when no restart was needed)
  int block_steps = 0;       ///< operator applications to a block
  long long operations = 0;  ///< vectors the operator was applied to
};

class BlockLanczos {
 public:
  using Block = Eigen::Ref<const Eigen::MatrixXd>;
  /// Y = W·X for an n x b block X.
  using Operator = std::function<void(Block X, Eigen::MatrixXd& Y)>;

  /// Keeps a reference to M (in its orthogonalizer), which must outlive the solver.
  BlockLanczos(Operator op, const SparseMatrix& M, BlockLanczosSettings settings);

  /// Iterates from the n x b start block (its columns need not be orthonormal).
  BlockLanczosResult run(Eigen::MatrixXd start);

 private:
  void step();
  bool rayleigh_ritz();
  void append(Eigen::MatrixXd& Y);
  void restart(Eigen::MatrixXd& Y);
  void rotate_basis(const Eigen::MatrixXd& S);
  void rotate_leading(const Eigen::Ref<const Eigen::MatrixXd>& S, Eigen::Index used);
  Eigen::Index keep_on_restart() const;
  BlockLanczosResult finish(bool converged);

  Operator op_;
  BlockLanczosSettings s_;
  WorkerTeam team_;
  TeamProducts products_;
  BlockOrthogonalizer orthogonalizer_;
  Eigen::MatrixXd Q_;  ///< n x max_basis, M-orthonormal in its first cols_ columns
  Eigen::MatrixXd H_;  ///< projected QᵀMWQ; only the lower triangle is kept
  Eigen::MatrixXd R_;  ///< coupling of the newest block: W·Q_cur = Q·H(:, cur) + Y·R
  Eigen::Index cols_ = 0, cur_ = 0;
  Eigen::Index local_first_ = 0;  ///< first column coupled to the newest block in H
  Eigen::VectorXd theta_;         ///< Ritz values, ordered by decreasing magnitude
  Eigen::MatrixXd S_;             ///< their eigenvectors of H, same order
  Eigen::Index converged_ = 0;    ///< leading Ritz pairs that have converged
  bool enough_ = false;           ///< settings.enough accepted the converged pairs
  bool restarted_ = false;        ///< a thick restart since the last Rayleigh–Ritz (S_ applied)
  BlockLanczosResult result_;
};

}  // namespace chladni::cholmod_lanczos
