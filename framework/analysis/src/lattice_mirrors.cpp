#include "chladni/lattice_mirrors.hpp"

#include <cmath>
#include <functional>

namespace chladni {
namespace {

using NodeMap = std::function<NodeId(const NodeGroup&, long long i, long long j)>;

// The node permutation of one mirror applied to every lattice at once.
std::vector<NodeId> node_image(const NodeModel& nodes, const NodeMap& map) {
  std::vector<NodeId> image(nodes.size());
  for (std::size_t id = 0; id < nodes.size(); ++id) {
    const Node& n = nodes.node(static_cast<NodeId>(id));
    const NodeGroup& g = nodes.groups().at(n.group);
    image[id] = g.kind == GroupKind::Lattice ? map(g, n.i, n.j) : static_cast<NodeId>(id);
  }
  return image;
}

// Empty when a free node would map onto a fixed one, or onto a grid point a lattice lacks.
std::vector<Eigen::Index> dof_image(const GeneralizedProblem& p, const std::vector<NodeId>& node) {
  std::vector<Eigen::Index> image(p.dof_node.size());
  for (std::size_t d = 0; d < p.dof_node.size(); ++d) {
    const NodeId target = node[static_cast<std::size_t>(p.dof_node[d])];
    if (target < 0) return {};
    const long long to = p.node_dof[static_cast<std::size_t>(target)];
    if (to < 0) return {};
    image[d] = static_cast<Eigen::Index>(to);
  }
  return image;
}

bool invariant(const SparseMatrix& A, const std::vector<Eigen::Index>& image) {
  double largest = 0;
  for (int c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it)
      largest = std::max(largest, std::fabs(it.value()));
  const double tol = 1e-13 * largest;
  // P is a bijection, so "every entry maps onto an equal entry" means PᵀAP = A.
  for (int c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it)
      if (std::fabs(A.coeff(image[it.row()], image[c]) - it.value()) > tol) return false;
  return true;
}

}  // namespace

std::vector<DofMirror> lattice_mirrors(const NodeModel& nodes, const GeneralizedProblem& problem) {
  bool any_lattice = false, all_square = true;
  for (const auto& g : nodes.groups())
    if (g.kind == GroupKind::Lattice) {
      any_lattice = true;
      all_square = all_square && g.nx == g.ny;
    }
  if (!any_lattice) return {};
  auto at = [](const NodeGroup& g, long long i, long long j) { return g.at(i, j); };
  std::vector<std::pair<std::string, NodeMap>> maps = {
      {"x", [&](const NodeGroup& g, long long i, long long j) { return at(g, g.nx + 1 - i, j); }},
      {"y", [&](const NodeGroup& g, long long i, long long j) { return at(g, i, g.ny + 1 - j); }}};
  if (all_square)
    maps.emplace_back("diagonal",
                      [&](const NodeGroup& g, long long i, long long j) { return at(g, j, i); });
  std::vector<DofMirror> out;
  for (const auto& [name, map] : maps) {
    auto image = dof_image(problem, node_image(nodes, map));
    if (!image.empty()) out.push_back({name, std::move(image)});
  }
  return out;
}

bool is_pencil_symmetry(const GeneralizedProblem& problem, const DofMirror& mirror) {
  if (mirror.image.size() != static_cast<std::size_t>(problem.unknowns())) return false;
  return invariant(problem.K, mirror.image) && invariant(problem.M, mirror.image);
}

}  // namespace chladni
