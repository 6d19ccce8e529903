// The potential field baseline: the pull toward the target, the push away
// from obstacles within the influence distance, and rollouts that reach
// the target in open space.
#include <gtest/gtest.h>

#include <cmath>

#include "rbfnav/learning/options.hpp"
#include "rbfnav/scoring/potential_field.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {
namespace {

MapSpec wall_map() {
  // A wall along y in [4, 5] from x = 0 to 6; target far to the right.
  return parse_text_map("bounds 0 0 20 10\ntarget 18 2\nrect 0 4 6 5\n", "wall.map");
}

TEST(PotentialField, PullsTowardTheTargetInOpenSpace) {
  const MapSpec m = wall_map();
  PotentialFieldOptions o;
  const Vec2 f = potential_field_force(m, o, {10, 2});
  EXPECT_NEAR(f.x, 1.0, 1e-12);
  EXPECT_NEAR(f.y, 0.0, 1e-12);
}

TEST(PotentialField, PushesAwayFromANearObstacle) {
  const MapSpec m = wall_map();
  PotentialFieldOptions o;
  // 0.25 below the wall: clearance 0.25 < d0 = 0.5; the wall pushes toward -y.
  const Vec2 p{3, 3.75};
  const Vec2 f = potential_field_force(m, o, p);
  const double d = 0.25;
  const double push = o.repulsive_gain * (1 / d - 1 / o.influence_distance) / (d * d);
  const Vec2 pull = (1.0 / distance(p, m.target)) * (m.target - p);
  EXPECT_NEAR(f.x, pull.x, 1e-6);
  EXPECT_NEAR(f.y, pull.y - push, 1e-6);
  o.repulsive_gain = 0;
  EXPECT_NEAR(potential_field_force(m, o, p).y, pull.y, 1e-12);
}

TEST(PotentialField, ReachesAVisibleTarget) {
  const MapSpec m = wall_map();
  ExperimentOptions o = preset_options("default");
  Rng rng(1, 0);
  Trajectory path;
  const EpisodeStats s = potential_field_rollout(m, o, {10, 8}, {100000, 1e9}, rng, &path);
  EXPECT_TRUE(s.reached);
  EXPECT_LT(s.path_length, distance({10, 8}, m.target) * 1.05);
  EXPECT_GT(path.size(), 10u);
  EXPECT_EQ(s.reflexes, 0);
}

}  // namespace
}  // namespace rbfnav
