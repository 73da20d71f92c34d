#pragma once
// Disjoint sets with path halving (Tarjan 1975, "Efficiency of a good but
// not linear set union algorithm"): a mesh's connected pieces, a
// polygonized body's largest component, and the chains of seam pairs that
// become one point (welded by merge_sewn_pieces, closed as one knot by the
// solver's seam capture).

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace toile {

class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int find(int a) {
    while (parent_[static_cast<std::size_t>(a)] != a) {
      auto& p = parent_[static_cast<std::size_t>(a)];
      p = parent_[static_cast<std::size_t>(p)];
      a = p;
    }
    return a;
  }
  // The lower index becomes the root, so a set keeps its lowest member's data.
  void join(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

}  // namespace toile
