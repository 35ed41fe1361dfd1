// Energy-based finite differences for the Kirchhoff plate. Summing a quadratic form of
// difference quotients gives a symmetric positive semi-definite K by construction; its
// Euler–Lagrange equations are the 13-point stencil of D∇⁴w in the interior, and at a free edge
// the minimisation itself imposes the natural boundary conditions, with ν where it belongs.
//
//  * w_xx and w_yy are 3-point differences at the nodes, weighted by the trapezoid rule (h² in
//    the interior, h²/2 on an edge, h²/4 at a corner).
//  * w_xy is the 4-point difference at each cell centre, weighted by h² (the midpoint rule).
//  * At a node where a second derivative needs a node beyond the lattice, the edge decides:
//    - simply supported: the ghost node is antisymmetric about the (zero) edge value, so the
//      normal second difference is 0;
//    - clamped: the ghost node mirrors the first interior node (zero slope), so it is
//      2(w₂ − w₁)/h²;
//    - free: the curvature is unknown, and minimising the energy over it gives the free edge's
//      zero bending moment: w_nn = −ν w_tt, so the node's density is (1 − ν²) w_tt². At a free
//      corner both are unknown and the density is 0 (both moments vanish there).
#include "plate_energy.hpp"

#include <optional>

namespace plate {
namespace {

using chladni::NodeId;

/// A difference quotient times h²: coefficients on nodes.
struct Stencil {
  std::vector<NodeId> nodes;
  std::vector<double> weights;
};

class LatticeIndex {
 public:
  explicit LatticeIndex(const chladni::NodeGroup& g) : g_(g) {}
  NodeId operator()(long long i, long long j) const { return g_.nodes[(j - 1) * g_.nx + (i - 1)]; }
  long long nx() const { return g_.nx; }
  long long ny() const { return g_.ny; }

 private:
  const chladni::NodeGroup& g_;
};

// The second difference along one line of n nodes at position k; `at(k)` gives the node id.
// nullopt: unknown (a free edge).
template <class At>
std::optional<Stencil> second_difference(long long k, long long n, Edge low, Edge high, At at) {
  if (k > 1 && k < n) return Stencil{{at(k - 1), at(k), at(k + 1)}, {1, -2, 1}};
  const Edge edge = k == 1 ? low : high;
  const long long inner = k == 1 ? 2 : n - 1;
  switch (edge) {
    case Edge::Free:
      return std::nullopt;
    case Edge::SimplySupported:
      return Stencil{};
    case Edge::Clamped:
      return Stencil{{at(k), at(inner)}, {-2, 2}};
  }
  return std::nullopt;
}

// K += scale · (a bᵀ + b aᵀ) / 2, which is scale · a aᵀ when a = b: the quadratic form of
// scale · (aᵀw)(bᵀw), kept symmetric.
void add_product(const Stencil& a, const Stencil& b, double scale, chladni::AssemblySink& sink) {
  for (std::size_t r = 0; r < a.nodes.size(); ++r)
    for (std::size_t c = 0; c < b.nodes.size(); ++c) {
      const double v = 0.5 * scale * a.weights[r] * b.weights[c];
      sink.add_stiffness(a.nodes[r], b.nodes[c], v);
      sink.add_stiffness(b.nodes[c], a.nodes[r], v);
    }
}

double trapezoid(long long k, long long n) { return (k == 1 || k == n) ? 0.5 : 1.0; }

bool supported(long long k, long long n, Edge low, Edge high) {
  return (k == 1 && low != Edge::Free) || (k == n && high != Edge::Free);
}

void add_bending_at(const LatticeIndex& at, long long i, long long j, const PlateEdges& e,
                    double scale, double nu, chladni::AssemblySink& sink) {
  const auto xx =
      second_difference(i, at.nx(), e.left, e.right, [&](long long k) { return at(k, j); });
  const auto yy =
      second_difference(j, at.ny(), e.bottom, e.top, [&](long long k) { return at(i, k); });
  if (xx && yy) {
    add_product(*xx, *xx, scale, sink);
    add_product(*yy, *yy, scale, sink);
    add_product(*xx, *yy, 2 * nu * scale, sink);
  } else if (xx || yy) {
    const Stencil& known = xx ? *xx : *yy;
    add_product(known, known, (1 - nu * nu) * scale, sink);
  }
}

}  // namespace

void add_plate_stiffness(const chladni::NodeGroup& g, const PlateEdges& edges,
                         const PlateProperties& p, chladni::AssemblySink& sink) {
  const LatticeIndex at(g);
  const double h = g.spacing;
  const double bending = p.D / (h * h);  // D · h² (area) / h⁴ (two second differences)
  for (long long j = 1; j <= g.ny; ++j)
    for (long long i = 1; i <= g.nx; ++i)
      add_bending_at(at, i, j, edges, bending * trapezoid(i, g.nx) * trapezoid(j, g.ny), p.nu,
                     sink);
  const double twisting = 2 * (1 - p.nu) * p.D / (h * h);
  for (long long j = 1; j < g.ny; ++j)
    for (long long i = 1; i < g.nx; ++i) {
      const Stencil xy{{at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)}, {1, -1, -1, 1}};
      add_product(xy, xy, twisting, sink);
    }
}

void add_plate_mass(const chladni::NodeGroup& g, const PlateEdges& edges, const PlateProperties& p,
                    chladni::AssemblySink& sink) {
  const LatticeIndex at(g);
  const double cell = g.spacing * g.spacing;
  for (long long j = 1; j <= g.ny; ++j)
    for (long long i = 1; i <= g.nx; ++i) {
      if (supported(i, g.nx, edges.left, edges.right) ||
          supported(j, g.ny, edges.bottom, edges.top))
        continue;
      sink.add_lumped_mass(at(i, j), p.rho_h * cell * trapezoid(i, g.nx) * trapezoid(j, g.ny));
    }
}

}  // namespace plate
