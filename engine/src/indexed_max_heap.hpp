// A max-heap of node ids keyed by an external value array, each id at most
// once (an improved value moves its id up instead of adding a copy).
//
// The order is the strict total order on (value[id], id), larger first, so
// the sequence of pops is fully determined by the values: it is the
// sequence a std::priority_queue<std::pair<double, id>> with lazily skipped
// stale entries pops, without the stale entries (the graph planner's plans
// stay bit for bit what they were with it). 4-ary: shallower than binary,
// and a node's children share a cache line.
//
// Thread safety: none; one per planner.
#pragma once

#include <cstdint>
#include <vector>

namespace rbfnav::detail {

class IndexedMaxHeap {
 public:
  /// Ids 0 .. n-1 keyed by value (kept by pointer: it must outlive the
  /// heap's use and not be reallocated while ids are in it); empties it.
  /// Costs what it empties, not n (the heap's storage is kept for reuse).
  void reset(const std::vector<double>& value) {
    value_ = value.data();
    for (const Entry& e : heap_) pos_[static_cast<std::size_t>(e.id)] = kAbsent;
    heap_.clear();
    pos_.resize(value.size(), kAbsent);
  }
  bool empty() const { return heap_.empty(); }

  /// Adds id without ordering (or, if in, takes its value again); then
  /// heapify() orders them all at once (O(n), against O(n log n) for n
  /// pushes).
  void add_unordered(std::int32_t id) {
    std::int32_t& p = pos_[static_cast<std::size_t>(id)];
    if (p != kAbsent) {
      heap_[static_cast<std::size_t>(p)].value = value_[id];
      return;
    }
    p = static_cast<std::int32_t>(heap_.size());
    heap_.push_back({value_[id], id});
  }
  void heapify() {
    if (heap_.size() < 2) return;
    for (std::size_t i = (heap_.size() - 2) / kArity + 1; i-- > 0;) sift_down(i);
  }

  /// Adds id, or moves it up if its value grew (values only grow while in).
  void push_or_raise(std::int32_t id) {
    std::int32_t p = pos_[static_cast<std::size_t>(id)];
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
  static constexpr std::size_t kArity = 4;

  // The key travels with the id (value_[id] as of its last push or raise):
  // comparisons read no other memory.
  struct Entry {
    double value;
    std::int32_t id;
  };
  static bool above(const Entry& a, const Entry& b) {  // (value[a], a) > (value[b], b)
    return a.value > b.value || (a.value == b.value && a.id > b.id);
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
  std::vector<Entry> heap_;
  std::vector<std::int32_t> pos_;  // per id: its place in heap_, or kAbsent
};

}  // namespace rbfnav::detail
