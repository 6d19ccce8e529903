// The graph planner's indexed heap (engine/src/learning/indexed_max_heap.hpp): the
// sequence of pops is the one a std::priority_queue of (value, id) with
// lazily skipped stale entries gives, under the planner's pattern of use:
// unordered adds (some values changed after their add), heapify, pops, and
// pushes or raises of grown values. Values of few distinct levels (ties),
// continuous ones (many buckets), all equal (one bucket), a range too small
// to divide (0 and the smallest subnormal), and a bulk that is mostly
// raised out before the pops reach it, as in a plan.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "learning/indexed_max_heap.hpp"
#include "rbfnav/base/rng.hpp"

namespace rbfnav {
namespace {

TEST(IndexedMaxHeap, PopsWhatAPriorityQueueWithStaleEntriesPops) {
  Rng rng(3);
  detail::IndexedMaxHeap heap;
  std::size_t pops = 0, raised = 0;
  for (int round = 0; round < 50; ++round) {
    const int kind = round % 5;  // 0, 1: few levels; 2: continuous; 3: all equal; 4: a subnormal range
    const int n = 1 + static_cast<int>(rng.uniform(0, kind == 2 ? 5000 : 500));
    // Few distinct values, so that ties (broken by the larger id) happen.
    std::vector<double> value(static_cast<std::size_t>(n));
    for (double& v : value)
      v = kind == 4   ? (rng.uniform(0, 1) < 0.5 ? 0.0 : std::numeric_limits<double>::denorm_min())
          : kind == 3 ? -2.5
          : kind == 2 ? rng.uniform(-50, 50)
                      : std::floor(rng.uniform(0, 40));
    // Raises per pop: in the continuous rounds most of the bulk is raised
    // out before it is popped.
    const double raise_chance = kind == 2 ? 0.9 : 0.5;
    heap.reset(value);  // a heap is reused across rounds, as across plans
    std::priority_queue<std::pair<double, int>> queue;
    std::vector<char> in(value.size(), 0);
    for (int id = 0; id < n; ++id) {
      if (rng.uniform(0, 1) < 0.5) continue;
      heap.add_unordered(id);
      if (rng.uniform(0, 1) < 0.3) {  // grown after its add, added again
        value[static_cast<std::size_t>(id)] = kind == 4 ? std::numeric_limits<double>::denorm_min()  // (the range stays)
                                                        : value[static_cast<std::size_t>(id)] + 7;
        heap.add_unordered(id);
      }
      queue.push({value[static_cast<std::size_t>(id)], id});
      in[static_cast<std::size_t>(id)] = 1;
    }
    heap.heapify();
    std::vector<int> got, want;
    int raises = 0;
    while (!heap.empty()) {
      const int b = heap.pop();
      got.push_back(b);
      while (true) {  // the reference: skip stale entries
        const auto [v, id] = queue.top();
        queue.pop();
        if (in[static_cast<std::size_t>(id)] && v == value[static_cast<std::size_t>(id)]) {
          want.push_back(id);
          in[static_cast<std::size_t>(id)] = 0;
          break;
        }
      }
      // Grow a few values, inside the heap or out (pushed back in).
      for (int t = 0; t < 2; ++t) {
        const int a = static_cast<int>(rng.uniform(0, n - 1e-9));
        if (rng.uniform(0, 1) > raise_chance || raises > 4 * n) continue;
        value[static_cast<std::size_t>(a)] += kind == 2 ? rng.uniform(0, 30) : rng.uniform(0, 1) < 0.5 ? 1.0 : 0.5;
        heap.push_or_raise(a);
        queue.push({value[static_cast<std::size_t>(a)], a});
        in[static_cast<std::size_t>(a)] = 1;
        ++raises;
      }
    }
    while (!queue.empty()) {  // only stale entries left
      EXPECT_FALSE(in[static_cast<std::size_t>(queue.top().second)] &&
                   queue.top().first == value[static_cast<std::size_t>(queue.top().second)]);
      queue.pop();
    }
    ASSERT_EQ(got, want) << "round " << round;
    pops += got.size();
    raised += static_cast<std::size_t>(raises);
  }
  EXPECT_GT(pops, 30000u);
  EXPECT_GT(raised, 20000u);
}

}  // namespace
}  // namespace rbfnav
