// Shortest paths: the octile search against every scenario line of the
// shipped MovingAI benchmarks, and the any-angle field against cases with a
// known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/world/movingai_map.hpp"
#include "rbfnav/world/shortest_path.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/vector_world.hpp"

namespace rbfnav {
namespace {

namespace fs = std::filesystem;

// One unit of the last printed digit of a length ("423.274" -> 0.001).
double last_digit_unit(const std::string& text) {
  const std::size_t dot = text.find('.');
  if (dot == std::string::npos) return 1.0;
  return std::pow(10.0, -static_cast<double>(text.size() - dot - 1));
}

class ScenarioTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioTest, OctileSearchReproducesEveryOptimalLength) {
  const fs::path dir = fs::path(RBFNAV_SHARED_MAPS_DIR) / "movingai";
  const fs::path map_path = dir / (GetParam() + ".map");
  if (!fs::is_regular_file(map_path)) GTEST_SKIP() << "benchmark maps not found at " << dir << " (see README, Data)";
  const auto grid = load_movingai_grid(map_path.string());
  const std::string scen_path = map_path.string() + ".scen";
  auto problems = load_movingai_scenario(scen_path);
  ASSERT_FALSE(problems.empty());
#ifdef RBFNAV_TEST_SANITIZED
  // Under the sanitizers (10x slower) every 25th line; the Release stage checks them all.
  std::vector<ScenarioProblem> some;
  for (std::size_t k = 0; k < problems.size(); k += 25) some.push_back(problems[k]);
  problems.swap(some);
#endif
  check_scenario_against(problems, *grid, scen_path);
  std::vector<double> found(problems.size());
  tbb::enumerable_thread_specific<OctileSearch> searches(std::cref(*grid));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, problems.size(), 16), [&](const auto& r) {
    OctileSearch& search = searches.local();
    for (std::size_t k = r.begin(); k != r.end(); ++k) found[k] = search.distance(problems[k].start, problems[k].goal);
  });
  int bad = 0;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const ScenarioProblem& p = problems[k];
    const double tolerance = last_digit_unit(p.optimal_text) + 1e-9 * p.optimal_length;
    if (std::abs(found[k] - p.optimal_length) > tolerance && ++bad <= 5)
      ADD_FAILURE() << scen_path << ":" << p.line << ": octile " << found[k] << ", file " << p.optimal_text;
  }
  EXPECT_EQ(bad, 0) << "of " << problems.size() << " problems";
  RecordProperty("problems", static_cast<int>(problems.size()));
}

INSTANTIATE_TEST_SUITE_P(ShippedMaps, ScenarioTest,
                         ::testing::Values("arena", "lak303d", "Berlin_0_256", "random512-10-0", "maze512-32-9",
                                           "Boston_0_1024"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

GridWorld grid_from(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  std::vector<std::uint8_t> b(static_cast<std::size_t>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) b[static_cast<std::size_t>(j) * w + i] = rows[j][i] == '@';
  return GridWorld(w, h, 1.0, {0, 0}, std::move(b));
}

MapSpec grid_map(const std::vector<std::string>& rows, Vec2 target) {
  return {"t", "", std::make_shared<const GridWorld>(grid_from(rows)), target};
}

TEST(GridWorld, SegmentClearMayGrazeButNotEnterOrSqueeze) {
  const GridWorld g = grid_from({"....", ".@@.", "...."});
  EXPECT_TRUE(g.segment_clear({0, 1}, {4, 1}));      // along the top edges of the blocked cells
  EXPECT_TRUE(g.segment_clear({1, 0}, {1, 3}));      // along a free / blocked edge
  EXPECT_FALSE(g.segment_clear({2, 0}, {2, 3}));     // between the two blocked cells
  EXPECT_FALSE(g.segment_clear({0.5, 0.5}, {3.5, 2.5}));
  EXPECT_TRUE(g.segment_clear({0, 0}, {1, 1}));      // to a corner of a blocked cell
  EXPECT_FALSE(g.segment_free({0.5, 0.5}, {1, 1}));  // which segment_free refuses
  const GridWorld d = grid_from({".@", "@."});
  EXPECT_FALSE(d.segment_clear({0.5, 0.5}, {1.5, 1.5}));  // squeeze through the corner
  EXPECT_TRUE(grid_from({"..", "@."}).segment_clear({0.5, 0.5}, {1.5, 1.5}));
}

TEST(AnyAngleField, StraightWhereVisibleAndAroundAWallThroughItsCorners) {
  std::vector<std::string> rows(20, std::string(20, '.'));
  for (int j = 0; j < 15; ++j) rows[j][10] = '@';  // wall x in [10, 11], y in [0, 15]
  const MapSpec m = grid_map(rows, {15.5, 2.5});
  const AnyAngleField f = AnyAngleField::for_map(m);
  EXPECT_DOUBLE_EQ(f.distance({15.5, 12.5}), 10.0);
  // The geodesic bends at the wall's two bottom corners (10, 15), (11, 15).
  const double geodesic = 2.0 * std::hypot(4.5, 12.5) + 1.0;
  EXPECT_NEAR(f.distance({5.5, 2.5}), geodesic, 1e-9 * geodesic);
  // Disconnected: the squeeze corner does not join two regions.
  const MapSpec d = grid_map({".@", "@."}, {1.5, 1.5});
  EXPECT_EQ(AnyAngleField::for_map(d).distance({0.5, 0.5}), AnyAngleField::kUnreachable);
}

TEST(AnyAngleField, LiesBetweenEuclideanAndOctile) {
  Rng rng(11, 0);
  std::vector<std::string> rows(40, std::string(40, '.'));
  for (auto& r : rows)
    for (char& c : r) c = rng.uniform(0, 1) < 0.25 ? '@' : '.';
  rows[20][20] = '.';
  const MapSpec m = grid_map(rows, {20.5, 20.5});
  const auto& g = dynamic_cast<const GridWorld&>(*m.world);
  const AnyAngleField f = AnyAngleField::for_map(m);
  OctileSearch octile(g);
  int compared = 0, shorter = 0;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) {
      if (g.component({i, j}) != g.component({20, 20}) || g.cell_blocked(i, j)) continue;
      const Vec2 p = g.cell_centre({i, j});
      const double any = f.distance(p), oct = octile.distance({i, j}, {20, 20});
      ASSERT_NE(any, AnyAngleField::kUnreachable) << i << "," << j;
      EXPECT_GE(any, distance(p, m.target) - 1e-9);
      EXPECT_LE(any, oct + 1e-9) << i << "," << j;
      ++compared;
      shorter += any < oct - 1e-6;
    }
  EXPECT_GT(compared, 400);
  EXPECT_GT(shorter, compared / 2);  // any-angle cuts the octile zig-zags
}

TEST(AnyAngleField, VectorMapGoesAroundTheTrap) {
  const MapSpec m = load_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/env3.map");
  const AnyAngleField f = AnyAngleField::for_map(m);
  Rng rng(5, 0);
  int longer = 0;
  for (int t = 0; t < 50; ++t) {
    const Vec2 p = m.world->sample_free(rng, 0.3, m.target, 1.0);
    const double d = f.distance(p), straight = distance(p, m.target);
    ASSERT_NE(d, AnyAngleField::kUnreachable);
    EXPECT_GE(d, straight - 1e-9);
    EXPECT_LE(d, 3.0 * straight + 10.0);
    longer += d > straight + 0.5;
  }
  EXPECT_GT(longer, 0);  // some starts have the trap between them and the target
  // Inside the U: out through its opening, round its corners (8, 7), (8, 6),
  // (14, 6), then straight to the target: 16.27 against 8 straight.
  const double inside = std::hypot(2.0, 3.0) + 1.0 + 6.0 + std::hypot(4.0, 4.0);
  EXPECT_GE(f.distance({10, 10}), inside - 1e-9);
  EXPECT_LE(f.distance({10, 10}), inside * 1.01);
}

TEST(OctileSearch, JumpPointsAgreeWithPlainAStar) {
  Rng rng(13, 0);
  for (const double density : {0.1, 0.3}) {
    std::vector<std::string> rows(60, std::string(70, '.'));
    for (auto& r : rows)
      for (char& c : r) c = rng.uniform(0, 1) < density ? '@' : '.';
    const GridWorld g = grid_from(rows);
    OctileSearch search(g);
    for (int t = 0; t < 300; ++t) {
      const Cell a{static_cast<int>(rng.uniform(0, 70)), static_cast<int>(rng.uniform(0, 60))};
      const Cell b{static_cast<int>(rng.uniform(0, 70)), static_cast<int>(rng.uniform(0, 60))};
      const double ref = search.distance_reference(a, b), jps = search.distance(a, b);
      if (std::isinf(ref)) {
        EXPECT_TRUE(std::isinf(jps));
      } else {
        EXPECT_NEAR(jps, ref, 1e-9) << a.i << "," << a.j << " -> " << b.i << "," << b.j;
      }
    }
  }
}

}  // namespace
}  // namespace rbfnav
