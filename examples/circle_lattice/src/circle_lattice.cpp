// circle_lattice: a node source for circular sheets (a drum, a round Chladni plate). It keeps
// the points of a square lattice that lie strictly inside a circle of `radius` spacings centred
// on a lattice point, so membrane_patch (or any lattice component) covers a disc; with
// `missing: fixed` the first lattice points outside are the drum's clamped rim.
#include <cmath>
#include <string>
#include <vector>

#include "chladni/node_source.hpp"
#include "chladni/plugin_api.hpp"
#include "chladni/registry.hpp"

namespace {

using chladni::NodeId;
using chladni::NodeModel;
using chladni::ParamSet;

// The grid is (2R + 1) × (2R + 1) with the centre at (R + 1, R + 1), so every lattice point
// inside the circle and every missing neighbour of one lies on the grid.
long long grid_side(long long radius) { return 2 * radius + 1; }

bool inside(long long i, long long j, long long radius) {
  const long long di = i - (radius + 1), dj = j - (radius + 1);
  return di * di + dj * dj < radius * radius;
}

// Nodes inside the circle, counted without building them (for chladni's memory guard).
double count_nodes(const ParamSet& p) {
  const long long r = p.integer("radius");
  double n = 0;
  for (long long j = 1; j <= grid_side(r); ++j)
    for (long long i = 1; i <= grid_side(r); ++i) n += inside(i, j, r) ? 1 : 0;
  return n;
}

int build(NodeModel& nodes, const std::string& name, const ParamSet& p) {
  const long long r = p.integer("radius");
  const double d = p.real("spacing");
  // Node (R + 1, R + 1), the centre, sits at the origin.
  const double origin = -static_cast<double>(r) * d;
  const int group =
      nodes.add_grid_subset(name, grid_side(r), grid_side(r), d, origin, origin,
                            [r](long long i, long long j) { return inside(i, j, r); });
  // `rim`: the nodes with a neighbour outside the circle (the subset's boundary set);
  // `interior`: the others (add_grid_subset names them already).
  nodes.add_set(group, "rim", nodes.groups()[static_cast<std::size_t>(group)].sets.at("boundary"));
  return group;
}

chladni::NodeSourceEntry circle_lattice_entry() {
  chladni::ParamSchema s;
  s.integer("radius", "radius of the circle in lattice spacings").at_least(2).at_most(20000);
  s.real("spacing", "distance between neighbouring nodes [m]").positive().otherwise(1.0);
  return {"circle_lattice",
          "the lattice points strictly inside a circle of `radius` spacings around a lattice "
          "point (centred on the origin); sets all, interior, rim",
          s, count_nodes, build};
}

void register_circle(chladni::Registry& registry) {
  registry.add_node_source(circle_lattice_entry());
}

}  // namespace

CHLADNI_PLUGIN_ENTRY("circle_lattice", "1.0", register_circle)
