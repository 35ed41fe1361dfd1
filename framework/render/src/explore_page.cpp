// explore.html and its data file explore-data.js (docs/explore.md describes the layout).
#include "chladni/explore_page.hpp"

#include <fmt/format.h>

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

const NodeGroup* find_lattice(const NodeModel& nodes, const std::string& name) {
  for (const auto& g : nodes.groups())
    if (g.kind == GroupKind::Lattice && (name.empty() || g.name == name)) return &g;
  return nullptr;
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
      : run_(run), g_(g), start_(start), s_(sampling_of(g)) {}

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
  bool fixed(NodeId id) const {
    return run_.system.problem.node_dof[static_cast<std::size_t>(id)] < 0;
  }

  // Per sample: 0 no node (outside a lattice that is not a rectangle), 1 free, 2 fixed.
  std::vector<float> mask() const {
    std::vector<float> m;
    m.reserve(static_cast<std::size_t>(s_.sx * s_.sy));
    for (long long b = 0; b < s_.sy; ++b)
      for (long long a = 0; a < s_.sx; ++a) {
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

  json header() const {
    json probes = json::array();
    for (const auto& p : start_.probes) probes.push_back({p.first, p.second});
    return {
        {"format", "chladni-explore-1"},
        {"scenario", run_.scenario.name},
        {"description", run_.scenario.description},
        {"kind", start_.kind},
        {"lattice", {{"name", g_.name}, {"nx", g_.nx}, {"ny", g_.ny}, {"spacing", g_.spacing}}},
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
        {"drive", {{"at", pairs(start_.at)}, {"frequency_hz", start_.frequency_hz.value_or(0)}}},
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
};

}  // namespace

bool write_explore_page(const RunData& run, const ExploreStart& start, const std::string& dir) {
  const NodeGroup* g = find_lattice(run.model.nodes, start.lattice);
  if (!g || g->nodes.empty() || run.modal.modes.empty()) return false;
  ExploreWriter(run, *g, start).write(dir);
  return true;
}

const std::string& sweep_slider_script() { return explore_assets::sweep_slider_js(); }

}  // namespace chladni
