#pragma once
// Grouping of (nearly) repeated eigenvalues. Within a cluster the eigenvectors are an arbitrary
// basis of one eigenspace, so they must be compared as a subspace, never one by one.
#include <vector>

namespace chladni {

/// Cluster ids (1-based, ascending) for ascending eigenvalues: neighbours whose gap is at most
/// rtol·max(|λᵢ|, |λᵢ₊₁|), or which are both zero modes, share a cluster.
std::vector<int> cluster_ids(const std::vector<double>& eigenvalues,
                             const std::vector<bool>& zero_mode, double rtol);

/// The size of each mode's cluster.
std::vector<int> multiplicities(const std::vector<int>& clusters);

}  // namespace chladni
