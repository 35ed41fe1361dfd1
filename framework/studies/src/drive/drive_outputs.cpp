#include "chladni/drive_outputs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "chladni/explore_page.hpp"
#include "chladni/figure_outputs.hpp"
#include "chladni/figures.hpp"
#include "chladni/output_directory.hpp"
#include "chladni/response_fields.hpp"
#include "chladni/result_writers.hpp"
#include "chladni/run_pipeline.hpp"

namespace chladni {
namespace {

namespace fig = chladni::figures;

std::string index_name(std::size_t k) { return fmt::format("{:03d}", k + 1); }

double phase_degrees(std::complex<double> z) { return std::arg(z) * 180 / std::numbers::pi; }

class DriveWriter {
 public:
  DriveWriter(const DriveRun& run, std::string dir)
      : run_(run), dir_(std::move(dir)), figures_(run.scenario.output.figures != "none") {
    const int size = run.scenario.output.figure_size;
    options_ = {size, size};
    if (auto it = run.system.marks.find("spring"); it != run.system.marks.end())
      springs_.insert(it->second.begin(), it->second.end());
  }

  void write() {
    write_eigenvalues_csv(run_.modal, dir_ + "/eigenvalues.csv");
    if (figures_) std::filesystem::create_directories(dir_ + "/figures");
    fig::GalleryPage page{
        fmt::format("{}: driven response", run_.scenario.name),
        fmt::format("{}; {}; method {}", load_text(), damping_text(), run_.outcome.method),
        {},
        {{"summary.json", "summary.json"}, {"eigenvalues.csv", "eigenvalues.csv"}}};
    if (!run_.outcome.fields.empty()) write_fields(page);
    if (run_.outcome.frf) write_frf(page);
    run_writers();
    if (figures_ && write_explore_page(run_data(), explore_start(), dir_))
      page.links.insert(page.links.begin(),
                        {"explore.html: this drive, interactive", "explore.html"});
    if (figures_) fig::write_gallery_html(page, dir_ + "/index.html");
    std::ofstream(dir_ + "/summary.json") << summary().dump(2) << "\n";
  }

 private:
  const GeneralizedProblem& problem() const { return run_.system.problem; }
  std::size_t node_count() const { return run_.model.nodes.size(); }
  std::vector<double> on_nodes(const Eigen::VectorXd& x) const {
    return node_field(problem(), x, node_count());
  }

  std::string load_text() const {
    if (run_.outcome.base) return run_.outcome.load.where + " (the figures show the total motion)";
    return fmt::format("force {:g} N {}", run_.drive.force, run_.outcome.load.where);
  }

  std::string damping_text() const {
    const auto& d = run_.drive.damping;
    return d.rayleigh
               ? fmt::format("Rayleigh damping C = {:g} M + {:g} K", d.rayleigh->first,
                             d.rayleigh->second)
               : fmt::format("structural damping ζ = {:g} (loss factor {:g})", d.zeta, 2 * d.zeta);
  }

  RunData run_data() const { return {run_.scenario, run_.model, run_.system, run_.modal}; }

  // The page starts where this drive is: its point, first frequency, damping and probes.
  ExploreStart explore_start() const {
    const DriveSpec& d = run_.drive;
    ExploreStart s{"drive", d.damping.zeta, d.force, d.at, d.probes, std::nullopt, d.lattice, ""};
    if (!run_.outcome.fields.empty())
      s.frequency_hz = run_.outcome.fields.front().frequency_hz;
    else if (run_.outcome.frf && !run_.outcome.frf->peaks.empty())
      s.frequency_hz = run_.outcome.frf->peaks.front().frequency_hz;
    if (d.damping.rayleigh)
      s.note = "This drive used Rayleigh damping; the page uses structural damping with ζ = " +
               fmt::format("{:g}.", d.damping.zeta);
    if (!d.at && (d.over || !d.node.empty()))
      s.note += " The drive acted on a node or node set; the page drives one point.";
    if (d.base)
      s.note +=
          " This drive was a base excitation (the supports moving); the page drives the "
          "structure with a point force instead.";
    return s;
  }

  // The scenario's output writers see the modes, as under `chladni run`.
  void run_writers() {
    if (!run_.writers) return;
    const RunData data = run_data();
    for (const auto& [type, writer] : *run_.writers)
      writer_files_.emplace_back(type, writer->write(writer_view(data), dir_));
  }

  void write_fields(fig::GalleryPage& page) {
    const OutputSpec& output = run_.scenario.output;
    std::vector<NamedField> vtu;
    const bool csv = output.writes_mode_csv(node_count());
    if (csv) std::filesystem::create_directories(dir_ + "/response");
    for (std::size_t k = 0; k < run_.outcome.fields.size(); ++k) {
      const DriveField& f = run_.outcome.fields[k];
      // On every node: a base excitation's moving supports carry U (the sand sees the total
      // displacement), the other fixed nodes 0.
      auto re = on_nodes(f.x.real()), im = on_nodes(f.x.imag());
      if (run_.outcome.base)
        for (NodeId id : run_.outcome.base->nodes) re[id] = run_.outcome.base->amplitude;
      const Eigen::Vector2d w = response_shape_weights(f.x, problem().M);
      std::vector<double> amplitude(node_count()), shape(node_count()), phase(node_count());
      for (std::size_t i = 0; i < node_count(); ++i) {
        const std::complex<double> z(re[i], im[i]);
        amplitude[i] = std::abs(z);
        shape[i] = w[0] * re[i] + w[1] * im[i];
        phase[i] = z == 0.0 ? 0.0 : phase_degrees(z);
      }
      const std::string n = index_name(k);
      vtu.insert(vtu.end(), {{"amplitude_" + n, amplitude},
                             {"shape_" + n, shape},
                             {"real_" + n, re},
                             {"imag_" + n, im},
                             {"phase_" + n, phase}});
      for (const auto& g : run_.model.nodes.groups()) {
        if (!csv) break;
        const std::string stem = fmt::format("{}/response/response_{}_{}", dir_, n, g.name);
        write_group_csv(run_.model.nodes, g, amplitude, stem + "_amplitude.csv");
        write_group_csv(run_.model.nodes, g, shape, stem + "_shape.csv");
      }
      if (figures_) page.modes.push_back(field_row(k, amplitude, shape, re, im));
    }
    if (!output.vtk) return;
    write_fields_vtu(run_.model.nodes, vtu, dir_ + "/response.vtu");
    page.links.emplace_back("response.vtu (ParaView)", "response.vtu");
  }

  fig::LatticeField lattice(const NodeGroup& g, const std::vector<double>& field,
                            std::string title) const {
    fig::LatticeField f = lattice_grid_field(run_.model.nodes, g, field, springs_);
    f.title = std::move(title);
    return f;
  }

  // One gallery row: the response (amplitude in seed gray, nodal lines as sand, the motion) beside
  // the figures of the modes of the nearest cluster.
  fig::GalleryMode field_row(std::size_t k, const std::vector<double>& amplitude,
                             const std::vector<double>& shape, const std::vector<double>& re,
                             const std::vector<double>& im) {
    const DriveField& f = run_.outcome.fields[k];
    const ModeInfo& m = run_.modal.modes[f.nearest_mode - 1];
    fig::GalleryMode row{f.nearest_mode, m.eigenvalue,   f.frequency_hz,
                         m.cluster,      m.multiplicity, {}};
    const std::string title = fmt::format("drive at f = {:.4g} Hz", f.frequency_hz);
    for (const auto& g : run_.model.nodes.groups()) {
      if (!drawn_as_sheet(g)) continue;
      const std::string stem = fmt::format("figures/response_{}_{}", index_name(k), g.name);
      fig::render_seed_gray(lattice(g, amplitude, title + " · |x|"), options_,
                            dir_ + "/" + stem + "_gray.png");
      fig::render_sand(lattice(g, shape, title + " · sand"), options_,
                       dir_ + "/" + stem + "_sand.png");
      fig::write_motion_gif(lattice(g, re, ""), lattice(g, im, ""), {},
                            dir_ + "/" + stem + "_motion.gif");
      row.images.insert(row.images.end(), {{"response |x| (seed gray)", stem + "_gray.png"},
                                           {"response (sand)", stem + "_sand.png"},
                                           {"motion Re(x e^{iωt})", stem + "_motion.gif"}});
      if (run_.scenario.output.figures == "all") {
        fig::render_surface(lattice(g, amplitude, title + " · |x|"), options_,
                            dir_ + "/" + stem + "_surface.png");
        row.images.emplace_back("response |x| (surface)", stem + "_surface.png");
      }
      for (int mode : cluster_modes(f.nearest_mode)) add_mode_figures(g, mode, row);
    }
    return row;
  }

  std::vector<int> cluster_modes(int mode) const {
    std::vector<int> out;
    for (int k = 0; k < static_cast<int>(run_.modal.modes.size()); ++k)
      if (run_.modal.modes[k].cluster == run_.modal.modes[mode - 1].cluster) out.push_back(k + 1);
    return out;
  }

  void add_mode_figures(const NodeGroup& g, int mode, fig::GalleryMode& row) {
    const ModeInfo& m = run_.modal.modes[mode - 1];
    const auto field = on_nodes(run_.modal.vectors.col(mode - 1));
    const std::string title =
        fmt::format("mode {} · f = {:.4g} Hz{}", mode, m.frequency_hz,
                    m.multiplicity > 1 ? fmt::format(" · ×{}", m.multiplicity) : "");
    const std::string stem = fmt::format("figures/mode_{:03d}_{}", mode, g.name);
    if (!drawn_.insert(stem).second) {
      row.images.emplace_back(fmt::format("mode {} (sand)", mode), stem + "_sand.png");
      return;
    }
    fig::render_seed_gray(lattice(g, field, title), options_, dir_ + "/" + stem + "_gray.png");
    fig::render_sand(lattice(g, field, title), options_, dir_ + "/" + stem + "_sand.png");
    row.images.emplace_back(fmt::format("mode {} (sand)", mode), stem + "_sand.png");
  }

  void write_frf(fig::GalleryPage& page) {
    const FrfTable& t = *run_.outcome.frf;
    std::ofstream csv(dir_ + "/frf.csv");
    if (!csv) throw std::runtime_error(fmt::format("cannot write '{}/frf.csv'", dir_));
    csv << "point,frequency_hz,amplitude,phase\n";
    for (Eigen::Index k = 0; k < t.values.rows(); ++k)
      for (Eigen::Index p = 0; p < t.values.cols(); ++p)
        csv << fmt::format("{},{:.10g},{:.10g},{:.6g}\n", t.points[p], t.frequencies_hz[k],
                           std::abs(t.values(k, p)), phase_degrees(t.values(k, p)));
    page.links.emplace_back("frf.csv", "frf.csv");
    if (!figures_) return;
    const bool base = run_.outcome.base.has_value();
    fig::LineFigure plot{
        base ? fmt::format("{}: transmissibility, {}", run_.scenario.name, run_.outcome.load.where)
             : fmt::format(
                   "{}: response to {:g} N {}", run_.scenario.name, run_.drive.force,
                   run_.outcome.load.where.substr(0, run_.outcome.load.where.find(" (node"))),
        "frequency [Hz]",
        base ? "transmissibility |w| / U" : "amplitude |x|",
        {},
        {},
        true,
        {}};
    for (Eigen::Index p = 0; p < t.values.cols(); ++p) {
      fig::LineSeries s{t.points[p], t.frequencies_hz, {}};
      for (Eigen::Index k = 0; k < t.values.rows(); ++k) s.y.push_back(std::abs(t.values(k, p)));
      plot.series.push_back(std::move(s));
    }
    for (const FrfPeak& peak : t.peaks)
      if (!peak.modes.empty())
        plot.labels.push_back(
            {peak.frequency_hz, peak.amplitude, fmt::format("{}", fmt::join(peak.modes, "+"))});
    fig::render_line_plot(plot, {options_.width * 3 / 2, options_.height},
                          dir_ + "/figures/frf.png");
    page.links.emplace_back("frequency response (plot)", "figures/frf.png");
  }

  nlohmann::json writers_json() const {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& [type, files] : writer_files_)
      list.push_back({{"type", type}, {"files", files}});
    return list;
  }

  nlohmann::json damping_json() const {
    const auto& d = run_.drive.damping;
    if (d.rayleigh)
      return {{"model", "rayleigh"}, {"rayleigh", {d.rayleigh->first, d.rayleigh->second}}};
    return {{"model", "structural"}, {"zeta", d.zeta}, {"loss_factor", 2 * d.zeta}};
  }

  // Each range frequency with its truncation bound (JSON null: unbounded).
  nlohmann::json frf_json() const {
    if (!run_.outcome.frf) return nullptr;
    const FrfTable& t = *run_.outcome.frf;
    return {{"frequencies_hz", t.frequencies_hz}, {"truncation_bound", t.truncation_bounds}};
  }

  // Where the drive acted: a force, or a base excitation with its supports' motion.
  nlohmann::json drive_json(const nlohmann::json& nodes) const {
    const DriveOutcome& o = run_.outcome;
    if (!o.base) return {{"where", o.load.where}, {"nodes", nodes}, {"force", run_.drive.force}};
    return {{"where", o.load.where},
            {"nodes", nodes},
            {"base_amplitude", o.base->amplitude},
            {"rigid_defect", o.base->rigid_defect},
            {"fields", "total displacement [m]"},
            {"frf", "transmissibility |w|/U; the 'drive' point is the mass-weighted mean"}};
  }

  nlohmann::json summary() const {
    using nlohmann::json;
    const DriveOutcome& o = run_.outcome;
    json nodes = json::array();
    for (NodeId id : o.load.nodes) nodes.push_back(id + 1);
    json fields = json::array();
    for (const auto& f : o.fields)
      fields.push_back({{"frequency_hz", f.frequency_hz},
                        {"nearest_mode", f.nearest_mode},
                        {"truncation_bound", f.truncation_bound},
                        {"max_amplitude", f.x.cwiseAbs().maxCoeff()}});
    json peaks = json::array();
    if (o.frf)
      for (const auto& p : o.frf->peaks)
        peaks.push_back(
            {{"frequency_hz", p.frequency_hz}, {"amplitude", p.amplitude}, {"modes", p.modes}});
    return json{{"chladni_version", CHLADNI_VERSION},
                {"scenario",
                 {{"file", run_.scenario.file},
                  {"name", run_.scenario.name},
                  {"content_hash", run_.scenario.content_hash}}},
                {"drive", drive_json(nodes)},
                {"damping", damping_json()},
                {"method", o.method},
                {"method_reason", o.method_reason},
                {"residual_correction", o.method == "modal" && run_.drive.residual_correction},
                {"modes", run_.modal.modes.size()},
                {"basis", run_.modal.basis},
                {"fields", fields},
                {"frf_points", o.frf ? json(o.frf->points) : json::array()},
                {"frf", frf_json()},
                {"peaks", peaks},
                {"writers", writers_json()},
                {"notes", o.notes}};
  }

  const DriveRun& run_;
  std::string dir_;
  bool figures_;
  fig::FigureOptions options_;
  std::set<NodeId> springs_;
  std::set<std::string> drawn_;
  std::vector<std::pair<std::string, std::vector<std::string>>> writer_files_;
};

}  // namespace

DriveWriters make_drive_writers(const Scenario& scenario, const Registry& registry) {
  DriveWriters writers;
  for (const WriterSpec& w : scenario.output.writers)
    writers.emplace_back(w.type, registry.writer(w.type).factory(w.params));
  return writers;
}

void write_drive_outputs(const DriveRun& run, const std::string& out_dir) {
  OutputDirectory dir(out_dir);
  DriveWriter(run, dir.staging().string()).write();
  dir.commit();
}

}  // namespace chladni
