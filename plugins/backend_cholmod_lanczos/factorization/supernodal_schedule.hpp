#pragma once
// How the supernodal solves share the work between threads: by subtrees of the supernodal
// elimination tree. Disjoint subtrees touch disjoint rows except those of their common
// ancestors (the "top"), so each thread sweeps its own subtrees in one pass over its part of the
// factor; its updates of top rows go to private rows (a remapped copy of the row indices points
// them there) and are added in before the top supernodes are swept alone. Splitting the columns
// instead would make every thread stream the whole factor.
#include <cstddef>
#include <vector>

#include "backend_cholmod_lanczos/factorization/supernodal_factor.hpp"

namespace chladni::cholmod_lanczos {

class SupernodalSchedule {
 public:
  /// A schedule for `threads` threads; one thread (or a tree that does not split well) gives
  /// the serial schedule: everything in top.
  SupernodalSchedule(const SupernodalFactor& L, int threads);
  // redirected_ points into this object's own row array.
  SupernodalSchedule(const SupernodalSchedule&) = delete;
  SupernodalSchedule& operator=(const SupernodalSchedule&) = delete;

  int threads() const { return static_cast<int>(own_.size()); }
  /// Thread t's subtrees, each in postorder.
  SupernodeList own(int t) const { return list(own_[static_cast<std::size_t>(t)]); }
  /// The ancestors of all subtrees, in postorder: swept alone, after (forward) or before
  /// (backward) the threads' parts.
  SupernodeList top() const { return list(top_); }
  /// L with the row indices of the threads' supernodes redirected: a top row r updated by
  /// thread t becomes row n + t·top_columns + slot(r) of the workspace. For the forward sweep.
  const SupernodalFactor& redirected() const { return redirected_; }
  /// Columns of the top supernodes; the workspace has n + threads·top_columns rows.
  const std::vector<int>& top_columns() const { return top_columns_; }
  /// Estimated time of a parallel sweep over that of a serial one (1 for the serial schedule).
  double estimated_ratio() const { return ratio_; }

 private:
  static SupernodeList list(const std::vector<int>& v) { return {v.data(), v.size()}; }
  void serial(const SupernodalFactor& L);
  void redirect(const SupernodalFactor& L);

  std::vector<std::vector<int>> own_;
  std::vector<int> top_;
  std::vector<int> top_columns_;
  std::vector<int> redirected_rows_;
  SupernodalFactor redirected_;
  double ratio_ = 1;
};

}  // namespace chladni::cholmod_lanczos
