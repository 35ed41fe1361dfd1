#include "chladni/sweep_outputs.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace chladni {
namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = fmt::format("{}.tmp-{}", path, ::getpid());
  {
    std::ofstream out(temporary, std::ios::binary);
    out << content;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(temporary, ec);
      throw std::runtime_error(fmt::format("cannot write '{}'", path));
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot write '{}': {}", path, ec.message()));
}

void write_sweep_csv(const SweepPlan& plan, const SweepTracks& tracks, const std::string& dir) {
  std::string csv = "point";
  for (const auto& a : plan.spec.axes) csv.append(",").append(a.name);
  csv += fmt::format(",{},{}\n", kSweepModeColumns, kSweepExtraColumns);
  for (const SweepModeRow& r : tracks.rows) {
    const SweepPlanPoint& p = plan.points[r.point - 1];
    csv += fmt::format("{}", r.point);
    for (double v : p.point.values) csv.append(",").append(exact_text(v));
    const int parent_point = p.point.parent >= 0 ? p.point.parent + 1 : 0;
    csv += fmt::format(",{},{:.17g},{:.17g},{},{},{},{},{},{},{}\n", r.mode, r.eigenvalue,
                       r.frequency_hz, r.cluster, r.multiplicity, r.track,
                       std::isnan(r.match.mac) ? "" : fmt::format("{:.6f}", r.match.mac),
                       match_name(r.match.kind), parent_point ? std::to_string(parent_point) : "",
                       r.match.parent_mode >= 0 ? std::to_string(r.match.parent_mode + 1) : "");
  }
  write_file_atomically(dir + "/sweep.csv", csv);
}

namespace {

nlohmann::json axes_json(const SweepSpec& spec) {
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : spec.axes)
    axes.push_back({{"name", a.name}, {"values", a.values}, {"log_spaced", a.log_spaced}});
  return axes;
}

nlohmann::json points_json(const SweepPlan& plan, const SweepRunOutcome& run) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : plan.points) {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t a = 0; a < plan.spec.axes.size(); ++a)
      values[plan.spec.axes[a].name] = p.point.values[a];
    nlohmann::json entry{{"point", p.point.index + 1},
                         {"values", values},
                         {"dir", p.dir},
                         {"parent", p.point.parent + 1}};
    if (static_cast<std::size_t>(p.point.index) < run.points.size()) {
      const PointRun& r = run.points[p.point.index];
      if (!r.resumed && !r.computed && r.error.empty()) {  // another MPI process's point
        points.push_back(entry);
        continue;
      }
      entry["resumed"] = r.resumed;
      if (r.computed) entry["seconds"] = r.seconds, entry["reused"] = r.reused;
      if (!r.error.empty()) entry["error"] = r.error;
    }
    points.push_back(entry);
  }
  return points;
}

}  // namespace

void write_sweep_json(const SweepPlan& plan, const SweepRunOutcome& run, const SweepTracks* tracks,
                      bool complete, const std::string& dir) {
  nlohmann::json j{{"chladni_version", CHLADNI_VERSION},
                   {"scenario", {{"file", plan.scenario_file}, {"name", plan.scenario_name}}},
                   {"combine", plan.spec.combine == SweepCombine::Zip ? "zip" : "grid"},
                   {"axes", axes_json(plan.spec)},
                   {"low_mac", plan.spec.low_mac},
                   {"complete", complete},
                   {"computed", run.computed},
                   {"resumed", run.resumed},
                   {"failed", run.failed},
                   {"not_converged", run.not_converged},
                   {"seconds", run.seconds},
                   {"points", points_json(plan, run)}};
  if (tracks)
    j["tracking"] = {{"tracks", tracks->tracks},
                     {"low_matches", tracks->low_matches},
                     {"new_tracks", tracks->new_tracks}};
  write_file_atomically(dir + "/sweep.json", j.dump(2) + "\n");
}

}  // namespace chladni
