#include "chladni/canonical_basis.hpp"

#include <algorithm>
#include <cmath>

#include "chladni/lattice_mirrors.hpp"

namespace chladni {

CanonicalBasis::CanonicalBasis(const GeneralizedProblem& problem,
                               const std::vector<DofMirror>& candidates)
    : problem_(problem) {
  for (const auto& m : candidates)
    if (is_pencil_symmetry(problem, m)) symmetries_.push_back(m);
}

std::vector<std::string> CanonicalBasis::symmetry_names() const {
  std::vector<std::string> names;
  for (const auto& m : symmetries_) names.push_back(m.name);
  return names;
}

std::vector<std::string> CanonicalBasis::apply(Eigen::MatrixXd& vectors,
                                               const std::vector<int>& clusters) const {
  std::vector<std::string> signatures(clusters.size());
  const auto cols =
      std::min<Eigen::Index>(vectors.cols(), static_cast<Eigen::Index>(clusters.size()));
  for (Eigen::Index first = 0; first < cols;) {
    Eigen::Index end = first + 1;
    while (end < cols && clusters[end] == clusters[first]) ++end;
    Eigen::Index col = first;
    for (const Block& b : rotate_cluster(vectors.middleCols(first, end - first)))
      for (Eigen::Index k = 0; k < b.Q.cols(); ++k, ++col) {
        vectors.col(col) = b.Q.col(k);
        signatures[col] = b.signature;
      }
    first = end;
  }
  return signatures;
}

std::vector<CanonicalBasis::Block> CanonicalBasis::rotate_cluster(const Eigen::MatrixXd& Q) const {
  std::vector<Block> blocks{{Q, ""}};
  for (const auto& mirror : symmetries_) {
    std::vector<Block> next;
    for (const Block& b : blocks) split(b, mirror, next);
    blocks = std::move(next);
  }
  for (Block& b : blocks)
    if (b.Q.cols() > 1) b.Q = by_fixed_functional(b.Q);
  return blocks;
}

Eigen::MatrixXd CanonicalBasis::mirrored(const Eigen::MatrixXd& Q, const DofMirror& mirror) const {
  Eigen::MatrixXd PQ(Q.rows(), Q.cols());
  for (Eigen::Index d = 0; d < Q.rows(); ++d) PQ.row(d) = Q.row(mirror.image[d]);
  return PQ;
}

// The mirror restricted to the block, S = QᵀMPQ, is orthogonal exactly when the mirror maps the
// block's span onto itself (P preserves M-norms); then its eigenvalues are ±1 and its eigenvectors
// split the block into symmetric and antisymmetric parts. Otherwise (the diagonal of a square
// swaps the x/y signatures (+,−) and (−,+)) the block passes through unchanged.
void CanonicalBasis::split(const Block& block, const DofMirror& mirror,
                           std::vector<Block>& out) const {
  const Eigen::MatrixXd S = block.Q.transpose() * (problem_.M * mirrored(block.Q, mirror));
  const auto m = block.Q.cols();
  if ((S.transpose() * S - Eigen::MatrixXd::Identity(m, m)).norm() > 1e-6) {
    out.push_back(block);
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (S + S.transpose()));
  const Eigen::MatrixXd R = eig.eigenvectors();
  const std::string sep = block.signature.empty() ? "" : " ";
  std::vector<Eigen::Index> plus, minus;
  for (Eigen::Index k = m - 1; k >= 0; --k) (eig.eigenvalues()[k] > 0 ? plus : minus).push_back(k);
  for (const auto& [cols, sign] : {std::pair{plus, "+"}, std::pair{minus, "-"}}) {
    if (cols.empty()) continue;
    Eigen::MatrixXd part(block.Q.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k) part.col(k) = block.Q * R.col(cols[k]);
    out.push_back({std::move(part), block.signature + sep + mirror.name + sign});
  }
}

// A fixed, generic diagonal operator W = diag((node id + 1)²): no symmetry of a lattice maps it to
// itself, so its projection onto what the mirrors leave degenerate has distinct eigenvalues.
Eigen::MatrixXd CanonicalBasis::by_fixed_functional(const Eigen::MatrixXd& Q) const {
  const double scale = 1.0 / static_cast<double>(problem_.dof_node.size() + 1);
  Eigen::VectorXd w(Q.rows());
  for (Eigen::Index d = 0; d < Q.rows(); ++d) {
    const double t = static_cast<double>(problem_.dof_node[d] + 1) * scale;
    w[d] = t * t;
  }
  const Eigen::MatrixXd MQ = problem_.M * Q;
  const Eigen::MatrixXd G = MQ.transpose() * w.asDiagonal() * Q;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (G + G.transpose()));
  return Q * eig.eigenvectors();
}

}  // namespace chladni
