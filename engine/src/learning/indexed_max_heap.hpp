// A max-queue of node ids keyed by an external value array, each id at most
// once (an improved value moves its id up instead of adding a copy).
//
// The order is the strict total order on (value[id], id), larger first, so
// the sequence of pops is fully determined by the values: it is the
// sequence a std::priority_queue<std::pair<double, id>> with lazily skipped
// stale entries pops, without the stale entries (the graph planner's plans
// stay bit for bit what they were with it).
//
// Two parts, because the planner adds most of its ids at once (a re-plan
// starts from every node that lost its value: 4.4 million of 4.7 million
// in a 10^7-slot open room) and then raises most of them before they are
// popped:
//   - the bulk: the ids added before heapify(), put into buckets of values
//     by one counting pass; the pops sort a bucket's entries (those still
//     in) only when they reach it, and an id raised out of the bulk leaves
//     a stale entry behind (skipped). In that room 96% of the bulk is
//     raised out before the pops reach it: never sorted, never moved;
//   - a 4-ary indexed heap of the ids pushed or raised since, which stays
//     as small as the search's wavefront.
// A pop takes the larger of the two tops.
//
// Thread safety: none; one per planner.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace rbfnav::detail {

class IndexedMaxHeap {
 public:
  /// Ids 0 .. n-1 keyed by value (kept by pointer: it must outlive the
  /// queue's use and not be reallocated while ids are in it); empties it.
  /// Costs what it empties, not n (the storage is kept for reuse).
  void reset(const std::vector<double>& value) {
    value_ = value.data();
    for (const Entry& e : heap_) pos_[static_cast<std::size_t>(e.id)] = kAbsent;
    for (const Entry& e : bulk_) pos_[static_cast<std::size_t>(e.id)] = kAbsent;  // (sorted_ holds copies of these)
    heap_.clear();
    bulk_.clear();
    sorted_.clear();
    bucket_start_.clear();
    bulk_live_ = 0;
    pos_.resize(value.size(), kAbsent);
  }
  bool empty() const { return heap_.empty() && bulk_live_ == 0; }

  /// Between reset() and heapify(): adds id without ordering (or, if in,
  /// takes its value again); heapify() then orders them all at once.
  void add_unordered(std::int32_t id) {
    std::int32_t& p = pos_[static_cast<std::size_t>(id)];
    if (p != kAbsent) {
      bulk_[static_cast<std::size_t>(kBulk - p)].value = value_[id];
      return;
    }
    p = kBulk - static_cast<std::int32_t>(bulk_.size());
    bulk_.push_back({value_[id], id});
  }
  void heapify() {
    bulk_live_ = bulk_.size();
    if (bulk_.empty()) return;
    // Buckets of equal value ranges, about kBucketSize entries each (a
    // monotone map: a larger value never lands in a lower bucket).
    double lo = bulk_.front().value, hi = lo;
    for (const Entry& e : bulk_) lo = std::min(lo, e.value), hi = std::max(hi, e.value);
    const std::size_t buckets = bulk_.size() / kBucketSize + 1;
    const double scale = hi > lo ? static_cast<double>(buckets - 1) / (hi - lo) : 0.0;
    lo_ = lo;
    scale_ = std::isfinite(scale) ? scale : 0.0;  // a range too small to divide: one bucket
    last_bucket_ = buckets - 1;
    bucket_start_.assign(buckets + 1, 0);
    for (const Entry& e : bulk_) ++bucket_start_[bucket_of(e.value) + 1];
    for (std::size_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
    sorted_.resize(bulk_.size());  // scratch: the entries by bucket
    std::vector<std::uint32_t> next(bucket_start_.begin(), bucket_start_.end() - 1);
    for (const Entry& e : bulk_) sorted_[next[bucket_of(e.value)]++] = e;
    std::swap(bulk_, sorted_);
    sorted_.clear();
    next_bucket_ = buckets;  // the buckets not yet sorted: [0, next_bucket_)
  }

  /// Adds id, or moves it up if its value grew (values only grow while in).
  void push_or_raise(std::int32_t id) {
    std::int32_t p = pos_[static_cast<std::size_t>(id)];
    if (p <= kBulk) {  // out of the bulk (its entry there, sorted or not, is stale now)
      --bulk_live_;
      p = kAbsent;
    }
    if (p == kAbsent) {
      p = static_cast<std::int32_t>(heap_.size());
      heap_.push_back({value_[id], id});
      pos_[static_cast<std::size_t>(id)] = p;
    } else {
      heap_[static_cast<std::size_t>(p)].value = value_[id];
    }
    sift_up(static_cast<std::size_t>(p));
  }

  /// Removes and returns the id with the largest (value, id).
  std::int32_t pop() {
    if (bulk_live_ > 0) {
      // The bulk's largest entry still in: stale entries (raised out) off
      // the end of the sorted bucket, the next bucket sorted when it is done.
      while (sorted_.empty() || pos_[static_cast<std::size_t>(sorted_.back().id)] > kBulk) {
        if (!sorted_.empty()) {
          sorted_.pop_back();
          continue;
        }
        --next_bucket_;
        for (std::uint32_t i = bucket_start_[next_bucket_]; i < bucket_start_[next_bucket_ + 1]; ++i)
          if (pos_[static_cast<std::size_t>(bulk_[i].id)] <= kBulk) sorted_.push_back(bulk_[i]);
        std::sort(sorted_.begin(), sorted_.end(), [](const Entry& a, const Entry& b) { return above(b, a); });
      }
      if (heap_.empty() || above(sorted_.back(), heap_.front())) {
        const std::int32_t top = sorted_.back().id;
        pos_[static_cast<std::size_t>(top)] = kAbsent;
        sorted_.pop_back();
        --bulk_live_;
        return top;
      }
    }
    const std::int32_t top = heap_.front().id;
    pos_[static_cast<std::size_t>(top)] = kAbsent;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_.front() = last;
      pos_[static_cast<std::size_t>(last.id)] = 0;
      sift_down(0);
    }
    return top;
  }

 private:
  static constexpr std::int32_t kAbsent = -1;
  static constexpr std::int32_t kBulk = -2;  // pos_ <= kBulk: in the bulk (before heapify(), at bulk_[kBulk - pos])
  static constexpr std::size_t kBucketSize = 16;  // entries per bucket on average
  static constexpr std::size_t kArity = 4;

  // The key travels with the id (value_[id] as of its last add, push or
  // raise): comparisons read no other memory.
  struct Entry {
    double value;
    std::int32_t id;
  };
  static bool above(const Entry& a, const Entry& b) {  // (value[a], a) > (value[b], b)
    return a.value > b.value || (a.value == b.value && a.id > b.id);
  }
  std::size_t bucket_of(double v) const {
    return std::min(static_cast<std::size_t>((v - lo_) * scale_), last_bucket_);  // (rounding at the top)
  }
  void place(std::size_t i, const Entry& e) {
    heap_[i] = e;
    pos_[static_cast<std::size_t>(e.id)] = static_cast<std::int32_t>(i);
  }
  void sift_up(std::size_t i) {
    const Entry e = heap_[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / kArity;
      if (!above(e, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }
  void sift_down(std::size_t i) {
    const Entry e = heap_[i];
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t first = kArity * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = first + kArity < n ? first + kArity : n;
      for (std::size_t c = first + 1; c < end; ++c)  // a select, not a branch: the outcome is a coin toss
        best = above(heap_[c], heap_[best]) ? c : best;
      if (!above(heap_[best], e)) break;
      place(i, heap_[best]);
      i = best;
    }
    place(i, e);
  }

  const double* value_ = nullptr;
  std::vector<Entry> bulk_;        // by bucket after heapify(), stale entries left in
  std::vector<std::uint32_t> bucket_start_;  // bucket b: bulk_[bucket_start_[b], bucket_start_[b + 1])
  std::size_t next_bucket_ = 0;    // buckets [0, next_bucket_) not yet sorted
  std::vector<Entry> sorted_;      // the current bucket's entries, largest last
  double lo_ = 0.0, scale_ = 0.0;  // bucket_of(v): (v - lo_) * scale_, at most last_bucket_
  std::size_t last_bucket_ = 0;
  std::size_t bulk_live_ = 0;      // bulk entries still in
  std::vector<Entry> heap_;        // pushed or raised since heapify()
  std::vector<std::int32_t> pos_;  // per id: its place in heap_, kBulk - its place in bulk_, or kAbsent
};

}  // namespace rbfnav::detail
