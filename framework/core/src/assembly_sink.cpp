#include "chladni/assembly_sink.hpp"

#include <stdexcept>

namespace chladni {

void AssemblySink::add_spring(NodeId a, NodeId b, double k) {
  add_stiffness(a, a, k);
  add_stiffness(b, b, k);
  add_stiffness(a, b, -k);
  add_stiffness(b, a, -k);
}

void AssemblySink::add_stiffness_element(std::span<const NodeId> nodes,
                                         std::span<const double> local) {
  const std::size_t n = nodes.size();
  if (local.size() != n * n) throw std::logic_error("element matrix size does not match its nodes");
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c)
      if (local[r * n + c] != 0.0) add_stiffness(nodes[r], nodes[c], local[r * n + c]);
}

}  // namespace chladni
