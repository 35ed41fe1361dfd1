#include "mesh/gmsh_mesher.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

namespace chladni::mesh {
namespace {

// gmsh is one global state: one mesh is made at a time, in a model of its own that is removed
// afterwards, and gmsh is initialised once per process and never finalised (a plugin is never
// unloaded either).
std::mutex& gmsh_lock() {
  static std::mutex m;
  return m;
}

class GmshModel {
 public:
  GmshModel() {
    static const bool started = [] {
      gmsh::initialize(0, nullptr, false);
      return true;
    }();
    (void)started;
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.RandomSeed", 1);
    gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay: regular triangles
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);
    gmsh::model::add("chladni");
  }
  // gmsh throws std::string from clear() after some failed meshes (a hole across the outline); a
  // destructor must not throw (it would terminate the program), and the model is gone anyway.
  ~GmshModel() {
    try {
      gmsh::clear();
    } catch (...) {
    }
  }
  GmshModel(const GmshModel&) = delete;
  GmshModel& operator=(const GmshModel&) = delete;
};

struct CurveTags {
  std::vector<int> tags;           // gmsh curve of each Curve, in loop order
  std::vector<std::string> parts;  // its part
  std::vector<std::string> loops;  // its loop
};

int add_point(const Xy& p, double size, std::map<Xy, int>& points) {
  if (auto it = points.find(p); it != points.end()) return it->second;
  const int tag = gmsh::model::geo::addPoint(p[0], p[1], 0, size);
  points.emplace(p, tag);
  return tag;
}

int add_curve(const Curve& c, double size, std::map<Xy, int>& points) {
  std::vector<int> tags;
  for (const auto& p : c.points) tags.push_back(add_point(p, size, points));
  switch (c.kind) {
    case Curve::Kind::Line:
      return gmsh::model::geo::addLine(tags[0], tags[1]);
    case Curve::Kind::Arc:
      return gmsh::model::geo::addCircleArc(tags[0], tags[1], tags[2]);
    case Curve::Kind::EllipseArc:
      return gmsh::model::geo::addEllipseArc(tags[0], tags[1], tags[2], tags[3]);
    case Curve::Kind::Spline:
      return gmsh::model::geo::addSpline(tags);
  }
  return -1;
}

int add_loop(const Loop& loop, double size, std::map<Xy, int>& points, CurveTags& curves) {
  std::vector<int> tags;
  for (const auto& c : loop.curves) {
    tags.push_back(add_curve(c, size, points));
    curves.tags.push_back(tags.back());
    curves.parts.push_back(c.part);
    curves.loops.push_back(loop.name);
  }
  return gmsh::model::geo::addCurveLoop(tags, -1, true);
}

using EdgeKey = std::pair<NodeId, NodeId>;
EdgeKey edge_key(NodeId a, NodeId b) { return {std::min(a, b), std::max(a, b)}; }

// The mesh gmsh made: points used by triangles, in gmsh's node order; the triangles of every
// surface; the line elements of each tagged curve as boundary parts.
TriangleMesh extract(const CurveTags& curves) {
  TriangleMesh out;
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, false, false);
  std::map<std::size_t, std::size_t> row;  // gmsh tag → position in coords
  for (std::size_t k = 0; k < node_tags.size(); ++k) row.emplace(node_tags[k], k);
  std::vector<std::size_t> element_tags, element_nodes;
  gmsh::model::mesh::getElementsByType(2, element_tags, element_nodes);  // 3-node triangles
  std::map<std::size_t, NodeId> index;  // gmsh tag → point index, in increasing tag order
  for (std::size_t tag : element_nodes) index.emplace(tag, 0);
  for (auto& [tag, i] : index) {
    i = static_cast<NodeId>(out.points.size());
    const std::size_t r = row.at(tag);
    out.points.push_back({coords[3 * r], coords[3 * r + 1]});
  }
  for (std::size_t e = 0; e + 2 < element_nodes.size(); e += 3) {
    std::array<NodeId, 3> t = {index.at(element_nodes[e]), index.at(element_nodes[e + 1]),
                               index.at(element_nodes[e + 2])};
    const auto& a = out.points[t[0]];
    const auto& b = out.points[t[1]];
    const auto& c = out.points[t[2]];
    if ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]) < 0) std::swap(t[1], t[2]);
    out.triangles.push_back(t);
  }
  std::map<std::string, std::size_t> part_index;
  for (std::size_t k = 0; k < curves.tags.size(); ++k) {
    auto [it, fresh] = part_index.emplace(curves.parts[k], out.boundary.size());
    if (fresh) out.boundary.push_back({curves.parts[k], curves.loops[k], {}});
    BoundaryPart& part = out.boundary[it->second];
    std::vector<std::size_t> line_tags, line_nodes;
    gmsh::model::mesh::getElementsByType(1, line_tags, line_nodes, curves.tags[k]);
    for (std::size_t e = 0; e + 1 < line_nodes.size(); e += 2) {
      const auto a = index.find(line_nodes[e]), b = index.find(line_nodes[e + 1]);
      // gmsh meshes a curve that bounds nothing (a hole outside the outline) on its own.
      if (a == index.end() || b == index.end())
        throw std::invalid_argument(fmt::format(
            "'{}' does not bound the meshed region: a hole outside the outline, or loops that "
            "cross",
            curves.parts[k]));
      part.edges.push_back({a->second, b->second});
    }
  }
  return out;
}

// A user's file: boundary parts are its named physical curves; curves in none of them form the
// part `outline`.
CurveTags file_curves() {
  CurveTags curves;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 1);
  std::map<int, bool> named;
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty()) name = fmt::format("curve{}", tag);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int e : entities) {
      if (named[e]) continue;  // a curve in two groups belongs to the first
      named[e] = true;
      curves.tags.push_back(e), curves.parts.push_back(name), curves.loops.push_back(name);
    }
  }
  gmsh::vectorpair all;
  gmsh::model::getEntities(all, 1);
  for (const auto& [dim, tag] : all)
    if (!named[tag]) {
      curves.tags.push_back(tag), curves.parts.push_back("outline");
      curves.loops.push_back("outline");
    }
  return curves;
}

std::string last_gmsh_error(const char* fallback) {
  std::string error;
  try {
    gmsh::logger::getLastError(error);
  } catch (...) {
  }
  return error.empty() ? fallback : error;
}

TriangleMesh mesh_file(const Shape& shape) {
  const bool msh = shape.file.ends_with(".msh");
  if (!msh && !shape.file.ends_with(".geo"))
    shape.file_tree->fail(fmt::format("'{}' is neither a .msh nor a .geo file", shape.file));
  gmsh::open(shape.file);
  if (!msh) {
    if (shape.size > 0) gmsh::option::setNumber("Mesh.CharacteristicLengthMax", shape.size);
    gmsh::model::mesh::generate(2);
  }
  return extract(file_curves());
}

}  // namespace

TriangleMesh quadratic_mesh(const TriangleMesh& linear) {
  TriangleMesh out;
  out.points = linear.points;
  std::map<EdgeKey, NodeId> middle;
  const auto mid = [&](NodeId a, NodeId b) {
    auto [it, fresh] = middle.emplace(edge_key(a, b), static_cast<NodeId>(out.points.size()));
    if (fresh) {
      const auto& p = linear.points[static_cast<std::size_t>(a)];
      const auto& q = linear.points[static_cast<std::size_t>(b)];
      out.points.push_back({0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])});
    }
    return it->second;
  };
  for (const auto& t : linear.triangles) {
    const NodeId m01 = mid(t[0], t[1]), m12 = mid(t[1], t[2]), m20 = mid(t[2], t[0]);
    out.quadratic.push_back({t[0], t[1], t[2], m01, m12, m20});
    out.triangles.push_back({t[0], m01, m20});
    out.triangles.push_back({m01, t[1], m12});
    out.triangles.push_back({m20, m12, t[2]});
    out.triangles.push_back({m01, m12, m20});
  }
  for (const auto& part : linear.boundary) {
    BoundaryPart half{part.name, part.loop, {}};
    for (const auto& [a, b] : part.edges) {
      const NodeId m = middle.at(edge_key(a, b));
      half.edges.push_back({a, m});
      half.edges.push_back({m, b});
    }
    out.boundary.push_back(std::move(half));
  }
  return out;
}

TriangleMesh mesh_shape(const Shape& shape) {
  std::lock_guard lock(gmsh_lock());
  try {
    GmshModel model;
    if (!shape.file.empty()) return mesh_file(shape);
    std::map<Xy, int> points;
    CurveTags curves;
    std::vector<int> loops = {add_loop(shape.outline, shape.size, points, curves)};
    for (const auto& h : shape.holes) loops.push_back(add_loop(h, shape.size, points, curves));
    gmsh::model::geo::addPlaneSurface(loops);
    gmsh::model::geo::synchronize();
    gmsh::option::setNumber("Mesh.CharacteristicLengthMax", shape.size);
    gmsh::model::mesh::generate(2);
    TriangleMesh mesh = extract(curves);
    if (mesh.triangles.empty()) throw std::runtime_error("gmsh made no triangles");
    return mesh;
  } catch (const InputError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("gmsh: {}", last_gmsh_error(e.what())));
  } catch (...) {
    throw std::runtime_error(fmt::format("gmsh: {}", last_gmsh_error("meshing failed")));
  }
}

}  // namespace chladni::mesh
