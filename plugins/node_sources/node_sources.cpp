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
  return {"lattice",
          "nx × ny nodes on a square grid; sets all, interior, boundary, bottom, top, "
          "left, right, corners",
          s,
          [](const ParamSet& p) {
            return static_cast<double>(p.integer("nx")) * static_cast<double>(p.integer("ny"));
          },
          [](NodeModel& nodes, const std::string& name, const ParamSet& p) {
            const Point2 o = p.point("origin");
            return nodes.add_lattice(name, p.integer("nx"), p.integer("ny"), p.real("spacing"), o.x,
                                     o.y);
          }};
}

NodeSourceEntry chain_source_entry() {
  ParamSchema s;
  s.integer("n", "nodes").at_least(1);
  s.real("spacing", "distance between neighbouring nodes [m]").positive().otherwise(1.0);
  return {"chain", "n nodes in a straight line; sets all, first, last", s,
          [](const ParamSet& p) { return static_cast<double>(p.integer("n")); },
          [](NodeModel& nodes, const std::string& name, const ParamSet& p) {
            return nodes.add_chain(name, p.integer("n"), p.real("spacing"));
          }};
}

NodeSourceEntry ring_source_entry() {
  ParamSchema s;
  s.integer("n", "nodes").at_least(3);
  s.real("circumference", "length of the ring [m]").positive();
  return {"ring", "n nodes equally spaced on a circle; set all", s,
          [](const ParamSet& p) { return static_cast<double>(p.integer("n")); },
          [](NodeModel& nodes, const std::string& name, const ParamSet& p) {
            return nodes.add_ring(name, p.integer("n"), p.real("circumference"));
          }};
}

}  // namespace chladni
