#include "backend_cholmod_lanczos/factorization/supernodal_schedule.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace chladni::cholmod_lanczos {
namespace {

/// Splits that make the top larger than this fraction of the work are not worth making.
constexpr double kMaxTopShare = 0.25;
/// A parallel schedule must promise at least this speed-up over the serial one.
constexpr double kWorthwhile = 1.15;
/// Below this much work (entries of L swept) a sweep takes a few tens of microseconds, about
/// what waking a helper and joining it cost: small factors are swept on one thread.
constexpr double kMinParallelWork = 1e5;
/// A schedule within this factor of a perfect split is not improved further.
constexpr double kBalanced = 1.05;
/// Subtree splits tried before settling for the best schedule seen.
constexpr int kMaxSplits = 256;

/// The supernodal elimination tree, with each subtree's work (entries of L swept).
struct Tree {
  std::vector<int> parent, first;  // first: smallest supernode of the subtree (postorder)
  std::vector<std::vector<int>> children;
  std::vector<double> work, subtree_work;
  bool postordered = true;
};

Tree build_tree(const SupernodalFactor& L) {
  const std::size_t ns = L.nsuper;
  std::vector<int> column_owner(static_cast<std::size_t>(L.n));
  for (std::size_t k = 0; k < ns; ++k)
    std::fill(column_owner.begin() + L.super[k], column_owner.begin() + L.super[k + 1],
              static_cast<int>(k));
  Tree t;
  t.parent.assign(ns, -1);
  t.first.resize(ns);
  t.children.resize(ns);
  t.work.resize(ns);
  t.subtree_work.resize(ns);
  std::vector<std::size_t> size(ns, 1);
  std::iota(t.first.begin(), t.first.end(), 0);
  for (std::size_t k = 0; k < ns; ++k) {
    const int cols = L.super[k + 1] - L.super[k], rows = L.pi[k + 1] - L.pi[k];
    t.work[k] += double(cols) * rows;
    t.subtree_work[k] += t.work[k];
    // The postorder property: a subtree's supernodes are the contiguous range ending at it.
    if (size[k] != k - static_cast<std::size_t>(t.first[k]) + 1) t.postordered = false;
    if (rows == cols) continue;
    const int p = column_owner[static_cast<std::size_t>(L.s[L.pi[k] + cols])];
    if (p <= static_cast<int>(k)) {
      t.postordered = false;
      continue;
    }
    t.parent[k] = p;
    t.children[static_cast<std::size_t>(p)].push_back(static_cast<int>(k));
    t.subtree_work[static_cast<std::size_t>(p)] += t.subtree_work[k];
    size[static_cast<std::size_t>(p)] += size[k];
    t.first[static_cast<std::size_t>(p)] =
        std::min(t.first[static_cast<std::size_t>(p)], t.first[k]);
  }
  return t;
}

/// Longest-processing-time assignment of subtrees to threads; returns each one's thread.
std::vector<int> assign(const Tree& tree, const std::vector<int>& pieces, int threads,
                        double& longest) {
  std::vector<int> order(pieces.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return tree.subtree_work[static_cast<std::size_t>(pieces[static_cast<std::size_t>(a)])] >
           tree.subtree_work[static_cast<std::size_t>(pieces[static_cast<std::size_t>(b)])];
  });
  std::vector<double> load(static_cast<std::size_t>(threads), 0);
  std::vector<int> owner(pieces.size());
  for (int i : order) {
    const auto t =
        static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    owner[static_cast<std::size_t>(i)] = static_cast<int>(t);
    load[t] += tree.subtree_work[static_cast<std::size_t>(pieces[static_cast<std::size_t>(i)])];
  }
  longest = *std::max_element(load.begin(), load.end());
  return owner;
}

}  // namespace

SupernodalSchedule::SupernodalSchedule(const SupernodalFactor& L, int threads) {
  const Tree tree = build_tree(L);
  const double total = std::accumulate(tree.work.begin(), tree.work.end(), 0.0);
  if (threads < 2 || !tree.postordered || total < kMinParallelWork) {
    serial(L);
    return;
  }

  // Proportional mapping: split the heaviest subtree into its children (it joins the top)
  // until the subtrees balance over the threads, keeping the best estimate seen.
  std::vector<int> pieces;
  for (std::size_t k = 0; k < L.nsuper; ++k)
    if (tree.parent[k] < 0) pieces.push_back(static_cast<int>(k));
  std::vector<int> top, best_pieces, best_top, best_owner;
  double top_work = 0, best = total;
  for (int split = 0; split <= kMaxSplits && top_work <= kMaxTopShare * total; ++split) {
    double longest = 0;
    const std::vector<int> owner = assign(tree, pieces, threads, longest);
    if (longest + top_work < best)
      best = longest + top_work, best_pieces = pieces, best_top = top, best_owner = owner;
    // Balanced already (as a forest of many small trees is at once): more splits only add top.
    if (best <= kBalanced * total / threads) break;
    const auto heaviest = std::max_element(pieces.begin(), pieces.end(), [&](int a, int b) {
      return tree.subtree_work[static_cast<std::size_t>(a)] <
             tree.subtree_work[static_cast<std::size_t>(b)];
    });
    const int k = *heaviest;
    if (tree.children[static_cast<std::size_t>(k)].empty()) break;
    pieces.erase(heaviest);
    for (int c : tree.children[static_cast<std::size_t>(k)]) pieces.push_back(c);
    top.push_back(k);
    top_work += tree.work[static_cast<std::size_t>(k)];
  }
  if (total / best < kWorthwhile) {
    serial(L);
    return;
  }

  ratio_ = best / total;
  own_.assign(static_cast<std::size_t>(threads), {});
  for (std::size_t i = 0; i < best_pieces.size(); ++i) {
    const int root = best_pieces[i];
    auto& mine = own_[static_cast<std::size_t>(best_owner[i])];
    for (int k = tree.first[static_cast<std::size_t>(root)]; k <= root; ++k) mine.push_back(k);
  }
  top_ = best_top;
  std::sort(top_.begin(), top_.end());  // ancestors after descendants
  redirect(L);
}

void SupernodalSchedule::serial(const SupernodalFactor& L) {
  ratio_ = 1;
  own_.assign(1, {});
  top_.resize(L.nsuper);
  std::iota(top_.begin(), top_.end(), 0);
  redirected_ = L;
}

/// The remapped row indices: in thread t's supernodes, a row of a top supernode r becomes
/// n + t·(top columns) + its slot among them.
void SupernodalSchedule::redirect(const SupernodalFactor& L) {
  std::vector<int> slot(static_cast<std::size_t>(L.n), -1);
  for (int k : top_)
    for (int c = L.super[k]; c < L.super[k + 1]; ++c) {
      slot[static_cast<std::size_t>(c)] = static_cast<int>(top_columns_.size());
      top_columns_.push_back(c);
    }
  const int count = static_cast<int>(top_columns_.size());
  const long long rows = static_cast<long long>(L.n) + static_cast<long long>(own_.size()) * count;
  if (rows > std::numeric_limits<int>::max()) {  // the private rows would overflow the indices
    top_columns_.clear();
    serial(L);
    return;
  }
  redirected_rows_.assign(L.s, L.s + L.pi[L.nsuper]);
  for (std::size_t t = 0; t < own_.size(); ++t)
    for (int k : own_[t])
      for (int p = L.pi[k]; p < L.pi[k + 1]; ++p) {
        const int r = slot[static_cast<std::size_t>(L.s[p])];
        if (r >= 0)
          redirected_rows_[static_cast<std::size_t>(p)] = L.n + static_cast<int>(t) * count + r;
      }
  redirected_ = L;
  redirected_.s = redirected_rows_.data();
}

}  // namespace chladni::cholmod_lanczos
