// Union-find over a parent array of ints (parent[i] == i at a root), the lower index the root:
// which root a set gets then does not depend on the order of the joins. Used by AMCL's
// clustering of pose bins and the ray caster's regions of free cells.
#pragma once

#include <algorithm>
#include <vector>

namespace formsim {

/// The root of i's set, halving the path on the way.
inline int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// Joins the sets of a and b under the lower of their roots; returns that root.
inline int unite(std::vector<int>& parent, int a, int b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
  return std::min(a, b);
}

}  // namespace formsim
