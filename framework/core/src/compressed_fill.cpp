#include "compressed_fill.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace chladni {
namespace {

// Sorts rows[0, n) with values alongside. Columns of a stencil hold a few entries, where an
// insertion sort beats everything; a long column (a node tied to many others) takes a stable
// sort, so that duplicates are summed in the order they were given.
void sort_column(int* rows, double* values, int n) {
  constexpr int kShort = 24;
  if (n <= kShort) {
    for (int i = 1; i < n; ++i) {
      const int r = rows[i];
      const double v = values[i];
      int k = i;
      for (; k > 0 && rows[k - 1] > r; --k) rows[k] = rows[k - 1], values[k] = values[k - 1];
      rows[k] = r, values[k] = v;
    }
    return;
  }
  std::vector<std::pair<int, double>> column(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) column[static_cast<std::size_t>(i)] = {rows[i], values[i]};
  std::stable_sort(column.begin(), column.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (int i = 0; i < n; ++i) std::tie(rows[i], values[i]) = column[static_cast<std::size_t>(i)];
}

}  // namespace

void CompressedFill::start_filling() {
  for (std::size_t j = 1; j < next_.size(); ++j) {
    entries_ += next_[j];
    if (entries_ > std::numeric_limits<int>::max())
      throw std::length_error("the assembled matrix has more entries than a 32-bit index holds");
    next_[j] = static_cast<int>(entries_);
  }
  matrix_.resize(n_, n_);
  matrix_.resizeNonZeros(static_cast<Eigen::Index>(entries_));
  std::copy(next_.begin(), next_.end(), matrix_.outerIndexPtr());
}

void CompressedFill::throw_mismatch() {
  throw std::logic_error(
      "a component emitted different entries when assembly ran it a second time; a component's "
      "assemble() must give the same entries on every call");
}

SparseMatrix CompressedFill::finish() {
  for (Eigen::Index j = 0; j < n_; ++j)
    if (next_[static_cast<std::size_t>(j)] != matrix_.outerIndexPtr()[j + 1]) throw_mismatch();
  int* outer = matrix_.outerIndexPtr();
  int* rows = matrix_.innerIndexPtr();
  double* values = matrix_.valuePtr();
  int kept = 0;
  // Columns are compacted in place: the write position never passes the read position.
  for (Eigen::Index j = 0; j < n_; ++j) {
    const int begin = outer[j], end = outer[j + 1];
    sort_column(rows + begin, values + begin, end - begin);
    outer[j] = kept;
    for (int at = begin; at < end; ++at) {
      if (kept > outer[j] && rows[kept - 1] == rows[at]) {
        values[kept - 1] += values[at];
        continue;
      }
      rows[kept] = rows[at], values[kept] = values[at];
      ++kept;
    }
  }
  outer[n_] = kept;
  matrix_.data().resize(kept);
  return std::move(matrix_);
}

}  // namespace chladni
