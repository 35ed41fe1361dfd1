#pragma once
// The discrete strain energy of a Kirchhoff plate on a lattice, as element matrices.
#include <vector>

#include "chladni/assembly_sink.hpp"
#include "chladni/node_model.hpp"

namespace plate {

enum class Edge { Free, SimplySupported, Clamped };

/// Edge conditions in the order left (i = 1), right (i = nx), bottom (j = 1), top (j = ny).
struct PlateEdges {
  Edge left = Edge::Free, right = Edge::Free, bottom = Edge::Free, top = Edge::Free;
};

struct PlateProperties {
  double D = 1;      ///< flexural rigidity E t³ / (12 (1 − ν²))
  double nu = 0.3;   ///< Poisson's ratio
  double rho_h = 1;  ///< mass per unit area ρ t
};

/// Adds K of U = D/2 ∫ (w_xx² + w_yy² + 2ν w_xx w_yy + 2(1−ν) w_xy²) dA on lattice `g`
/// (nx, ny >= 3, spacing h) to `sink`. See kirchhoff_plate.cpp for the discretisation.
void add_plate_stiffness(const chladni::NodeGroup& g, const PlateEdges& edges,
                         const PlateProperties& p, chladni::AssemblySink& sink);

/// Adds the lumped mass ρt · (the node's share of the plate's area): half on an edge, a quarter
/// at a corner. Nodes on supported or clamped edges get none (they must be fixed).
void add_plate_mass(const chladni::NodeGroup& g, const PlateEdges& edges, const PlateProperties& p,
                    chladni::AssemblySink& sink);

}  // namespace plate
