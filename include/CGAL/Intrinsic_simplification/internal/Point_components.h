// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_POINT_COMPONENTS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_POINT_COMPONENTS_H

#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/*
Labels the nodes of a domain by connected component (components numbered in the order of their
smallest node) into `label`, and returns the number of nodes of each component. Union-find over
the axis neighbours, in node order, a root being the smallest node of its set (path halving): a
node's neighbours mostly lie close to it in storage, where a breadth-first search jumps around
the band (2.6 to 4 times faster on 3.5M nodes, the same labels). `label` holds the parents first.
*/
template <class Domain>
std::vector<std::size_t> label_components(const Domain& domain, std::vector<std::uint32_t>& label)
{
  typedef typename Domain::Node Node;
  const std::size_t n = domain.number_of_nodes();
  std::vector<std::uint32_t>& parent = label;
  parent.resize(n);
  std::iota(parent.begin(), parent.end(), std::uint32_t(0));
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t i = 0; i < n; ++i) {
    Node around[6];
    domain.neighbors(Node(i), around);
    for (const Node m : around) {
      if (m == Domain::null_node() || std::size_t(m) < i) continue; // each edge once
      const std::uint32_t a = find(std::uint32_t(i)), b = find(std::uint32_t(m));
      if (a != b) parent[(std::max)(a, b)] = (std::min)(a, b);
    }
  }
  // A parent is smaller than its node, so in node order its entry already holds its component
  // number (whether or not it is the root): one pass turns parents into component numbers.
  std::vector<std::size_t> size;
  for (std::size_t i = 0; i < n; ++i) {
    if (parent[i] == i) {
      parent[i] = std::uint32_t(size.size());
      size.push_back(0);
    } else
      parent[i] = parent[parent[i]];
    ++size[parent[i]];
  }
  return size;
}

/*
The connected components of a domain (`label_components()`), the input
points of each, and which of them hold a sample. Farthest point sampling gives every component a
sample before any other: while one has none it is infinitely far, and the next sample is a random
point of the largest such component (`take_unsampled()`), as `Farthest_point_sampler_3` does.
*/
template <class Domain>
class Point_components
{
public:
  explicit Point_components(const Domain& domain)
  {
    std::vector<std::uint32_t> component;
    size_ = label_components(domain, component);
    // Input points grouped by component (counting sort, input order within a component).
    const std::size_t np = domain.number_of_input_points();
    point_component_.resize(np);
    for (std::size_t i = 0; i < np; ++i) point_component_[i] = component[domain.home_node(i)];
    points_begin_.assign(size_.size() + 1, 0);
    for (std::size_t i = 0; i < np; ++i) ++points_begin_[point_component_[i] + 1];
    for (std::size_t c = 0; c < size_.size(); ++c) points_begin_[c + 1] += points_begin_[c];
    points_.resize(np);
    std::vector<std::size_t> fill(points_begin_.begin(), points_begin_.end() - 1);
    for (std::size_t i = 0; i < np; ++i) points_[fill[point_component_[i]]++] = std::uint32_t(i);
    sampled_.assign(size_.size(), 0);
  }

  std::size_t number_of_components() const { return size_.size(); }
  bool all_sampled() const { return number_sampled_ == size_.size(); }

  /// The size of the largest component without a sample, 0 when every one has one.
  std::size_t largest_unsampled_size() const
  {
    const std::size_t c = largest_unsampled();
    return c == size_.size() ? 0 : size_[c];
  }

  /// A random input point (from `random`) of the largest component without a sample (the first
  /// such on ties), whose component then counts as sampled. Precondition: `!all_sampled()`.
  std::size_t take_unsampled(std::mt19937& random)
  {
    const std::size_t best = largest_unsampled();
    const std::size_t first = points_begin_[best], count = points_begin_[best + 1] - first;
    const std::size_t point = points_[first + std::uniform_int_distribution<std::size_t>(0, count - 1)(random)];
    mark_sampled(best); // may free points_
    return point;
  }

  std::size_t memory_bytes() const
  {
    return (points_.capacity() + point_component_.capacity()) * sizeof(std::uint32_t) +
           (size_.capacity() + points_begin_.capacity()) * sizeof(std::size_t) + sampled_.capacity();
  }

private:
  // The largest component without a sample (the first such on ties), or size_.size().
  std::size_t largest_unsampled() const
  {
    std::size_t best = size_.size();
    for (std::size_t c = 0; c < size_.size(); ++c)
      if (!sampled_[c] && (best == size_.size() || size_[c] > size_[best])) best = c;
    return best;
  }

  // Once every component has a sample the per-point lists are of no more use: freed (8 bytes per
  // input point, during the sampling's peak).
  void mark_sampled(std::size_t c)
  {
    if (!sampled_[c]) {
      sampled_[c] = 1;
      ++number_sampled_;
    }
    if (all_sampled()) {
      std::vector<std::uint32_t>().swap(points_);
      std::vector<std::uint32_t>().swap(point_component_);
    }
  }

  std::vector<std::size_t> size_;         // nodes per component
  std::vector<std::size_t> points_begin_; // per component, its first entry in points_
  std::vector<std::uint32_t> points_;     // input points grouped by component
  std::vector<std::uint32_t> point_component_;
  std::vector<char> sampled_;
  std::size_t number_sampled_ = 0;
};

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_POINT_COMPONENTS_H
