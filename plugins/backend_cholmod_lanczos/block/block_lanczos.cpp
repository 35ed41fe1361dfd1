#include "backend_cholmod_lanczos/block/block_lanczos.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <numeric>

namespace chladni::cholmod_lanczos {
namespace {

/// Rows of the basis rotated at a time on restart: Q·S is formed in place, one row panel at a
/// time, so that a restart needs no second n x max_basis array.
constexpr Eigen::Index kRotationRows = 16384;

}  // namespace

BlockLanczos::BlockLanczos(Operator op, const SparseMatrix& M, BlockLanczosSettings settings)
    : op_(std::move(op)),
      s_(settings),
      team_(std::max(1, settings.threads)),
      products_(team_),
      orthogonalizer_(M, products_, settings.seed) {}

BlockLanczosResult BlockLanczos::run(Eigen::MatrixXd start) {
  const Eigen::Index n = start.rows();
  Q_.resize(n, s_.max_basis);  // untouched columns cost address space only
  H_ = Eigen::MatrixXd::Zero(s_.max_basis, s_.max_basis);
  orthogonalizer_.orthogonalize(Q_.leftCols(0), 0, start);
  Q_.leftCols(s_.block) = start;
  cols_ = s_.block;
  cur_ = 0;
  local_first_ = 0;
  restarted_ = false;
  enough_ = false;
  result_.cycles = 1;
  while (true) {
    step();
    if (s_.on_step) s_.on_step(converged_, result_.block_steps);
    if (converged_ >= s_.wanted || enough_) return finish(true);
    if (result_.cycles > s_.max_restarts) return finish(false);
  }
}

/// One block step: W applied to the newest block, orthogonalized against the whole basis, the
/// projected matrix extended and its Ritz pairs checked; then the new block is appended, or
/// the basis is full and is thick-restarted.
void BlockLanczos::step() {
  Eigen::MatrixXd Y;
  op_(Q_.middleCols(cur_, s_.block), Y);
  result_.operations += s_.block;
  ++result_.block_steps;
  const auto c = orthogonalizer_.orthogonalize(Q_.leftCols(cols_), local_first_, Y);
  const Eigen::MatrixXd A = c.C.middleRows(cur_, s_.block);
  H_.block(cur_, cur_, s_.block, s_.block) = 0.5 * (A + A.transpose());
  R_ = c.R;
  if (rayleigh_ritz()) return;
  if (cols_ + s_.block > s_.max_basis)
    restart(Y);
  else
    append(Y);
}

/// Ritz pairs of H, and how many of the leading ones have converged: the residual of the Ritz
/// vector Q·s is Y·R·s_cur (s_cur: the rows of s of the newest block), of M-norm ‖R·s_cur‖.
bool BlockLanczos::rayleigh_ritz() {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H_.topLeftCorner(cols_, cols_));
  const Eigen::VectorXd& values = eig.eigenvalues();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(cols_));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(values[a]) > std::abs(values[b]);
  });
  theta_.resize(cols_);
  S_.resize(cols_, cols_);
  for (Eigen::Index k = 0; k < cols_; ++k) {
    theta_[k] = values[order[static_cast<std::size_t>(k)]];
    S_.col(k) = eig.eigenvectors().col(order[static_cast<std::size_t>(k)]);
  }
  restarted_ = false;  // S_ is in the present basis
  const Eigen::Index wanted = std::min(s_.wanted, cols_);
  converged_ = 0;
  while (converged_ < wanted) {
    const double residual = (R_ * S_.col(converged_).segment(cur_, s_.block)).norm();
    if (residual > s_.tolerance * std::abs(theta_[converged_])) break;
    ++converged_;
  }
  enough_ = s_.enough && s_.enough(theta_.head(converged_));
  return enough_ || converged_ >= s_.wanted;
}

void BlockLanczos::append(Eigen::MatrixXd& Y) {
  Q_.middleCols(cols_, s_.block) = Y;
  H_.block(cols_, cur_, s_.block, s_.block) = R_;
  local_first_ = cur_;
  cur_ = cols_;
  cols_ += s_.block;
}

/// Keeps more Ritz vectors than wanted, so that the ones next in line keep converging, but
/// leaves at least two blocks of room for new Krylov vectors.
Eigen::Index BlockLanczos::keep_on_restart() const {
  const Eigen::Index room = s_.max_basis - 2 * s_.block;
  return std::clamp<Eigen::Index>((s_.max_basis + s_.wanted) / 2 - s_.block, s_.wanted, room);
}

/// Thick restart: the basis becomes the k leading Ritz vectors (H = diag(θ), converged ones
/// included, so they stay locked in the basis) plus the new block Y, coupled to them by R·S_cur.
void BlockLanczos::restart(Eigen::MatrixXd& Y) {
  const Eigen::Index k = keep_on_restart();
  const Eigen::MatrixXd S = S_.leftCols(k);
  rotate_basis(S);
  H_.setZero();
  H_.diagonal().head(k) = theta_.head(k);
  H_.block(k, 0, s_.block, k) = R_ * S.middleRows(cur_, s_.block);
  Q_.middleCols(k, s_.block) = Y;
  local_first_ = 0;  // the new block is coupled to every kept Ritz vector
  cur_ = k;
  cols_ = k + s_.block;
  ++result_.cycles;
  restarted_ = true;
}

void BlockLanczos::rotate_basis(const Eigen::MatrixXd& S) { rotate_leading(S, cols_); }

/// Q(:, 0:k) ← Q(:, 0:used)·S for S of `used` rows and k ≤ used columns, one row panel at a time.
void BlockLanczos::rotate_leading(const Eigen::Ref<const Eigen::MatrixXd>& S, Eigen::Index used) {
  const Eigen::Index n = Q_.rows(), k = S.cols();
  for (Eigen::Index row = 0; row < n; row += kRotationRows) {
    const Eigen::Index rows = std::min(kRotationRows, n - row);
    Q_.block(row, 0, rows, k) = products_.times(Q_.block(row, 0, rows, used), S);
  }
}

BlockLanczosResult BlockLanczos::finish(bool converged) {
  const Eigen::Index count = converged_;  // s_.wanted when all converged; fewer when enough_
  result_.converged = converged;
  result_.values = theta_.head(count);
  // S_ holds the Ritz vectors of the last Rayleigh–Ritz step, in the basis it had then (its
  // first S_.rows() columns): a block appended since leaves those columns as they were; a thick
  // restart since has already rotated them into the leading columns (found by the sanitizer
  // build's Eigen assertions: a product of mismatched sizes here read past the basis when
  // max_iterations ran out). The vectors are formed in the basis's leading columns and the
  // basis is then cut down to them (a realloc that keeps the leading columns in place), so no
  // second n x count array exists next to the basis: at 10⁶ unknowns that was the run's peak.
  if (!restarted_) rotate_leading(S_.leftCols(count), S_.rows());
  Q_.conservativeResize(Eigen::NoChange, count);
  result_.vectors.swap(Q_);
  return result_;
}

}  // namespace chladni::cholmod_lanczos
