// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BUCKET_QUEUE_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BUCKET_QUEUE_H

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/*
A queue of nodes by time bucket (bucket k holds times in [k w, (k + 1) w)), taken one bucket at a
time, its nodes in the order they were pushed: the narrow band of `Fast_marching_3::sweep()`. Buckets ahead of
the current one by less than `window` live in a ring of vectors; farther ones (seeds far away,
high speeds) wait in an overflow list that is redistributed when the ring reaches them.
Pushes must not go below the current bucket (see `clamped_bucket_of()`). Duplicates are allowed:
the caller skips stale ones.
*/
template <class Node>
class Bucket_queue
{
public:
  explicit Bucket_queue(double width = 1) : inverse_width_(1 / width) {}

  /// Empties the queue and sets the bucket width; the buckets keep their memory (a sampler runs
  /// one small sweep per insertion).
  void reset(double width)
  {
    inverse_width_ = 1 / width;
    current_ = 0;
    for (auto& bucket : ring_) bucket.clear();
    far_.clear();
    far_min_ = (std::numeric_limits<std::int64_t>::max)();
  }

  // Clamped to [0, 2^62]: a negative or huge time (seed() refuses negative ones) stays defined.
  std::int64_t bucket_of(double t) const
  {
    const double b = t * inverse_width_;
    return b >= 0 ? (b < 4.6e18 ? std::int64_t(b) : std::int64_t(1) << 62) : 0;
  }
  /// The bucket of `t`, or the current one if below (a time rounded a hair under its upwind one's bucket).
  std::int64_t clamped_bucket_of(double t) const { return (std::max)(bucket_of(t), current_); }

  void push(Node n, std::int64_t bucket)
  {
    if (bucket < current_ + window)
      ring_[slot(bucket)].push_back(n);
    else {
      far_.emplace_back(bucket, n);
      far_min_ = (std::min)(far_min_, bucket);
    }
  }

  /// Moves the nodes of the lowest nonempty bucket, in push order, into `out`, and
  /// returns true with `bucket` set to its index; returns false when the queue is empty.
  bool pop_bucket(std::vector<Node>& out, std::int64_t& bucket)
  {
    for (;;) {
      std::int64_t b = current_;
      while (b < current_ + window && ring_[slot(b)].empty()) ++b;
      if (!far_.empty() && (far_min_ <= b || b == current_ + window)) { // the overflow comes first: slide the ring to it
        current_ = far_min_;
        redistribute();
        continue;
      }
      if (b == current_ + window) return false;
      current_ = b;
      out.clear();
      out.swap(ring_[slot(b)]);
      bucket = b;
      return true;
    }
  }

private:
  static constexpr std::int64_t window = 64; // a power of two
  // Buckets are >= 0: the ring slot is a mask, not a signed remainder.
  static std::size_t slot(std::int64_t bucket) { return std::size_t(bucket) & std::size_t(window - 1); }

  void redistribute()
  {
    std::vector<std::pair<std::int64_t, Node> > rest;
    far_min_ = (std::numeric_limits<std::int64_t>::max)();
    for (const auto& e : far_)
      if (e.first < current_ + window)
        ring_[slot(e.first)].push_back(e.second);
      else {
        rest.push_back(e);
        far_min_ = (std::min)(far_min_, e.first);
      }
    far_.swap(rest);
  }

  double inverse_width_;
  std::int64_t current_ = 0;
  std::vector<Node> ring_[window];
  std::vector<std::pair<std::int64_t, Node> > far_;
  std::int64_t far_min_ = (std::numeric_limits<std::int64_t>::max)();
};

template <class Node>
struct Block_order_scratch
{
  std::vector<std::size_t> first; // per block: where its nodes go
  std::vector<Node> nodes;
};

// Reorders `nodes` (indices below `number_of_nodes`) by blocks of 2^shift consecutive indices,
// keeping their order within a block: a counting sort, linear in the nodes and the blocks.
template <class Node>
void order_by_block(std::vector<Node>& nodes, std::size_t number_of_nodes, int shift, Block_order_scratch<Node>& scratch)
{
  const std::size_t blocks = (number_of_nodes >> shift) + 1;
  scratch.first.assign(blocks + 1, 0);
  for (const Node n : nodes) ++scratch.first[(std::size_t(n) >> shift) + 1];
  for (std::size_t b = 1; b <= blocks; ++b) scratch.first[b] += scratch.first[b - 1];
  scratch.nodes.resize(nodes.size());
  for (const Node n : nodes) scratch.nodes[scratch.first[std::size_t(n) >> shift]++] = n;
  nodes.swap(scratch.nodes);
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BUCKET_QUEUE_H
