// The KD-tree index against a linear scan over the same centres.
#include <gtest/gtest.h>

#include <algorithm>

#include "rbfnav/network/neuron_layout.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/network/spatial_index.hpp"

namespace rbfnav {
namespace {

TEST(SpatialIndex, LatticeHasExpectedShape) {
  const NeuronLayout l = NeuronLayout::lattice_with_target({{0, 0}, {10, 5}}, 1.0, {3.3, 2.2});
  EXPECT_EQ(l.lattice().nx, 11u);
  EXPECT_EQ(l.lattice().ny, 6u);
  EXPECT_EQ(l.size(), 11u * 6u + 1u);
  EXPECT_EQ(l.centre(l.target_index()), (Vec2{3.3, 2.2}));
  EXPECT_EQ(l.centre(12), (Vec2{1, 1}));  // j = 1, i = 1
  // A spacing that does not divide the side still covers it.
  const NeuronLayout m = NeuronLayout::lattice_with_target({{0, 0}, {10, 5}}, 3.0, {1, 1});
  EXPECT_EQ(m.lattice().nx, 5u);  // 0 3 6 9 12
  EXPECT_EQ(m.lattice().ny, 3u);  // 0 3 6
}

class BothIndexes : public ::testing::TestWithParam<IndexKind> {};

TEST_P(BothIndexes, MatchLinearScan) {
  const NeuronLayout l = NeuronLayout::lattice_with_target({{-3, 2}, {17, 14}}, 0.7, {5.05, 7.3});
  const auto index = GetParam() == IndexKind::KdTree ? make_kdtree_index(l) : make_lattice_index(l);
  Rng rng(5);
  std::vector<Neighbour> got;
  for (int q = 0; q < 300; ++q) {
    const Vec2 p{rng.uniform(-5, 19), rng.uniform(0, 16)};
    const double r = rng.uniform(0.1, 4.0);
    index->radius_query(p, r * r, got);
    std::vector<std::uint32_t> got_ids, want;
    for (const Neighbour& n : got) {
      got_ids.push_back(n.index);
      EXPECT_DOUBLE_EQ(n.dist_sq, norm_sq(l.centre(n.index) - p));
    }
    std::uint32_t best = 0;
    for (std::uint32_t i = 0; i < l.size(); ++i) {
      if (norm_sq(l.centre(i) - p) <= r * r) want.push_back(i);
      if (norm_sq(l.centre(i) - p) < norm_sq(l.centre(best) - p)) best = i;
    }
    std::sort(got_ids.begin(), got_ids.end());
    EXPECT_EQ(got_ids, want) << "query " << p.x << "," << p.y << " r " << r;
    // The spans cover the same centres, each once.
    std::vector<IndexSpan> spans;
    index->radius_spans(p, r * r, spans);
    std::vector<std::uint32_t> from_spans;
    for (const IndexSpan& s : spans)
      for (std::uint32_t i = s.first; i < s.first + s.count; ++i) from_spans.push_back(i);
    std::sort(from_spans.begin(), from_spans.end());
    EXPECT_EQ(from_spans, want) << "spans, query " << p.x << "," << p.y << " r " << r;
    EXPECT_DOUBLE_EQ(norm_sq(l.centre(index->nearest(p)) - p), norm_sq(l.centre(best) - p));
  }
  // Exactly on lattice points and on the circle's edge.
  index->radius_query({-3, 2}, 0.7 * 0.7 * (1 + 1e-12), got);
  EXPECT_EQ(got.size(), 3u);  // itself, right and up neighbours
}

INSTANTIATE_TEST_SUITE_P(SpatialIndex, BothIndexes,
                         ::testing::Values(IndexKind::KdTree, IndexKind::Lattice),
                         [](const auto& info) {
                           return std::string(info.param == IndexKind::KdTree ? "KdTree" : "Lattice");
                         });

}  // namespace
}  // namespace rbfnav
