// The D* Lite baseline: the incremental planner's costs equal a search from
// scratch after every change, and the robot that drives on it reaches a
// target its potential-field rival cannot, mapping as it goes and keeping
// what it mapped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>
#include <vector>

#include "rbfnav/scoring/dstar_lite.hpp"
#include "rbfnav/scoring/dstar_lite_robot.hpp"
#include "rbfnav/scoring/evaluation.hpp"
#include "rbfnav/learning/options.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/shortest_path.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Dijkstra from the goal over the reversed edges of D* Lite's grid: an edge
// u -> v (8 around) costs 1 or sqrt(2), infinity into a blocked cell or past
// a blocked cell beside a diagonal.
std::vector<double> costs_from_scratch(int nx, int ny, const std::vector<char>& blocked, int goal) {
  std::vector<double> d(static_cast<std::size_t>(nx * ny), kInf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  d[goal] = 0;
  q.push({0.0, goal});
  while (!q.empty()) {
    const auto [dv, v] = q.top();
    q.pop();
    if (dv > d[v]) continue;
    const int vx = v % nx, vy = v / nx;
    if (blocked[v] && v != goal) continue;  // nothing enters a blocked cell, so nothing leaves toward it
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int ux = vx - dx, uy = vy - dy;  // u -> v moves by (dx, dy)
        if (ux < 0 || uy < 0 || ux >= nx || uy >= ny) continue;
        if (dx != 0 && dy != 0 && (blocked[uy * nx + ux + dx] || blocked[(uy + dy) * nx + ux])) continue;
        const double c = (dx != 0 && dy != 0) ? std::numbers::sqrt2 : 1.0;
        const int u = uy * nx + ux;
        if (dv + c < d[u]) {
          d[u] = dv + c;
          q.push({d[u], u});
        }
      }
  }
  return d;
}

TEST(DStarLite, CostsEqualASearchFromScratchAfterEveryChange) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const int nx = 61, ny = 37;
    Rng rng(seed, 0);
    const int goal = 18 * nx + 50;
    DStarLite dstar(nx, ny, goal);
    std::vector<char> blocked(static_cast<std::size_t>(nx * ny), 0);
    int start = 5 * nx + 3;
    int finite = 0, unreachable = 0;
    for (int round = 0; round < 25; ++round) {
      for (int b = 0; b < 40; ++b) {
        const int c = static_cast<int>(rng.uniform(0.0, nx * ny - 1e-9));
        if (dstar.block(static_cast<std::uint32_t>(c))) blocked[c] = 1;
        EXPECT_EQ(dstar.blocked(static_cast<std::uint32_t>(c)), c != goal);
      }
      // The start moves: a few cells along its path, or to a fresh start.
      if (round % 3 == 2) {
        start = static_cast<int>(rng.uniform(0.0, nx * ny - 1e-9));
      } else {
        for (int k = 0; k < 4; ++k) {
          const std::int64_t n = dstar.next(static_cast<std::uint32_t>(start));
          if (n >= 0 && std::isfinite(dstar.cost(static_cast<std::uint32_t>(n)))) start = static_cast<int>(n);
        }
      }
      dstar.plan(static_cast<std::uint32_t>(start));
      const std::vector<double> ref = costs_from_scratch(nx, ny, blocked, goal);
      if (std::isinf(ref[start])) {
        ++unreachable;
        EXPECT_TRUE(std::isinf(dstar.cost(static_cast<std::uint32_t>(start)))) << "seed " << seed << " round " << round;
        continue;
      }
      ++finite;
      ASSERT_NEAR(dstar.cost(static_cast<std::uint32_t>(start)), ref[start], 1e-9) << "seed " << seed << " round " << round;
      // Following next() to the goal costs what cost(start) says.
      double along = 0;
      int u = start, hops = 0;
      while (u != goal && hops++ < nx * ny) {
        const std::int64_t v = dstar.next(static_cast<std::uint32_t>(u));
        ASSERT_GE(v, 0);
        const int du = std::abs(static_cast<int>(v % nx) - u % nx) + std::abs(static_cast<int>(v / nx) - u / nx);
        along += du == 2 ? std::numbers::sqrt2 : 1.0;
        u = static_cast<int>(v);
      }
      EXPECT_NEAR(along, ref[start], 1e-9);
    }
    // The rounds test both outcomes (1000 blocked cells of 2257 wall starts in).
    EXPECT_GT(finite, 5) << seed;
  }
}

TEST(DStarLite, RepairsCostLessThanSearchesFromScratch) {
  // A robot crossing an open 200 x 200 grid finds a wall across its way
  // (x = 100, y in [60, 140]) and later, near the goal, a short one beside
  // its path. Each repair against a fresh search on the same cells.
  const int nx = 200, ny = 200;
  const std::uint32_t goal = 100 * nx + 190;
  DStarLite dstar(nx, ny, goal);
  std::uint32_t start = 100 * nx + 10;
  dstar.plan(start);
  std::vector<char> blocked(nx * ny, 0);
  auto block = [&](int x, int y) {
    dstar.block(static_cast<std::uint32_t>(y * nx + x));
    blocked[y * nx + x] = 1;
  };
  auto from_scratch = [&](std::uint32_t s) {
    DStarLite fresh(nx, ny, goal);
    for (std::uint32_t c = 0; c < blocked.size(); ++c)
      if (blocked[c]) fresh.block(c);
    fresh.plan(s);
    EXPECT_NEAR(fresh.cost(s), costs_from_scratch(nx, ny, blocked, static_cast<int>(goal))[s], 1e-9);
    return std::pair{fresh.expansions(), fresh.cost(s)};
  };
  for (int y = 60; y <= 140; ++y) block(100, y);
  std::uint64_t before = dstar.expansions();
  dstar.plan(start);
  const std::uint64_t wall_repair = dstar.expansions() - before;
  const auto [wall_scratch, wall_cost] = from_scratch(start);
  EXPECT_NEAR(dstar.cost(start), wall_cost, 1e-9);
  // The robot walks 120 cells along its path, then a short wall appears
  // beside the path ahead.
  for (int k = 0; k < 120; ++k) start = static_cast<std::uint32_t>(dstar.next(start));
  for (int y = 110; y <= 116; ++y) block(175, y);
  before = dstar.expansions();
  dstar.plan(start);
  const std::uint64_t late_repair = dstar.expansions() - before;
  const auto [late_scratch, late_cost] = from_scratch(start);
  EXPECT_NEAR(dstar.cost(start), late_cost, 1e-9);
  std::printf("wall: repair %llu, from scratch %llu expansions; late wall: repair %llu, from scratch %llu\n",
              static_cast<unsigned long long>(wall_repair), static_cast<unsigned long long>(wall_scratch),
              static_cast<unsigned long long>(late_repair), static_cast<unsigned long long>(late_scratch));
  EXPECT_GT(wall_repair, 0u);
  EXPECT_LT(late_repair, late_scratch);
}

// A U facing the target, the robot inside it: the potential field's local
// minimum, and the walls only the sensor can reveal.
MapSpec trap_map() {
  return parse_text_map("bounds 0 0 24 20\ntarget 21 10\nrect 12 4 13 16\nrect 5 4 13 5\nrect 5 15 13 16\n",
                        "trap.map");
}

TEST(DStarLiteRobot, DrivesOutOfATrapItCannotSeeAndMapsOnlyWhatItSensed) {
  const MapSpec map = trap_map();
  ExperimentOptions o = preset_options("mapping");
  const RangeSensor sensor(map.world, o.sensor);
  DStarLiteRobot robot(sensor, map.target, DStarLiteOptions::from(o));
  Rng rng(1, 0);
  Trajectory path;
  const Vec2 start{9, 10};
  const EpisodeStats s = robot.run(start, {200000, kInf}, rng, &path);
  ASSERT_TRUE(s.reached);
  const AnyAngleField field = AnyAngleField::for_map(map);
  const double shortest = field.distance(start);
  // Out of the U and around an arm: longer than the shortest path (it had
  // to find the back wall first), but not by a wander.
  EXPECT_GT(s.path_length, shortest);
  EXPECT_LT(s.path_length, 2.0 * shortest);
  EXPECT_GT(robot.blocked_cells(), 10u);
  EXPECT_GT(robot.scans(), 20u);
  // Every blocked cell holds an obstacle (its centre is within half a
  // cell's diagonal of one) and is within the sensor's range of the path.
  const DStarLite& grid = robot.planner();
  const double h = o.network.lattice_spacing;
  std::size_t seen = 0;
  for (std::uint32_t c = 0; c < grid.nx() * grid.ny(); ++c) {
    if (!grid.blocked(c)) continue;
    ++seen;
    const Vec2 centre{h * (c % grid.nx() + 0.5), h * (c / grid.nx() + 0.5)};
    EXPECT_LE(map.world->clearance(centre), h * std::numbers::sqrt2 / 2 + 1e-9) << centre.x << " " << centre.y;
    double nearest = kInf;
    for (std::size_t k = 1; k < path.size(); ++k)
      nearest = std::min(nearest, point_segment_distance(centre, path[k - 1], path[k]));
    EXPECT_LE(nearest, o.sensor.range + h) << centre.x << " " << centre.y;
  }
  EXPECT_EQ(seen, robot.blocked_cells());

  // The potential field stays in the trap (its local minimum).
  const EvalSummary pf = evaluate_potential_field(map, o, 3);
  const EvalSummary first = evaluate_dstar_lite(map, o, 3);
  EXPECT_GE(first.success_rate, 0.95);
  EXPECT_GT(first.success_rate, pf.success_rate);
}

TEST(DStarLiteRobot, WhatItMappedShortensItsNextTraversals) {
  const MapSpec map = trap_map();
  ExperimentOptions o = preset_options("mapping");
  o.eval.starts = 40;
  const RangeSensor sensor(map.world, o.sensor);
  DStarLiteRobot robot(sensor, map.target, DStarLiteOptions::from(o));
  Rng rng(2, 0);
  const double diagonal = std::hypot(24.0, 20.0);
  for (const Vec2& start : draw_starts(map, o, 30, 11))
    robot.run(start, {o.max_epoch_simulation_steps(diagonal), kInf}, rng);
  const std::size_t scans = robot.scans();
  const EvalSummary first = evaluate_dstar_lite(map, o, 5);
  const EvalSummary mapped = evaluate_dstar_lite(map, o, 5, nullptr, &robot);
  EXPECT_EQ(robot.scans(), scans);  // evaluation copies the robot
  EXPECT_GE(mapped.success_rate, first.success_rate);
  EXPECT_LT(mapped.mean_path_ratio, first.mean_path_ratio);
  EXPECT_LT(mapped.mean_path_ratio, 1.15);
}

}  // namespace
}  // namespace rbfnav
