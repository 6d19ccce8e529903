// GridWorld: closed blocked cells (edges and corners block), segment tests,
// the distance-transform clearance against brute force, components.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/base/rng.hpp"

namespace rbfnav {
namespace {

// Rows given top to bottom as in a MovingAI file, '@' blocked; cell
// (i, j) is column i of row j.
GridWorld grid_from(const std::vector<std::string>& rows, double cell = 1.0, Vec2 origin = {0, 0}) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  std::vector<std::uint8_t> b(static_cast<std::size_t>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) b[static_cast<std::size_t>(j) * w + i] = rows[j][i] == '@';
  return GridWorld(w, h, cell, origin, std::move(b));
}

// Distance from p to the nearest blocked square or bound, by brute force.
double brute_clearance(const GridWorld& g, Vec2 p) {
  const Box b = g.bounds();
  double best = std::min({p.x - b.lo.x, b.hi.x - p.x, p.y - b.lo.y, b.hi.y - p.y});
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) {
      if (!g.cell_blocked(i, j)) continue;
      const Vec2 c = g.cell_centre({i, j});
      const double h = 0.5 * g.cell_size();
      const double ex = std::max(std::abs(p.x - c.x) - h, 0.0), ey = std::max(std::abs(p.y - c.y) - h, 0.0);
      best = std::min(best, std::hypot(ex, ey));
    }
  return std::max(best, 0.0);
}

TEST(GridWorld, BlockedCellsAreClosedSquares) {
  const GridWorld g = grid_from({"...", ".@.", "..."});
  EXPECT_EQ(g.bounds().hi, (Vec2{3, 3}));
  EXPECT_TRUE(g.blocked({1.5, 1.5}));
  EXPECT_TRUE(g.blocked({1.0, 1.5}));   // on its left edge
  EXPECT_TRUE(g.blocked({2.0, 2.0}));   // on its corner
  EXPECT_FALSE(g.blocked({0.99, 1.5}));
  EXPECT_TRUE(g.blocked({0.0, 1.5}));   // on the bound
  EXPECT_TRUE(g.blocked({-0.1, 1.5}));  // outside
  EXPECT_EQ(g.free_cells(), 8u);
}

TEST(GridWorld, SegmentsMayNotCutCorners) {
  const GridWorld g = grid_from({"...", ".@.", "..."});
  EXPECT_TRUE(g.segment_free({0.5, 0.5}, {2.5, 0.5}));
  EXPECT_FALSE(g.segment_free({0.5, 1.5}, {2.5, 1.5}));
  EXPECT_FALSE(g.segment_free({0.5, 0.5}, {2.5, 2.5}));
  EXPECT_FALSE(g.segment_free({0.5, 0.5}, {1.5, 1.0}));  // ends on its edge
  EXPECT_TRUE(g.segment_free({0.5, 0.5}, {0.5, 2.5}));
  EXPECT_FALSE(g.segment_free({0.5, 0.5}, {2.5, 1.5}));  // through the blocked cell
  // Diagonal between two blocked cells touching at a corner: refused, as a
  // diagonal octile move; a segment passing beside the corner is free.
  const GridWorld d = grid_from({".@", "@."});
  EXPECT_FALSE(d.segment_free({0.5, 0.5}, {1.5, 1.5}));
  const GridWorld e = grid_from({"..", "@."});
  EXPECT_FALSE(e.segment_free({0.5, 0.5}, {1.5, 1.5}));  // touches (0, 1)'s corner
  EXPECT_TRUE(e.segment_free({0.5, 0.5}, {1.5, 1.4}));
  EXPECT_TRUE(e.segment_free({0.5, 0.5}, {1.6, 1.5}));
}

TEST(GridWorld, SegmentsAgreeWithDenseSampling) {
  Rng rng(7, 0);
  std::vector<std::string> rows(24, std::string(24, '.'));
  for (auto& r : rows)
    for (char& c : r) c = rng.uniform(0, 1) < 0.15 ? '@' : '.';
  const GridWorld g = grid_from(rows, 0.5, {-3, 2});
  int free_found = 0, blocked_found = 0;
  for (int t = 0; t < 3000; ++t) {
    const Box b = g.bounds();
    const Vec2 a{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y)};
    const Vec2 c = a + rng.uniform(0.0, 2.0) * direction(rng.uniform(0.0, 6.3));
    bool sampled_free = true;
    for (int k = 0; k <= 2000 && sampled_free; ++k) sampled_free = !g.blocked(a + (k / 2000.0) * (c - a));
    const bool free = g.segment_free(a, c);
    // Sampling can miss a corner touch, never invent a collision.
    if (!sampled_free) {
      EXPECT_FALSE(free) << a.x << "," << a.y << " -> " << c.x << "," << c.y;
    }
    (free ? free_found : blocked_found)++;
  }
  EXPECT_GT(free_found, 300);
  EXPECT_GT(blocked_found, 300);
}

TEST(GridWorld, ClearanceIsExactAgainstBruteForce) {
  Rng rng(3, 0);
  for (const double density : {0.02, 0.1, 0.3}) {
    std::vector<std::string> rows(40, std::string(50, '.'));
    for (auto& r : rows)
      for (char& c : r) c = rng.uniform(0, 1) < density ? '@' : '.';
    const GridWorld g = grid_from(rows, 0.25, {1, -2});
    double worst = 0.0;
    for (int t = 0; t < 2000; ++t) {
      const Box b = g.bounds();
      const Vec2 p{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y)};
      const double expected = g.blocked(p) ? 0.0 : brute_clearance(g, p);
      worst = std::max(worst, std::abs(g.clearance(p) - expected));
      const double lb = g.clearance_lower_bound(p);
      EXPECT_LE(lb, expected + 1e-12);
      EXPECT_GE(lb, expected - 1.7 * g.cell_size());
    }
    EXPECT_LT(worst, 1e-12) << "density " << density;
  }
}

TEST(GridWorld, ComponentsSplitAtWalls) {
  const GridWorld g = grid_from({"..@..", "..@..", "@@@.."});
  EXPECT_TRUE(g.same_component({0.5, 0.5}, {1.5, 1.5}));
  EXPECT_FALSE(g.same_component({0.5, 0.5}, {3.5, 0.5}));
  EXPECT_TRUE(g.same_component({3.5, 0.5}, {4.5, 2.5}));
  EXPECT_FALSE(g.same_component({0.5, 0.5}, {2.5, 0.5}));  // blocked
  EXPECT_EQ(g.component({2, 0}), -1);
  // Diagonal neighbours touching only at a corner are not joined.
  const GridWorld d = grid_from({".@", "@."});
  EXPECT_FALSE(d.same_component({0.5, 0.5}, {1.5, 1.5}));
}

TEST(GridWorld, DepthInsideObstaclesIsALowerBound) {
  std::vector<std::string> rows(21, std::string(21, '@'));
  rows[10][10] = '.';
  const GridWorld g = grid_from(rows);
  EXPECT_EQ(g.obstacle_depth_lower_bound({10.5, 10.5}), 0.0);
  const double d = g.obstacle_depth_lower_bound({0.5, 10.5});  // 9 cells of wall to the free cell
  EXPECT_LE(d, 9.0);
  EXPECT_GE(d, 9.0 - 1.5);
}

TEST(GridWorld, RejectsBadSizes) {
  EXPECT_THROW(GridWorld(2, 2, 1.0, {0, 0}, std::vector<std::uint8_t>(3)), std::invalid_argument);
  EXPECT_THROW(GridWorld(0, 2, 1.0, {0, 0}, {}), std::invalid_argument);
  EXPECT_THROW(GridWorld(1, 1, 0.0, {0, 0}, std::vector<std::uint8_t>(1)), std::invalid_argument);
}

}  // namespace
}  // namespace rbfnav
