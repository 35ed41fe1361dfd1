#include "chladni/clusters.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace chladni {

std::vector<int> cluster_ids(const std::vector<double>& eigenvalues,
                             const std::vector<bool>& zero_mode, double rtol) {
  std::vector<int> ids(eigenvalues.size());
  int current = 0;
  for (std::size_t i = 0; i < eigenvalues.size(); ++i) {
    bool same = false;
    if (i > 0) {
      const double a = eigenvalues[i - 1], b = eigenvalues[i];
      same = (zero_mode[i - 1] && zero_mode[i]) ||
             std::fabs(b - a) <= rtol * std::max(std::fabs(a), std::fabs(b));
    }
    if (!same) ++current;
    ids[i] = current;
  }
  return ids;
}

std::vector<int> multiplicities(const std::vector<int>& clusters) {
  std::map<int, int> count;
  for (int c : clusters) ++count[c];
  std::vector<int> out;
  for (int c : clusters) out.push_back(count[c]);
  return out;
}

}  // namespace chladni
