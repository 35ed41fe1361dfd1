#include "chladni/sweep_tracks.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "chladni/npy_matrix.hpp"
#include "chladni/sweep_runner.hpp"

namespace chladni {
namespace fs = std::filesystem;
namespace {

struct PointModes {
  TrackedModes modes;
  std::vector<SweepModeRow> rows;  // eigenvalues, clusters; tracks filled later
};

PointModes read_point(const SweepPlanPoint& p, const fs::path& dir) {
  PointModes out;
  const fs::path summary_path = dir / "summary.json";
  std::ifstream in(summary_path);
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("'{}': {}", summary_path.string(), e.what()));
  }
  for (const auto& m : summary.at("modes")) {
    SweepModeRow row;
    row.point = p.point.index + 1;
    row.mode = m.at("mode").get<int>();
    row.eigenvalue = m.at("eigenvalue").get<double>();
    row.frequency_hz = m.at("frequency_hz").get<double>();
    row.cluster = m.at("cluster").get<int>();
    row.multiplicity = m.at("multiplicity").get<int>();
    out.modes.cluster.push_back(row.cluster);
    out.rows.push_back(row);
  }
  out.modes.X = read_npy((dir / kPointModesFile).string());
  out.modes.MX = read_npy((dir / kPointMassModesFile).string());
  if (out.modes.X.cols() != static_cast<Eigen::Index>(out.rows.size()) ||
      out.modes.MX.rows() != out.modes.X.rows() || out.modes.MX.cols() != out.modes.X.cols())
    throw std::runtime_error(
        fmt::format("'{}': the mode files do not match summary.json", dir.string()));
  return out;
}

// The last point that tracks from each point, so its modes can be dropped after that.
std::vector<int> last_child(const SweepPlan& plan) {
  std::vector<int> last(plan.points.size(), -1);
  for (const auto& p : plan.points)
    if (p.point.parent >= 0) last[p.point.parent] = p.point.index;
  return last;
}

}  // namespace

SweepTracks track_sweep(const SweepPlan& plan, const std::string& out_dir) {
  SweepTracks result;
  result.mac.resize(plan.points.size());
  const std::vector<int> last = last_child(plan);
  std::map<int, PointModes> kept;             // points whose children are still to come
  std::map<int, std::vector<int>> tracks_of;  // point -> track id per mode
  for (const auto& p : plan.points) {
    result.first_row.push_back(result.rows.size());
    PointModes here = read_point(p, fs::path(out_dir) / p.dir);
    std::vector<int> tracks(here.rows.size());
    const int parent = p.point.parent;
    std::vector<ModeMatch> matches(here.rows.size());
    if (parent >= 0) {
      const PointModes& up = kept.at(parent);
      matches = match_modes(up.modes, here.modes, plan.spec.low_mac, kNewTrackMac,
                            &result.mac[p.point.index]);
    }
    for (std::size_t j = 0; j < here.rows.size(); ++j) {
      const ModeMatch& m = matches[j];
      const bool inherits = parent >= 0 && m.parent_mode >= 0;
      tracks[j] = inherits ? tracks_of.at(parent)[m.parent_mode] : ++result.tracks;
      result.low_matches += m.kind == MatchKind::Low;
      result.new_tracks += parent >= 0 && !inherits;
      SweepModeRow row = here.rows[j];
      row.track = tracks[j];
      row.match = m;
      if (parent < 0) row.match.mac = std::nan("");
      result.rows.push_back(row);
    }
    tracks_of[p.point.index] = std::move(tracks);
    if (last[p.point.index] >= 0) kept.emplace(p.point.index, std::move(here));
    for (auto it = kept.begin(); it != kept.end();)
      it = last[it->first] <= p.point.index ? kept.erase(it) : std::next(it);
  }
  result.first_row.push_back(result.rows.size());
  return result;
}

}  // namespace chladni
