// explore.html and its data file explore-data.js (docs/explore.md describes the layout).
#include "chladni/explore_page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "chladni/figures.hpp"
#include "chladni/result_writers.hpp"
#include "explore_assets.hpp"

namespace chladni {
namespace {

using nlohmann::json;

// Every s-th node of a lattice side, from node 1: the page's samples are exact node values.
struct Sampling {
  long long stride = 1, sx = 0, sy = 0;
  long long i(long long a) const { return 1 + a * stride; }  // 1-based lattice column of sample a
  long long j(long long b) const { return 1 + b * stride; }
};

Sampling sampling_of(const NodeGroup& g) {
  Sampling s;
  const long long longest = std::max(g.nx, g.ny);
  s.stride = std::max(1LL, (longest - 1 + kExploreSamples - 2) / (kExploreSamples - 1));
  s.sx = (g.nx - 1) / s.stride + 1;
  s.sy = (g.ny - 1) / s.stride + 1;
  return s;
}

// The lattice or the mesh the page shows: the named one, or the first of either.
const NodeGroup* find_sheet(const NodeModel& nodes, const std::string& name) {
  for (const auto& g : nodes.groups())
    if ((g.kind == GroupKind::Lattice || g.surface) && (name.empty() || g.name == name)) return &g;
  return nullptr;
}

// A mesh seen through a square grid of kExploreSamples points on its longer side: each sample
// lies in one triangle (or none) and takes the linear field there, so a click drives the point
// with the load shared over that triangle's corners, as `chladni drive --at x,y` does.
struct MeshSamples {
  struct At {
    std::array<NodeId, 3> corners{-1, -1, -1};
    std::array<double, 3> weights{};
  };
  double x0 = 0, y0 = 0, step = 1;
  long long sx = 1, sy = 1;
  std::vector<At> at;  // [b * sx + a]; corners[0] < 0 outside the mesh
};

MeshSamples mesh_samples(const NodeModel& nodes, const NodeGroup& g) {
  MeshSamples m;
  double x1 = -INFINITY, y1 = -INFINITY;
  m.x0 = m.y0 = INFINITY;
  for (NodeId id : g.nodes) {
    const Node& n = nodes.node(id);
    m.x0 = std::min(m.x0, n.x), m.y0 = std::min(m.y0, n.y);
    x1 = std::max(x1, n.x), y1 = std::max(y1, n.y);
  }
  m.step = std::max(x1 - m.x0, y1 - m.y0) / static_cast<double>(kExploreSamples - 1);
  if (!(m.step > 0)) m.step = 1;
  m.sx = static_cast<long long>(std::ceil((x1 - m.x0) / m.step)) + 1;
  m.sy = static_cast<long long>(std::ceil((y1 - m.y0) / m.step)) + 1;
  m.at.assign(static_cast<std::size_t>(m.sx * m.sy), {});
  for (const auto& t : g.surface->triangles) {
    const Node &a = nodes.node(t[0]), &b = nodes.node(t[1]), &c = nodes.node(t[2]);
    const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (det == 0) continue;
    const auto lo = [&](double v, double o) {
      return std::max(0LL, static_cast<long long>(std::floor((v - o) / m.step)));
    };
    const auto hi = [&](double v, double o, long long n) {
      return std::min(n - 1, static_cast<long long>(std::ceil((v - o) / m.step)));
    };
    for (long long j = lo(std::min({a.y, b.y, c.y}), m.y0);
         j <= hi(std::max({a.y, b.y, c.y}), m.y0, m.sy); ++j)
      for (long long i = lo(std::min({a.x, b.x, c.x}), m.x0);
           i <= hi(std::max({a.x, b.x, c.x}), m.x0, m.sx); ++i) {
        const double x = m.x0 + static_cast<double>(i) * m.step;
        const double y = m.y0 + static_cast<double>(j) * m.step;
        const double wb = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / det;
        const double wc = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / det;
        const double wa = 1 - wb - wc;
        if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
        m.at[static_cast<std::size_t>(j * m.sx + i)] = {t, {wa, wb, wc}};
      }
  }
  return m;
}

std::string base64(const std::vector<float>& values) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes(values.size() * sizeof(float));
  std::memcpy(bytes.data(), values.data(), bytes.size());  // little-endian on every target built
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t k = 0; k < bytes.size(); k += 3) {
    const std::uint32_t b0 = bytes[k], b1 = k + 1 < bytes.size() ? bytes[k + 1] : 0,
                        b2 = k + 2 < bytes.size() ? bytes[k + 2] : 0;
    const std::uint32_t triple = (b0 << 16) | (b1 << 8) | b2;
    out += kDigits[(triple >> 18) & 63];
    out += kDigits[(triple >> 12) & 63];
    out += k + 1 < bytes.size() ? kDigits[(triple >> 6) & 63] : '=';
    out += k + 2 < bytes.size() ? kDigits[triple & 63] : '=';
  }
  return out;
}

class ExploreWriter {
 public:
  ExploreWriter(const RunData& run, const NodeGroup& g, const ExploreStart& start)
      : run_(run), g_(g), start_(start) {
    if (g.surface) {
      mesh_ = mesh_samples(run.model.nodes, g);
      s_ = {1, mesh_.sx, mesh_.sy};
    } else {
      s_ = sampling_of(g);
    }
  }

  void write(const std::string& dir) const {
    std::vector<float> data = mask();
    append_masses(data);
    const std::size_t modes = run_.modal.modes.size();
    for (std::size_t k = 0; k < modes; ++k) append_mode(k, data);
    const std::string js = fmt::format(
        "// chladni explore data: header, then base64 float32 (docs/explore.md)\n"
        "window.CHLADNI_EXPLORE = {{\"header\": {},\n\"data\": \"{}\"}};\n",
        header().dump(), base64(data));
    write_text(dir + "/explore-data.js", js);
    write_text(dir + "/explore.html", page());
  }

 private:
  NodeId node_at(long long a, long long b) const { return g_.at(s_.i(a), s_.j(b)); }
  const MeshSamples::At& sample(long long a, long long b) const {
    return mesh_.at[static_cast<std::size_t>(b * mesh_.sx + a)];
  }
  bool fixed(NodeId id) const {
    return run_.system.problem.node_dof[static_cast<std::size_t>(id)] < 0;
  }

  // Per sample: 0 no node (outside a lattice that is not a rectangle), 1 free, 2 fixed.
  std::vector<float> mask() const {
    std::vector<float> m;
    m.reserve(static_cast<std::size_t>(s_.sx * s_.sy));
    for (long long b = 0; b < s_.sy; ++b)
      for (long long a = 0; a < s_.sx; ++a) {
        if (g_.surface) {  // a sample is fixed where its nearest corner is
          const auto& at = sample(a, b);
          const auto k =
              std::max_element(at.weights.begin(), at.weights.end()) - at.weights.begin();
          m.push_back(at.corners[0] < 0                                ? 0.0f
                      : fixed(at.corners[static_cast<std::size_t>(k)]) ? 2.0f
                                                                       : 1.0f);
          continue;
        }
        const NodeId id = node_at(a, b);
        m.push_back(id < 0 ? 0.0f : fixed(id) ? 2.0f : 1.0f);
      }
    return m;
  }

  // The lumped mass of each sample's unknown, for the page's truncation bound (as chladni drive's,
  // which needs fᵀM⁻¹f); all zero when M is not diagonal, and the page then shows no bound.
  void append_masses(std::vector<float>& out) const {
    const SparseMatrix& M = run_.system.problem.M;
    const Eigen::VectorXd d = M.diagonal();
    bool lumped = true;
    for (Eigen::Index c = 0; c < M.outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(M, c); it; ++it)
        lumped = lumped && (it.row() == it.col() || it.value() == 0.0);
    for (long long b = 0; b < s_.sy; ++b)
      for (long long a = 0; a < s_.sx; ++a) {
        if (g_.surface) {  // a sample is no node: no lumped mass of its own, so no bound
          out.push_back(0.0f);
          continue;
        }
        const NodeId id = node_at(a, b);
        const long long dof =
            id < 0 ? -1 : run_.system.problem.node_dof[static_cast<std::size_t>(id)];
        out.push_back(lumped && dof >= 0 ? static_cast<float>(d[dof]) : 0.0f);
      }
  }

  // Mode k, mass-normalised (φᵀMφ = 1) as the solver returns it, at the samples (0 where fixed).
  void append_mode(std::size_t k, std::vector<float>& out) const {
    const auto field =
        node_field(run_.system.problem, run_.modal.vectors.col(static_cast<Eigen::Index>(k)),
                   run_.model.nodes.size());
    for (long long b = 0; b < s_.sy; ++b)
      for (long long a = 0; a < s_.sx; ++a) {
        if (g_.surface) {
          const auto& at = sample(a, b);
          double v = 0;
          for (int c = 0; c < 3 && at.corners[0] >= 0; ++c)
            v += at.weights[c] * field[static_cast<std::size_t>(at.corners[c])];
          out.push_back(static_cast<float>(v));
          continue;
        }
        const NodeId id = node_at(a, b);
        out.push_back(id < 0 ? 0.0f : static_cast<float>(field[static_cast<std::size_t>(id)]));
      }
  }

  // Each marked node of the lattice ("spring", "wire", …) as fractions of width and height.
  json marks() const {
    json out = json::object();
    const double w = static_cast<double>(std::max(1LL, g_.nx - 1));
    const double h = static_cast<double>(std::max(1LL, g_.ny - 1));
    for (const auto& [tag, ids] : run_.system.marks) {
      json list = json::array();
      for (NodeId id : ids) {
        const Node& n = run_.model.nodes.node(id);
        if (n.group != run_.model.nodes.node(g_.nodes.front()).group) continue;
        if (g_.surface) {
          list.push_back(fraction_of(n.x, n.y));
          continue;
        }
        list.push_back({static_cast<double>(n.i - 1) / w, static_cast<double>(n.j - 1) / h});
      }
      if (!list.empty()) out[tag] = list;
    }
    return out;
  }

  json modes() const {
    json list = json::array();
    for (std::size_t k = 0; k < run_.modal.modes.size(); ++k) {
      const ModeInfo& m = run_.modal.modes[k];
      // A band's modes keep their numbers in the whole spectrum.
      list.push_back({{"mode", run_.modal.solver.first_index + static_cast<long long>(k) + 1},
                      {"eigenvalue", m.eigenvalue},
                      {"frequency_hz", m.frequency_hz},
                      {"cluster", m.cluster},
                      {"multiplicity", m.multiplicity},
                      {"zero_mode", m.zero_mode}});
    }
    return list;
  }

  json pairs(const std::optional<std::pair<double, double>>& p) const {
    return p ? json::array({p->first, p->second}) : json(nullptr);
  }

  // The page works in fractions of its sample grid; on a mesh the drive point is x, y.
  json drive_at() const {
    if (!g_.surface || !start_.at) return pairs(start_.at);
    return fraction_of(start_.at->first, start_.at->second);
  }
  json fraction_of(double x, double y) const {
    const auto fraction = [](double v, double o, double step, long long n) {
      return n > 1 ? std::clamp((v - o) / (step * static_cast<double>(n - 1)), 0.0, 1.0) : 0.0;
    };
    return json::array(
        {fraction(x, mesh_.x0, mesh_.step, mesh_.sx), fraction(y, mesh_.y0, mesh_.step, mesh_.sy)});
  }
  // A mesh shows as the grid of its samples (the page's "lattice"), with kind "mesh".
  json lattice_json() const {
    if (!g_.surface)
      return {{"name", g_.name}, {"nx", g_.nx}, {"ny", g_.ny}, {"spacing", g_.spacing}};
    return {{"name", g_.name}, {"kind", "mesh"},        {"nx", mesh_.sx},
            {"ny", mesh_.sy},  {"spacing", mesh_.step}, {"origin", {mesh_.x0, mesh_.y0}}};
  }

  json header() const {
    json probes = json::array();
    for (const auto& p : start_.probes) probes.push_back({p.first, p.second});
    return {{"format", "chladni-explore-1"},
            {"scenario", run_.scenario.name},
            {"description", run_.scenario.description},
            {"kind", start_.kind},
            {"lattice", lattice_json()},
            {"sampling", {{"stride", s_.stride}, {"sx", s_.sx}, {"sy", s_.sy}}},
            {"layout",
             "float32 little-endian: mask[sy][sx] (0 none, 1 free, 2 fixed), mass[sy][sx] "
             "(lumped, 0 if fixed), then per mode phi[sy][sx]; rows from the bottom; "
             "phi mass-normalised"},
            {"modes", modes()},
            {"basis", run_.modal.basis},
            {"damping",
             {{"model", "structural"}, {"zeta", start_.zeta}, {"loss_factor", 2 * start_.zeta}}},
            {"force", start_.force},
            {"drive", {{"at", drive_at()}, {"frequency_hz", start_.frequency_hz.value_or(0)}}},
            {"probes", probes},
            {"marks", marks()},
            {"note", start_.note}};
  }

  std::string page() const {
    std::string html = explore_assets::explore_html();
    // Every occurrence of a key; the values never contain one.
    const auto replace = [&html](const std::string& key, const std::string& value) {
      if (html.find(key) == std::string::npos) throw std::logic_error("explore.html lacks " + key);
      for (auto at = html.find(key); at != std::string::npos;
           at = html.find(key, at + value.size()))
        html.replace(at, key.size(), value);
    };
    replace("@TITLE@", figures::html_escape(run_.scenario.name));
    replace("/*@SCRIPT@*/", explore_assets::explore_js());
    return html;
  }

  static void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", path));
  }

  const RunData& run_;
  const NodeGroup& g_;
  const ExploreStart& start_;
  Sampling s_;
  MeshSamples mesh_;  // a mesh's samples; empty for a lattice
};

}  // namespace

bool write_explore_page(const RunData& run, const ExploreStart& start, const std::string& dir) {
  const NodeGroup* g = find_sheet(run.model.nodes, start.lattice);
  if (!g || g->nodes.empty() || run.modal.modes.empty()) return false;
  ExploreWriter(run, *g, start).write(dir);
  return true;
}

const std::string& sweep_slider_script() { return explore_assets::sweep_slider_js(); }

}  // namespace chladni
