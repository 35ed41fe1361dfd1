#include "chladni/mode_tracking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace chladni {
namespace {

// The unit-normalised cross products Ĉ(i, j) of the two sets of modes.
Eigen::MatrixXd normalised_cross(const TrackedModes& a, const TrackedModes& b) {
  Eigen::MatrixXd c = 0.5 * (a.X.transpose() * b.MX + a.MX.transpose() * b.X);
  const Eigen::VectorXd na = (a.X.array() * a.MX.array()).colwise().sum().max(1e-300).sqrt();
  const Eigen::VectorXd nb = (b.X.array() * b.MX.array()).colwise().sum().max(1e-300).sqrt();
  for (Eigen::Index i = 0; i < c.rows(); ++i)
    for (Eigen::Index j = 0; j < c.cols(); ++j) c(i, j) /= na[i] * nb[j];
  return c;
}

std::map<int, std::vector<Eigen::Index>> members(const std::vector<int>& cluster,
                                                 Eigen::Index count) {
  std::map<int, std::vector<Eigen::Index>> groups;
  for (Eigen::Index k = 0; k < count; ++k)
    groups[k < static_cast<Eigen::Index>(cluster.size()) ? cluster[k] : -1 - int(k)].push_back(k);
  return groups;
}

}  // namespace

Eigen::MatrixXd vector_mac_matrix(const TrackedModes& a, const TrackedModes& b) {
  return normalised_cross(a, b).array().square().min(1.0).matrix();
}

Eigen::MatrixXd mac_matrix(const TrackedModes& a, const TrackedModes& b) {
  const Eigen::MatrixXd c = normalised_cross(a, b);
  Eigen::MatrixXd mac = c.array().square().min(1.0).matrix();
  for (const auto& [ca, rows] : members(a.cluster, c.rows()))
    for (const auto& [cb, cols] : members(b.cluster, c.cols())) {
      if (rows.size() == 1 && cols.size() == 1) continue;
      double energy = 0;
      for (auto i : rows)
        for (auto j : cols) energy += c(i, j) * c(i, j);
      const double subspace = std::min(1.0, energy / double(std::min(rows.size(), cols.size())));
      for (auto i : rows)
        for (auto j : cols) mac(i, j) = subspace;
    }
  return mac;
}

// Hungarian method (Kuhn–Munkres with potentials) on the cost 1 − score of a square matrix
// padded with zeros; rows are workers, columns jobs.
std::vector<int> best_assignment(const Eigen::MatrixXd& score) {
  const Eigen::Index rows = score.rows(), cols = score.cols(), n = std::max(rows, cols);
  auto cost = [&](Eigen::Index i, Eigen::Index j) {
    return (i < rows && j < cols) ? 1.0 - score(i, j) : 1.0;
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<Eigen::Index> p(n + 1, 0), way(n + 1, 0);  // p[j]: row assigned to column j
  for (Eigen::Index i = 1; i <= n; ++i) {
    p[0] = i;
    Eigen::Index j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do {
      used[j0] = true;
      const Eigen::Index i0 = p[j0];
      double delta = inf;
      Eigen::Index j1 = 0;
      for (Eigen::Index j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (Eigen::Index j = 0; j <= n; ++j)
        if (used[j])
          u[p[j]] += delta, v[j] -= delta;
        else
          minv[j] -= delta;
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const Eigen::Index j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_of_column(cols, -1);
  for (Eigen::Index j = 1; j <= n; ++j)
    if (j - 1 < cols && p[j] - 1 < rows) row_of_column[j - 1] = static_cast<int>(p[j] - 1);
  return row_of_column;
}

std::string match_name(MatchKind kind) {
  switch (kind) {
    case MatchKind::First:
      return "first";
    case MatchKind::Matched:
      return "ok";
    case MatchKind::Low:
      return "low";
    case MatchKind::New:
      return "new";
    case MatchKind::ByOrder:
      return "by_order";
  }
  return "?";
}

std::vector<ModeMatch> match_modes(const TrackedModes& parent, const TrackedModes& child,
                                   double low_mac, double new_track_mac, Eigen::MatrixXd* mac_out) {
  const Eigen::Index modes = child.X.cols();
  std::vector<ModeMatch> matches(modes);
  if (parent.X.rows() != child.X.rows()) {
    for (Eigen::Index j = 0; j < modes; ++j)
      matches[j] = {j < parent.X.cols() ? int(j) : -1, std::nan(""),
                    j < parent.X.cols() ? MatchKind::ByOrder : MatchKind::New};
    return matches;
  }
  const Eigen::MatrixXd mac = mac_matrix(parent, child);
  if (mac_out) *mac_out = mac;
  // Inside a cluster block every entry is equal; the single-vector MAC breaks such ties so that
  // a basis that does separate the modes (the canonical one) is followed.
  const Eigen::MatrixXd score = mac + 1e-3 * vector_mac_matrix(parent, child);
  const std::vector<int> row = best_assignment(score);
  for (Eigen::Index j = 0; j < modes; ++j) {
    ModeMatch& m = matches[j];
    m.parent_mode = row[j];
    m.mac = row[j] < 0 ? 0.0 : mac(row[j], j);
    m.kind = m.mac >= low_mac         ? MatchKind::Matched
             : m.mac >= new_track_mac ? MatchKind::Low
                                      : MatchKind::New;
    if (m.kind == MatchKind::New) m.parent_mode = -1;
  }
  return matches;
}

}  // namespace chladni
