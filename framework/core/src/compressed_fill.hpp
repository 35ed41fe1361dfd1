#pragma once
// Builds a compressed-column matrix straight from entries given in any order, duplicates summed,
// in time linear in the entries: first every entry's column is counted, then each entry is
// written into its column's slot, then each column (a handful of entries) is sorted and merged
// in place. No triplet list is kept and nothing global is sorted.
#include <vector>

#include "chladni/generalized_problem.hpp"

namespace chladni {

class CompressedFill {
 public:
  explicit CompressedFill(Eigen::Index n) : n_(n), next_(static_cast<std::size_t>(n) + 1, 0) {}

  /// Pass 1: one entry will be given in column `col`.
  void count(int col) { ++next_[static_cast<std::size_t>(col) + 1]; }
  /// Between the passes: reserves a slot for every counted entry.
  void start_filling();
  /// Pass 2: the entries counted, in the same order or any other.
  void fill(int row, int col, double value) {
    const int at = next_[static_cast<std::size_t>(col)]++;
    matrix_.innerIndexPtr()[at] = row;
    matrix_.valuePtr()[at] = value;
  }
  /// Sorts each column by row and sums duplicates; the builder is spent afterwards.
  SparseMatrix finish();

  long long entries() const { return entries_; }

 private:
  Eigen::Index n_;
  std::vector<int> next_;  ///< pass 1: counts (shifted by one); pass 2: each column's next slot
  SparseMatrix matrix_;
  long long entries_ = 0;
};

}  // namespace chladni
