#pragma once
// Disjoint sets over the integers [0, n): the connected components of thesis 4.5.2 ("determine the
// fragments from the connectivity graph") without storing the graph. unite() is Rem's algorithm with
// splicing (Patwary, Blair, Manne 2010: the fastest sequential variant in their comparison), here
// keeping every parent pointer at or below its node, so the root of a set is its smallest member:
// members added in increasing order (a sweep through space) hang right below a root that stays.
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace hvi::analysis {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }

  std::size_t size() const { return parent_.size(); }

  // The set's root, halving the path on the way (without writing when the parent is the root:
  // most finds, and a store would dirty the line for nothing).
  std::int32_t find(std::int32_t x) {
    for (;;) {
      const std::int32_t parent = parent_[x], grandparent = parent_[parent];
      if (parent == grandparent) return parent;
      parent_[x] = grandparent;
      x = grandparent;
    }
  }

  // Merges the sets of a and b; false when they were one set already.
  bool unite(std::int32_t a, std::int32_t b) {
    while (parent_[a] != parent_[b]) {
      if (parent_[a] > parent_[b]) std::swap(a, b);
      // parent_[a] < parent_[b]: hang b's path below a's parent, then walk on from b's old parent.
      if (parent_[b] == b) {
        parent_[b] = parent_[a];
        return true;
      }
      const std::int32_t next = parent_[b];
      parent_[b] = parent_[a];
      b = next;
    }
    return false;
  }

 private:
  std::vector<std::int32_t> parent_;
};

}  // namespace hvi::analysis
