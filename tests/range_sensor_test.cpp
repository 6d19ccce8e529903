// The robot's one sensor and the world queries under it: rays that stop at
// the first obstacle (grid worlds walk their cells, and must agree with the
// bisection on segment_free every world has), the exact clearance along a
// segment that scoring uses, and regions of free space on vector maps (no
// start is drawn where the target cannot be reached).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/world/range_sensor.hpp"
#include "rbfnav/learning/scan_schedule.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/text_map.hpp"
#include "rbfnav/world/vector_world.hpp"

namespace rbfnav {
namespace {

// A 40 x 30 grid with random blocks, and walls touching only at corners.
std::shared_ptr<GridWorld> random_grid(std::uint64_t seed) {
  Rng rng(seed);
  const int w = 40, h = 30;
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(w) * h, 0);
  for (auto& c : cells) c = rng.uniform(0.0, 1.0) < 0.2;
  cells[static_cast<std::size_t>(15) * w + 20] = 0;
  return std::make_shared<GridWorld>(w, h, 0.5, Vec2{-3.0, 2.0}, std::move(cells));
}

TEST(RangeSensor, GridRaysStopWhereSegmentFreeEnds) {
  // The cell walk against World::ray_length's bisection on segment_free:
  // the same length within the bisection's tolerance, on random rays
  // (axis-parallel and diagonal ones among them, which run along cell
  // edges and through corners).
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto grid = random_grid(seed);
    const World& world = *grid;
    Rng rng(seed + 10);
    int hits = 0, misses = 0;
    for (int k = 0; k < 3000; ++k) {
      const Box b = grid->bounds();
      Vec2 p{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y)};
      if (k % 5 == 0) p = {b.lo.x + 0.5 * std::round((p.x - b.lo.x) / 0.5), p.y};  // on a grid line
      if (grid->blocked(p)) continue;
      double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
      if (k % 4 == 0) angle = std::numbers::pi / 4 * std::round(angle / (std::numbers::pi / 4));
      const Vec2 d = direction(angle);
      const double max = rng.uniform(0.1, 8.0);
      const double walked = grid->ray_length(p, d, max);
      const double bisected = world.World::ray_length(p, d, max);
      ASSERT_NEAR(walked, bisected, 1e-7 * max) << "seed " << seed << " ray " << k;
      ASSERT_TRUE(grid->segment_free(p, p + walked * d));
      if (walked < max) {
        ++hits;
        ASSERT_FALSE(grid->segment_free(p, p + (walked + 1e-6) * d));
      } else {
        ++misses;
      }
    }
    EXPECT_GT(hits, 500);
    EXPECT_GT(misses, 200);
  }
}

TEST(RangeSensor, VectorRaysStopWhereSegmentFreeEnds) {
  // The exact ray cast of vector worlds (slabs, discs, polygon edges)
  // against World::ray_length's bisection on segment_free, on a map with
  // every kind of obstacle (a non-convex polygon, rectangles, discs). Rays
  // along polygon edges and rectangle sides (to within rounding) are
  // among them: there segment_free itself is not monotone in the length
  // (an end that rounds onto an edge touches it, a longer segment may not),
  // so the bisection's answer is one of several; those rays must keep the
  // contract (free up to the length, not just beyond it), the others must
  // also agree with the bisection.
  const MapSpec map = parse_text_map(
      "name kinds\nbounds 0 0 20 20\ntarget 18 10\n"
      "polygon 8 6 14 6 14 14 8 14 8 13 13 13 13 7 8 7\n"
      "polygon 15 15 19 15 19 16 16 16 16 18.5 15 18.5\n"
      "rect 16 2.5 17 7\nrect 3 1 5 5\ncircle 4.5 16 1.5\ncircle 3 10 1\n"
      "polygon 5.5 8.5 7 11 5.5 12\n",
      "kinds");
  const World& world = *map.world;
  Rng rng(7);
  int hits = 0, misses = 0, grazing = 0;
  for (int k = 0; k < 20000; ++k) {
    Vec2 p{rng.uniform(0.0, 20.0), rng.uniform(0.0, 20.0)};
    const bool on_edge = k % 7 < 2;
    if (k % 7 == 0) p.y = 6.0;   // on the line of the cup's lower edge
    if (k % 7 == 1) p.x = 16.0;  // on the line of a rectangle's side
    if (world.blocked(p)) continue;
    double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const bool snapped = k % 3 == 0;
    if (snapped) angle = std::numbers::pi / 4 * std::round(angle / (std::numbers::pi / 4));
    const Vec2 d = direction(angle);
    const double max = rng.uniform(0.1, 12.0);
    const double cast = world.ray_length(p, d, max);
    ASSERT_TRUE(world.segment_free(p, p + cast * d)) << "ray " << k;
    if (on_edge && snapped) {
      ++grazing;
    } else {
      ASSERT_NEAR(cast, world.World::ray_length(p, d, max), 2e-9 * max) << "ray " << k;
    }
    const double to_bounds = std::min({d.x > 1e-12 ? (20.0 - p.x) / d.x : d.x < -1e-12 ? -p.x / d.x : 1e300,
                                       d.y > 1e-12 ? (20.0 - p.y) / d.y : d.y < -1e-12 ? -p.y / d.y : 1e300});
    if (cast < std::min(max, to_bounds) - 1e-9) {
      ++hits;
      ASSERT_FALSE(world.segment_free(p, p + (cast + 2e-9 * max) * d)) << "ray " << k;
    } else {
      ++misses;
    }
  }
  EXPECT_GT(hits, 3000);
  EXPECT_GT(misses, 3000);
  EXPECT_GT(grazing, 500);
}

TEST(RangeSensor, GridScansEqualTheirRaysOneByOne) {
  // A scan (World::ray_lengths) on a sparse grid, where most scans of range
  // 2 have no blocked cell within reach and take the distance transform's
  // shortcut: every reading equals the walk's and the bisection's for that
  // ray, and a clear scan reads exactly the range.
  Rng rng(7);
  const int w = 60, h = 40;
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(w) * h, 0);
  for (auto& c : cells) c = rng.uniform(0.0, 1.0) < 0.01;
  const auto grid = std::make_shared<GridWorld>(w, h, 0.5, Vec2{1.0, -2.0}, std::move(cells));
  std::vector<Vec2> dirs;
  for (int k = 0; k < 64; ++k) dirs.push_back(direction(2.0 * std::numbers::pi * k / 64));
  std::vector<double> scan(dirs.size());
  int clear = 0, partial = 0;
  for (int n = 0; n < 400; ++n) {
    const Box b = grid->bounds();
    const Vec2 p{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y)};
    if (grid->blocked(p)) continue;
    const double range = 2.0;
    grid->ray_lengths(p, dirs, range, scan);
    bool all_full = true;
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      ASSERT_EQ(scan[k], grid->ray_length(p, dirs[k], range)) << "scan " << n << " ray " << k;
      ASSERT_NEAR(scan[k], grid->World::ray_length(p, dirs[k], range), 1e-7 * range) << "scan " << n << " ray " << k;
      all_full = all_full && scan[k] == range;
    }
    ++(all_full ? clear : partial);
  }
  EXPECT_GT(clear, 50);
  EXPECT_GT(partial, 50);
}

TEST(RangeSensor, ReadingsStopAtTheFirstObstacleAndNeverPassTheRange) {
  // A wall 2 ahead of the robot: a ray stops at its face, whatever lies
  // behind it; readings longer than the range are refused.
  const MapSpec map = parse_text_map("name w\nbounds 0 0 20 10\ntarget 18 5\nrect 6 0 7 10\nrect 8 4 9 6\n", "w");
  SensorOptions so;
  so.range = 4.0;
  so.beams = 8;
  const RangeSensor sensor(map.world, so);
  EXPECT_NEAR(sensor.ray({4.0, 5.0}, {1.0, 0.0}, 10.0), 2.0, 1e-8);
  EXPECT_NEAR(sensor.ray({4.0, 5.0}, {-1.0, 0.0}, 10.0), 4.0, 0.0);  // the range
  EXPECT_NEAR(sensor.ray({4.0, 5.0}, {0.0, 1.0}, 3.0), 3.0, 0.0);    // as far as asked
  std::vector<double> scan;
  sensor.scan({4.0, 5.0}, scan);
  ASSERT_EQ(scan.size(), 8u);
  EXPECT_NEAR(scan[0], 2.0, 1e-8);  // beam 0 points along +x
  EXPECT_NEAR(scan[4], 4.0, 0.0);
  EXPECT_TRUE(sensor.reaches({4.0, 5.0}, {5.9, 5.0}));
  EXPECT_FALSE(sensor.reaches({4.0, 5.0}, {6.5, 5.0}));
  EXPECT_THROW(sensor.reaches({1.0, 5.0}, {5.5, 5.0}), std::logic_error);
  EXPECT_NEAR(sensor.proximity({5.5, 5.0}, 1.0), 0.5, 1e-12);
  EXPECT_THROW(sensor.proximity({5.5, 5.0}, 5.0), std::logic_error);
  EXPECT_NEAR(sensor.proximity({2.0, 5.0}, 1.0), 2.0, 1e-12);  // >= the reach: here the bound, 2 away
}

TEST(World, GridSegmentClearanceIsExactBetweenSamples) {
  // The same on a grid: against 20000 samples along random segments, never
  // above any of them, and within rounding of the best.
  const auto grid = random_grid(4);
  Rng rng(5);
  int tested = 0;
  for (int k = 0; k < 400 && tested < 150; ++k) {
    const Box b = grid->bounds();
    const Vec2 p{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y)};
    const Vec2 q = p + rng.uniform(0.2, 2.0) * direction(rng.uniform(0.0, 6.3));
    if (!grid->segment_free(p, q)) continue;
    ++tested;
    const double exact = grid->segment_clearance(p, q, 1e9);
    double fine = 1e9;
    for (int s = 0; s <= 20000; ++s) fine = std::min(fine, grid->clearance(p + (s / 20000.0) * (q - p)));
    ASSERT_LE(exact, fine + 1e-9) << k;
    ASSERT_GE(exact, fine - 2.0 * distance(p, q) / 20000.0) << k;
  }
  EXPECT_EQ(tested, 150);
}

TEST(World, SegmentClearanceIsExactBetweenSamples) {
  // A segment passing a box corner at 0.001: samples every 0.1 along it
  // never come nearer than about 0.03; the exact minimum is found.
  const MapSpec map = parse_text_map("name c\nbounds 0 0 10 10\ntarget 9 9\nrect 4 4 5 5\n", "c");
  // The line x + y = 10 + delta sqrt 2 passes the corner (5, 5) at delta.
  const double delta = 0.002;
  const Vec2 a{3.0, 7.0 + delta * std::sqrt(2.0)}, b{7.0, 3.0 + delta * std::sqrt(2.0)};
  const Vec2 d = b - a;
  const double exact = map.world->segment_clearance(a, b, 1e9);
  EXPECT_NEAR(exact, delta, 1e-12);
  EXPECT_EQ(map.world->segment_clearance(a, b, 1e-4), 1e-4);  // below: the caller's bound
  double sampled = 1e9;  // 35 samples, none at the corner's foot
  for (int k = 0; k <= 35; ++k) sampled = std::min(sampled, map.world->clearance(a + (k / 35.0) * d));
  EXPECT_GT(sampled, 20 * exact);
  EXPECT_EQ(map.world->segment_clearance({3.0, 4.5}, {6.0, 4.5}, 1e9), 0.0);  // through the box
}

TEST(VectorWorld, AnEnclosedPocketIsApartFromTheTarget) {
  // A ring of walls around a free pocket: the pocket's points are free but
  // not joined to the target, so no start is ever drawn there.
  const MapSpec map = parse_text_map(
      "name ring\nbounds 0 0 20 20\ntarget 17 10\nrect 4 4 10 5\nrect 4 9 10 10\nrect 4 4 5 10\nrect 9 4 10 10\n", "r");
  const Vec2 inside{7.0, 7.0};
  ASSERT_FALSE(map.world->blocked(inside));
  EXPECT_FALSE(map.world->same_component(inside, map.target));
  EXPECT_TRUE(map.world->same_component({2.0, 2.0}, map.target));
  EXPECT_TRUE(map.world->same_component({7.0, 2.0}, {7.0, 15.0}));
  Rng rng(3);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p = map.world->sample_free(rng, 0.0, map.target, 0.0);
    ASSERT_FALSE(p.x > 5.0 && p.x < 9.0 && p.y > 5.0 && p.y < 9.0) << p.x << "," << p.y;
  }
  // A gap in the ring joins them.
  const MapSpec open = parse_text_map(
      "name gap\nbounds 0 0 20 20\ntarget 17 10\nrect 4 4 10 5\nrect 4 9 10 10\nrect 4 4 5 10\nrect 9 4 10 6\nrect 9 7 10 10\n",
      "g");
  EXPECT_TRUE(open.world->same_component(inside, open.target));
}

TEST(ScanSchedule, ScansOncePerSquareOfTheSpacing) {
  ScanSchedule schedule({{0, 0}, {10, 4}}, 1.0);
  EXPECT_TRUE(schedule.first_visit({0.5, 0.5}));
  EXPECT_FALSE(schedule.first_visit({0.9, 0.1}));  // the same square
  EXPECT_TRUE(schedule.first_visit({1.0, 0.1}));   // the next: squares are [i, i + 1)
  EXPECT_TRUE(schedule.first_visit({9.5, 3.5}));
  EXPECT_FALSE(schedule.first_visit({-0.1, 1}));   // off the bounds: never
  EXPECT_FALSE(schedule.first_visit({10.5, 1}));
  schedule.clear();
  EXPECT_TRUE(schedule.first_visit({0.5, 0.5}));
  EXPECT_THROW(ScanSchedule({{0, 0}, {1e6, 1e6}}, 1e-2), OptionError);
}

}  // namespace
}  // namespace rbfnav
