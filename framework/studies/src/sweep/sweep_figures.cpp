// The sweep's pictures: frequency against each swept parameter with one curve per track, the
// MAC matrix of every tracking step as a heat map, and an index.html that links them and every
// point's own gallery.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "chladni/explore_page.hpp"
#include "chladni/figures.hpp"
#include "chladni/sweep_outputs.hpp"

namespace chladni {
namespace fs = std::filesystem;
namespace fig = chladni::figures;
namespace {

/// More slices of one parameter than this are left out of the pictures (sweep.csv has them all).
constexpr std::size_t kMaxSlices = 12;
/// Legends with more curves than this are unreadable.
constexpr int kMaxLegend = 10;

// The rows of one point (0-based index).
struct PointRows {
  const SweepModeRow *begin_, *end_;
  const SweepModeRow* begin() const { return begin_; }
  const SweepModeRow* end() const { return end_; }
};
PointRows rows_of(const SweepTracks& tracks, int point) {
  const SweepModeRow* base = tracks.rows.data();
  return {base + tracks.first_row[point], base + tracks.first_row[point + 1]};
}

std::string escape(const std::string& text) { return fig::html_escape(text); }

std::string file_safe(std::string text) {
  for (char& c : text)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
  return text;
}

bool log_axis(const SweepAxis& axis) {
  const auto [lo, hi] = std::minmax_element(axis.values.begin(), axis.values.end());
  return axis.log_spaced || (*lo > 0 && *hi / *lo >= 100);
}

// The points of one slice along `axis`: the other parameters held at one combination.
std::map<std::vector<double>, std::vector<int>> slices(const SweepPlan& plan, std::size_t axis) {
  std::map<std::vector<double>, std::vector<int>> groups;
  for (const auto& p : plan.points) {
    std::vector<double> others;
    if (plan.spec.combine == SweepCombine::Grid)
      for (std::size_t a = 0; a < p.point.values.size(); ++a)
        if (a != axis) others.push_back(p.point.values[a]);
    groups[others].push_back(p.point.index);
  }
  return groups;
}

std::string slice_label(const SweepPlan& plan, std::size_t axis,
                        const std::vector<double>& others) {
  std::string label;
  std::size_t k = 0;
  for (std::size_t a = 0; a < plan.spec.axes.size() && k < others.size(); ++a)
    if (a != axis)
      label += fmt::format("{}{}={}", label.empty() ? "" : ", ", plan.spec.axes[a].name,
                           exact_text(others[k++]));
  return label;
}

fig::LineFigure frequency_plot(const SweepPlan& plan, const SweepTracks& tracks, std::size_t axis,
                               const std::vector<int>& points, const std::string& slice) {
  std::map<int, fig::LineSeries> curves;
  for (int p : points)
    for (const auto& r : rows_of(tracks, p)) {
      auto& c = curves[r.track];
      c.x.push_back(plan.points[p].point.values[axis]);
      c.y.push_back(r.frequency_hz);
    }
  fig::LineFigure f;
  const std::string& name = plan.spec.axes[axis].name;
  f.title = fmt::format("frequency against {}{}", name, slice.empty() ? "" : " (" + slice + ")");
  f.xlabel = name;
  f.ylabel = "frequency [Hz]";
  f.log_x = log_axis(plan.spec.axes[axis]);
  f.markers = true;
  const bool legend = static_cast<int>(curves.size()) <= kMaxLegend;
  for (auto& [track, c] : curves) {
    c.label = legend ? fmt::format("track {}", track) : "";
    f.series.push_back(std::move(c));
  }
  return f;
}

struct Image {
  std::string caption, file;
};

std::vector<Image> frequency_figures(const SweepPlan& plan, const SweepTracks& tracks,
                                     const std::string& dir, int size) {
  std::vector<Image> images;
  for (std::size_t axis = 0; axis < plan.spec.axes.size(); ++axis) {
    std::size_t drawn = 0;
    for (const auto& [others, points] : slices(plan, axis)) {
      if (points.size() < 2 || drawn++ >= kMaxSlices) continue;
      const std::string slice = slice_label(plan, axis, others);
      const std::string file =
          fmt::format("figures/frequency_vs_{}{}.png", file_safe(plan.spec.axes[axis].name),
                      slice.empty() ? "" : "__" + file_safe(slice));
      fig::render_line_plot(frequency_plot(plan, tracks, axis, points, slice), {size, size * 3 / 4},
                            dir + "/" + file);
      images.push_back({fmt::format("f against {}{}", plan.spec.axes[axis].name,
                                    slice.empty() ? "" : " · " + slice),
                        file});
    }
  }
  return images;
}

std::vector<Image> mac_figures(const SweepPlan& plan, const SweepTracks& tracks,
                               const std::string& dir, int size) {
  std::vector<Image> images;
  for (const auto& p : plan.points) {
    const Eigen::MatrixXd& mac = tracks.mac[p.point.index];
    if (mac.size() == 0) continue;
    fig::HeatMap map;
    map.title = fmt::format("MAC: point {} → point {}", p.point.parent + 1, p.point.index + 1);
    map.ylabel = fmt::format("modes at point {}", p.point.parent + 1);
    map.xlabel = fmt::format("modes at point {} ({})", p.point.index + 1, p.label);
    map.rows = mac.rows();
    map.cols = mac.cols();
    for (Eigen::Index i = 0; i < mac.rows(); ++i)
      for (Eigen::Index j = 0; j < mac.cols(); ++j) map.values.push_back(mac(i, j));
    for (const auto& r : rows_of(tracks, p.point.index))
      if (r.match.parent_mode >= 0) map.marked.emplace_back(r.match.parent_mode, r.mode - 1);
    const std::string file = fmt::format("figures/mac_point_{:04}.png", p.point.index + 1);
    fig::render_heat_map(map, {size, size}, dir + "/" + file);
    images.push_back({fmt::format("point {} → {}", p.point.parent + 1, p.point.index + 1), file});
  }
  return images;
}

std::string points_table(const SweepPlan& plan, const SweepTracks& tracks, const std::string& dir) {
  std::ostringstream h;
  h << "<table><tr><th>point</th>";
  for (const auto& a : plan.spec.axes) h << "<th>" << escape(a.name) << "</th>";
  h << "<th>f₁ [Hz]</th><th>low / new matches</th><th>results</th></tr>\n";
  for (const auto& p : plan.points) {
    h << "<tr><td>" << p.point.index + 1 << "</td>";
    for (double v : p.point.values) h << "<td class=\"num\">" << escape(exact_text(v)) << "</td>";
    double f1 = 0;
    int low = 0, fresh = 0;
    for (const auto& r : rows_of(tracks, p.point.index)) {
      if (r.mode == 1) f1 = r.frequency_hz;
      low += r.match.kind == MatchKind::Low;
      fresh += r.match.kind == MatchKind::New;
    }
    h << fmt::format("<td class=\"num\">{:.6g}</td><td class=\"num\">{} / {}</td><td>", f1, low,
                     fresh);
    const bool gallery = fs::exists(fs::path(dir) / p.dir / "index.html");
    if (gallery) h << "<a href=\"" << escape(p.dir) << "/index.html\">gallery</a> · ";
    h << "<a href=\"" << escape(p.dir) << "/eigenvalues.csv\">eigenvalues.csv</a></td></tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

std::string image_grid(const std::vector<Image>& images) {
  std::ostringstream h;
  h << "<div class=\"grid\">";
  for (const auto& i : images)
    h << "<figure><a href=\"" << escape(i.file) << "\"><img src=\"" << escape(i.file)
      << "\" loading=\"lazy\"></a><figcaption>" << escape(i.caption) << "</figcaption></figure>";
  h << "</div>\n";
  return h.str();
}

// A point's sand figure of mode {mode} ("points/…/figures/mode_{mode}_sheet_sand.png"), from the
// files its run wrote; "" when it drew none (figures: none).
std::string figure_pattern(const std::string& dir, const std::string& point_dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / point_dir / "figures", ec)) {
    const std::string name = e.path().filename().string();
    const std::string head = "mode_001_", tail = "_sand.png";
    if (name.size() > head.size() + tail.size() && name.starts_with(head) && name.ends_with(tail))
      return fmt::format("{}/figures/mode_{{mode}}_{}", point_dir, name.substr(head.size()));
  }
  return "";
}

// The slider's data: axes, and per point its values, folder, figure and (frequency, track) of
// each mode.
std::string slider_data(const SweepPlan& plan, const SweepTracks& tracks, const std::string& dir) {
  using nlohmann::json;
  json axes = json::array(), points = json::array();
  for (const auto& a : plan.spec.axes) axes.push_back({{"name", a.name}, {"values", a.values}});
  for (const auto& p : plan.points) {
    json modes = json::array();
    for (const auto& r : rows_of(tracks, p.point.index)) modes.push_back({r.frequency_hz, r.track});
    points.push_back({{"point", p.point.index + 1},
                      {"values", p.point.values},
                      {"dir", p.dir},
                      {"figure", figure_pattern(dir, p.dir)},
                      {"modes", modes}});
  }
  const json data{{"combine", plan.spec.combine == SweepCombine::Zip ? "zip" : "grid"},
                  {"axes", axes},
                  {"points", points}};
  std::string text = data.dump();
  // "</" would end the <script> element early.
  for (auto at = text.find("</"); at != std::string::npos; at = text.find("</", at + 2))
    text.replace(at, 2, "<\\/");
  return text;
}

std::string slider_section(const SweepPlan& plan, const SweepTracks& tracks,
                           const std::string& dir) {
  std::ostringstream h;
  h << "<h2>Points, by slider</h2>\n<p>One slider per swept parameter"
    << (plan.spec.combine == SweepCombine::Zip ? " (a zip: one slider over the points)" : "")
    << "; the point's figure and the frequency-against-parameter plot follow. Mode "
    << "<select id=\"sweep-mode\"></select></p>\n<div id=\"sweep-sliders\"></div>\n"
    << "<p id=\"sweep-point\"></p>\n<div class=\"grid\"><img id=\"sweep-figure\" alt=\"the point's "
    << "sand figure\" style=\"width:420px\"><canvas id=\"sweep-plot\" width=\"560\" "
    << "height=\"420\"></canvas></div>\n"
    << "<script type=\"application/json\" id=\"sweep-data\">" << slider_data(plan, tracks, dir)
    << "</script>\n<script>\n"
    << sweep_slider_script() << "</script>\n";
  return h.str();
}

void write_index(const SweepPlan& plan, const SweepTracks& tracks, const std::string& dir,
                 const std::vector<Image>& frequency, const std::vector<Image>& mac) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>sweep: "
    << escape(plan.scenario_name) << "</title><style>"
    << "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
    << "td,th{border:1px solid #ccc;padding:2px 8px}.num{text-align:right}"
    << ".grid{display:flex;flex-wrap:wrap;gap:12px}figure{margin:0}img{width:320px}"
    << "</style></head><body data-state=\"loading\">\n";
  h << "<h1>sweep of " << escape(plan.scenario_name) << "</h1>\n<p>" << plan.points.size()
    << " points (" << (plan.spec.combine == SweepCombine::Zip ? "zip" : "grid") << "), "
    << tracks.tracks << " tracks, " << tracks.low_matches << " low-confidence matches (MAC &lt; "
    << plan.spec.low_mac << "), " << tracks.new_tracks
    << " modes entering the window. Data: <a href=\"sweep.csv\">sweep.csv</a> · "
    << "<a href=\"sweep.json\">sweep.json</a></p>\n";
  h << slider_section(plan, tracks, dir);
  h << "<h2>Frequencies</h2>\n" << image_grid(frequency);
  h << "<h2>Points</h2>\n" << points_table(plan, tracks, dir);
  h << "<h2>MAC between neighbouring points</h2>\n<p>Rows: the parent point's modes; columns: "
       "the point's; outlined: the assignment.</p>\n"
    << image_grid(mac) << "</body></html>\n";
  write_file_atomically(dir + "/index.html", h.str());
}

}  // namespace

int write_sweep_figures(const SweepPlan& plan, const SweepTracks& tracks, const std::string& dir,
                        int figure_size) {
  fs::create_directories(fs::path(dir) / "figures");
  const auto frequency = frequency_figures(plan, tracks, dir, figure_size);
  const auto mac = mac_figures(plan, tracks, dir, std::min(figure_size, 480));
  write_index(plan, tracks, dir, frequency, mac);
  return static_cast<int>(frequency.size() + mac.size());
}

}  // namespace chladni
