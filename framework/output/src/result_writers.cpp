#include "chladni/result_writers.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>

#include "chladni/npy_matrix.hpp"

namespace chladni {
namespace {

std::ofstream open_file(const std::string& path, std::ios::openmode mode = std::ios::out) {
  std::ofstream f(path, mode);
  if (!f) throw std::runtime_error(fmt::format("cannot write '{}'", path));
  return f;
}

std::string mode_name(int k) { return fmt::format("mode_{:03d}", k + 1); }

// Appended raw VTK data: each array is a UInt64 byte count followed by the bytes.
class AppendedBlocks {
 public:
  template <class T>
  std::uint64_t add(const std::vector<T>& values) {
    const std::uint64_t offset = bytes_.size();
    const std::uint64_t n = values.size() * sizeof(T);
    append(&n, sizeof n);
    append(values.data(), n);
    return offset;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

struct Cells {
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  void add(std::initializer_list<std::int64_t> ids, std::uint8_t type) {
    connectivity.insert(connectivity.end(), ids);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(type);
  }
};

Cells make_cells(const NodeModel& nodes) {
  constexpr std::uint8_t kLine = 3, kQuad = 9;
  Cells cells;
  for (const auto& g : nodes.groups()) {
    const auto& id = g.nodes;
    if (g.kind == GroupKind::Lattice) {
      // A quad wherever all four corners exist (every grid cell of a full lattice).
      for (long long j = 1; j < g.ny; ++j)
        for (long long i = 1; i < g.nx; ++i) {
          const NodeId a = g.at(i, j), b = g.at(i + 1, j), c = g.at(i + 1, j + 1),
                       d = g.at(i, j + 1);
          if (a >= 0 && b >= 0 && c >= 0 && d >= 0) cells.add({a, b, c, d}, kQuad);
        }
      continue;
    }
    for (std::size_t k = 0; k + 1 < id.size(); ++k) cells.add({id[k], id[k + 1]}, kLine);
    if (g.kind == GroupKind::Ring && id.size() > 2) cells.add({id.back(), id.front()}, kLine);
  }
  return cells;
}

}  // namespace

std::vector<double> node_field(const GeneralizedProblem& problem, const Eigen::VectorXd& x,
                               std::size_t node_count) {
  std::vector<double> field(node_count, 0.0);
  for (std::size_t d = 0; d < problem.dof_node.size(); ++d)
    field[static_cast<std::size_t>(problem.dof_node[d])] = x[static_cast<Eigen::Index>(d)];
  return field;
}

void write_eigenvalues_csv(const ModalResult& result, const std::string& path) {
  auto f = open_file(path);
  f << "mode,eigenvalue,omega,frequency_hz,cluster,multiplicity,residual\n";
  for (std::size_t k = 0; k < result.modes.size(); ++k) {
    const ModeInfo& m = result.modes[k];
    f << fmt::format("{},{:.17g},{:.17g},{:.17g},{},{},{:.3e}\n", k + 1, m.eigenvalue, m.omega,
                     m.frequency_hz, m.cluster, m.multiplicity, m.residual);
  }
}

void write_mode_arrays(const NodeModel& nodes, const GeneralizedProblem& problem,
                       const ModalResult& result, const std::string& dir) {
  write_npy(result.vectors, dir + "/modes.npy");
  const auto n = static_cast<Eigen::Index>(problem.dof_node.size());
  Eigen::MatrixXd rows(n, 3);
  for (Eigen::Index d = 0; d < n; ++d) {
    const NodeId id = problem.dof_node[static_cast<std::size_t>(d)];
    const Node& node = nodes.node(id);
    rows.row(d) << static_cast<double>(id), node.x, node.y;
  }
  write_npy(rows, dir + "/unknowns.npy");
}

void write_modes_vtu(const NodeModel& nodes, const GeneralizedProblem& problem,
                     const ModalResult& result, const std::string& path) {
  std::vector<NamedField> fields;
  for (int k = 0; k < static_cast<int>(result.modes.size()); ++k)
    fields.emplace_back(mode_name(k), node_field(problem, result.vectors.col(k), nodes.size()));
  write_fields_vtu(nodes, fields, path);
}

void write_fields_vtu(const NodeModel& nodes, const std::vector<NamedField>& fields,
                      const std::string& path) {
  AppendedBlocks blocks;
  std::string point_data;
  for (const auto& [name, values] : fields) {
    const auto offset = blocks.add(values);
    point_data += fmt::format(
        "      <DataArray type=\"Float64\" Name=\"{}\" format=\"appended\" offset=\"{}\"/>\n", name,
        offset);
  }
  std::vector<double> xyz;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Node& n = nodes.node(static_cast<NodeId>(i));
    xyz.insert(xyz.end(), {n.x, n.y, 0.0});
  }
  const Cells cells = make_cells(nodes);
  const auto o_pts = blocks.add(xyz);
  const auto o_con = blocks.add(cells.connectivity);
  const auto o_off = blocks.add(cells.offsets);
  const auto o_typ = blocks.add(cells.types);

  auto f = open_file(path, std::ios::out | std::ios::binary);
  f << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n  <UnstructuredGrid>\n"
    << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", nodes.size(),
                   cells.types.size())
    << (fields.empty() ? std::string("    <PointData>\n")
                       : fmt::format("    <PointData Scalars=\"{}\">\n", fields.front().first))
    << point_data << "    </PointData>\n"
    << fmt::format(
           "    <Points>\n      <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
           "format=\"appended\" offset=\"{}\"/>\n    </Points>\n",
           o_pts)
    << "    <Cells>\n"
    << fmt::format(
           "      <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" "
           "offset=\"{}\"/>\n",
           o_con)
    << fmt::format(
           "      <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n",
           o_off)
    << fmt::format(
           "      <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"{}\"/>\n",
           o_typ)
    << "    </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  f.write(blocks.bytes().data(), static_cast<std::streamsize>(blocks.bytes().size()));
  f << "\n  </AppendedData>\n</VTKFile>\n";
}

void write_group_csv(const NodeModel& nodes, const NodeGroup& g, const std::vector<double>& field,
                     const std::string& path) {
  auto f = open_file(path);
  if (g.kind == GroupKind::Lattice) {
    // The grid row by row; a grid point the lattice lacks (a circle's corners) is nan.
    for (long long j = 1; j <= g.ny; ++j)
      for (long long i = 1; i <= g.nx; ++i) {
        const NodeId id = g.at(i, j);
        const double v = id >= 0 ? field[static_cast<std::size_t>(id)] : std::nan("");
        f << fmt::format("{:.10g}{}", v, i < g.nx ? ',' : '\n');
      }
    return;
  }
  f << "index,x,y,value\n";
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = nodes.node(g.nodes[i]);
    f << fmt::format("{},{:.10g},{:.10g},{:.10g}\n", i + 1, n.x, n.y, field[g.nodes[i]]);
  }
}

void write_mode_csvs(const NodeModel& nodes, const GeneralizedProblem& problem,
                     const ModalResult& result, const std::string& dir) {
  for (int k = 0; k < static_cast<int>(result.modes.size()); ++k) {
    const auto field = node_field(problem, result.vectors.col(k), nodes.size());
    for (const auto& g : nodes.groups())
      write_group_csv(nodes, g, field, fmt::format("{}/{}_{}.csv", dir, mode_name(k), g.name));
  }
}

}  // namespace chladni
