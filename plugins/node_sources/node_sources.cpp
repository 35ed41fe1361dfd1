// lattice: nx × ny nodes on a square grid (the seed's sheet); chain: n nodes on a line; ring: n
// nodes on a circle. Each creates one node group; NodeModel holds the geometry and named sets.
#include "node_sources/node_sources.hpp"

#include <memory>

namespace chladni {

NodeSourceEntry lattice_source_entry() {
  ParamSchema s;
  s.integer("nx", "lattice columns").at_least(1);
  s.integer("ny", "lattice rows").at_least(1);
  s.real("spacing", "distance between neighbouring nodes [m]").positive().otherwise(1.0);
  s.point("origin", "position of node (1, 1) [m]").otherwise(Point2{});
  NodeSourceEntry e{"lattice",
                    "nx × ny nodes on a square grid; sets all, interior, boundary, bottom, top, "
                    "left, right, corners",
                    s,
                    [](const ParamSet& p) {
                      return static_cast<double>(p.integer("nx")) *
                             static_cast<double>(p.integer("ny"));
                    },
                    [](NodeModel& nodes, const std::string& name, const ParamSet& p) {
                      const Point2 o = p.point("origin");
                      return nodes.add_lattice(name, p.integer("nx"), p.integer("ny"),
                                               p.real("spacing"), o.x, o.y);
                    }};
  e.layout =
      "node (i, j), i = 1..nx across, j = 1..ny up, is number (j-1)*nx + i, at origin + "
      "((i-1), (j-1))*spacing: bottom-left first, row by row; NAME(i,j) names one node; "
      "boundary runs counter-clockwise from the bottom-left corner";
  return e;
}

NodeSourceEntry chain_source_entry() {
  ParamSchema s;
  s.integer("n", "nodes").at_least(1);
  s.real("spacing", "distance between neighbouring nodes [m]").positive().otherwise(1.0);
  NodeSourceEntry e{"chain", "n nodes in a straight line; sets all, first, last", s,
                    [](const ParamSet& p) { return static_cast<double>(p.integer("n")); },
                    [](NodeModel& nodes, const std::string& name, const ParamSet& p) {
                      return nodes.add_chain(name, p.integer("n"), p.real("spacing"));
                    }};
  e.layout = "node k = 1..n at x = (k-1)*spacing, y = 0, left to right";
  return e;
}

NodeSourceEntry ring_source_entry() {
  ParamSchema s;
  s.integer("n", "nodes").at_least(3);
  s.real("circumference", "length of the ring [m]").positive();
  NodeSourceEntry e{"ring", "n nodes equally spaced on a circle; set all", s,
                    [](const ParamSet& p) { return static_cast<double>(p.integer("n")); },
                    [](NodeModel& nodes, const std::string& name, const ParamSet& p) {
                      return nodes.add_ring(name, p.integer("n"), p.real("circumference"));
                    }};
  e.layout = "node k = 1..n at angle 2π(k-1)/n, counter-clockwise from the positive x axis";
  return e;
}

}  // namespace chladni
