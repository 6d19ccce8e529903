// Geometry of each obstacle kind and of the world built from them, with
// values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/vector_world.hpp"

namespace rbfnav {
namespace {

TEST(Geometry, SegmentPrimitives) {
  EXPECT_DOUBLE_EQ(point_segment_distance({0, 1}, {-1, 0}, {1, 0}), 1.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({3, 4}, {0, 0}, {0, 0}), 5.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({2, 1}, {-1, 0}, {1, 0}), std::sqrt(2.0));
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 1}, {0, 2}, {2, 3}));
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));  // collinear overlap
  EXPECT_TRUE(segments_intersect({0, 0}, {1, 0}, {1, 0}, {1, 5}));  // touching end
  EXPECT_DOUBLE_EQ(segment_segment_distance({0, 0}, {1, 0}, {0, 2}, {1, 2}), 2.0);
}

TEST(Geometry, Rectangle) {
  const Obstacle r = RectObstacle{{{1, 1}, {3, 2}}};
  EXPECT_TRUE(obstacle_contains(r, {2, 1.5}));
  EXPECT_TRUE(obstacle_contains(r, {1, 1}));  // the edge is blocked
  EXPECT_FALSE(obstacle_contains(r, {0.99, 1.5}));
  EXPECT_DOUBLE_EQ(obstacle_distance(r, {2, 1.5}), 0.0);
  EXPECT_DOUBLE_EQ(obstacle_distance(r, {5, 1.5}), 2.0);
  EXPECT_DOUBLE_EQ(obstacle_distance(r, {6, 6}), 5.0);  // corner (3, 2): 3-4-5
  EXPECT_TRUE(obstacle_meets_segment(r, {0, 1.5}, {4, 1.5}));  // passes through
  EXPECT_TRUE(obstacle_meets_segment(r, {2, 1.5}, {2, 1.6}));  // inside
  EXPECT_FALSE(obstacle_meets_segment(r, {0, 0}, {4, 0.5}));
}

TEST(Geometry, Circle) {
  const Obstacle c = CircleObstacle{{0, 0}, 1};
  EXPECT_TRUE(obstacle_contains(c, {0.6, 0.6}));
  EXPECT_FALSE(obstacle_contains(c, {0.8, 0.8}));
  EXPECT_DOUBLE_EQ(obstacle_distance(c, {3, 4}), 4.0);
  EXPECT_TRUE(obstacle_meets_segment(c, {-2, 0.5}, {2, 0.5}));
  EXPECT_FALSE(obstacle_meets_segment(c, {-2, 1.5}, {2, 1.5}));
  EXPECT_FALSE(obstacle_meets_segment(c, {2, 0}, {3, 0}));
}

TEST(Geometry, ConvexPolygon) {
  const Obstacle t = PolygonObstacle{{{0, 0}, {4, 0}, {0, 4}}};
  EXPECT_TRUE(obstacle_contains(t, {1, 1}));
  EXPECT_FALSE(obstacle_contains(t, {3, 3}));
  EXPECT_NEAR(obstacle_distance(t, {3, 3}), std::sqrt(2.0), 1e-12);  // to the hypotenuse x+y=4
  EXPECT_DOUBLE_EQ(obstacle_distance(t, {-1, 2}), 1.0);
  EXPECT_TRUE(obstacle_meets_segment(t, {-1, 1}, {1, 1}));
  EXPECT_FALSE(obstacle_meets_segment(t, {3, 3}, {5, 1}));
}

TEST(Geometry, NonConvexPolygon) {
  // A U open at the top: the notch x in (1, 3), y in (1, 3] is free.
  const Obstacle u = PolygonObstacle{{{0, 0}, {4, 0}, {4, 3}, {3, 3}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}};
  EXPECT_TRUE(obstacle_contains(u, {0.5, 2}));
  EXPECT_TRUE(obstacle_contains(u, {2, 0.5}));
  EXPECT_FALSE(obstacle_contains(u, {2, 2}));  // in the notch
  EXPECT_DOUBLE_EQ(obstacle_distance(u, {2, 2}), 1.0);
  EXPECT_FALSE(obstacle_meets_segment(u, {2, 1.5}, {2, 5}));  // out of the notch, upwards
  EXPECT_TRUE(obstacle_meets_segment(u, {2, 2}, {5, 2}));     // through the right arm
}

TEST(Geometry, WorldBoundsAreWalls) {
  const VectorWorld w({{0, 0}, {10, 5}}, {RectObstacle{{{4, 1}, {6, 4}}}});
  EXPECT_TRUE(w.blocked({-0.1, 2}));
  EXPECT_TRUE(w.blocked({5, 2}));
  EXPECT_FALSE(w.blocked({2, 2}));
  EXPECT_DOUBLE_EQ(w.clearance({2, 2.5}), 2.0);  // obstacle at x = 4 and bound at x = 0
  EXPECT_DOUBLE_EQ(w.clearance({1, 4.5}), 0.5);  // top bound
  EXPECT_EQ(w.clearance({5, 2}), 0.0);
  EXPECT_FALSE(w.segment_free({2, 2}, {8, 2}));
  EXPECT_TRUE(w.segment_free({2, 4.5}, {8, 4.5}));
  EXPECT_FALSE(w.segment_free({9, 2}, {11, 2}));  // leaves the bounds
}

TEST(Geometry, SampleFreeRespectsConstraints) {
  const VectorWorld w({{0, 0}, {10, 10}}, {CircleObstacle{{5, 5}, 3}});
  Rng rng(3);
  for (int i = 0; i < 500; ++i) {
    const Vec2 p = w.sample_free(rng, 0.5, {9, 9}, 2.0);
    EXPECT_FALSE(w.blocked(p));
    EXPECT_GE(w.clearance(p), 0.5);
    EXPECT_GE(distance(p, {9, 9}), 2.0);
  }
  EXPECT_THROW(w.sample_free(rng, 20.0, {0, 0}, 0.0, 100), std::runtime_error);
}

// The world culls obstacles by their bounding boxes; its answers must be the
// exact per-obstacle tests', also for queries that graze a box or touch an
// obstacle's edge.
TEST(Geometry, BoundingBoxCullingKeepsTheExactAnswers) {
  const std::vector<Obstacle> obstacles = {
      RectObstacle{{{1, 1}, {3, 2}}},
      CircleObstacle{{6, 6}, 1.5},
      PolygonObstacle{{{7, 1}, {9, 1}, {9, 4}, {8, 2}, {7, 4}}},  // non-convex
      RectObstacle{{{2, 6}, {2.5, 9}}},
  };
  const VectorWorld w({{0, 0}, {10, 10}}, obstacles);
  Rng rng(7);
  int blocked = 0, cut = 0;
  for (int t = 0; t < 20000; ++t) {
    // Half the points on a lattice of 0.5 (they land on box edges and corners).
    const bool snap = t % 2 == 0;
    auto point = [&] {
      Vec2 p{rng.uniform(0, 10), rng.uniform(0, 10)};
      if (snap) p = {std::round(2 * p.x) / 2, std::round(2 * p.y) / 2};
      return p;
    };
    const Vec2 a = point(), b = t % 4 < 2 ? a + Vec2{rng.uniform(-2, 2), rng.uniform(-2, 2)} : point();
    bool in = false, meets = false;
    double d = std::min({a.x, 10 - a.x, a.y, 10 - a.y});
    for (const Obstacle& o : obstacles) {
      in = in || obstacle_contains(o, a);
      meets = meets || obstacle_meets_segment(o, a, b);
      d = std::min(d, obstacle_distance(o, a));
    }
    const bool inside = w.bounds().contains(a) && w.bounds().contains(b);
    ASSERT_EQ(w.blocked(a), in) << a.x << ' ' << a.y;
    ASSERT_EQ(w.segment_free(a, b), inside && !meets) << a.x << ' ' << a.y << " -> " << b.x << ' ' << b.y;
    ASSERT_EQ(w.clearance(a), std::max(0.0, d)) << a.x << ' ' << a.y;
    blocked += in;
    cut += inside && meets;
  }
  // Both answers occur often enough for the comparison to mean something.
  EXPECT_GT(blocked, 1000);
  EXPECT_GT(cut, 3000);
}

TEST(Geometry, IntFloorAndCeilEqualTheLibrarys) {
  // The grid walks' floor_to_int / ceil_to_int against std::floor / std::ceil
  // on integers, halves, values a hair off an integer, and zero's signs.
  std::vector<double> xs{0.0, -0.0, 1e-300, -1e-300, 2147483000.5, -2147483000.5};
  for (int k = -50; k <= 50; ++k)
    for (const double d : {0.0, 0.5, 1e-9, -1e-9, 1e-15, -1e-15})
      xs.push_back(k + d), xs.push_back(std::nextafter(k + d, 1e9)), xs.push_back(std::nextafter(k + d, -1e9));
  for (const double x : xs) {
    EXPECT_EQ(floor_to_int(x), static_cast<int>(std::floor(x))) << x;
    EXPECT_EQ(ceil_to_int(x), static_cast<int>(std::ceil(x))) << x;
  }
}

}  // namespace
}  // namespace rbfnav
