// The robot body every controller steers (robot.hpp): speed, the reflex on
// the sensor's ray ahead, the straight run after it, the target radius.
#include "rbfnav/learning/robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rbfnav/world/text_map.hpp"

namespace rbfnav {
namespace {

// A 10 x 10 room with a wall from x = 5 to 6; the target at (8, 5).
MapSpec wall_room() { return parse_text_map("name wall\nbounds 0 0 10 10\ntarget 8 5\nrect 5 0 6 10\n", "wall"); }

TEST(Robot, MovesAtItsSpeedUntilTheRayAheadMeetsTheWallThenTurns) {
  const MapSpec map = wall_room();
  const RobotOptions o;  // speed 0.1, ray 0.3 ahead, 135 degree turns, 10 straight steps
  const RangeSensor sensor(map.world, SensorOptions{});
  Trajectory path;
  Robot robot(sensor, o, map.target, {4.05, 5.0}, &path);  // heading 0: toward the wall at x = 5
  Rng rng(3);
  int moves = 0;
  while (robot.step(rng) == Robot::Step::Moved) ++moves;
  // The ray (0.3) reaches the wall from x >= 4.7: 7 moves of 0.1 from
  // x = 4.05, then the reflex, in place.
  EXPECT_EQ(moves, 7);
  EXPECT_NEAR(robot.position().x, 4.75, 1e-9);
  EXPECT_EQ(robot.stats().reflexes, 1);
  EXPECT_EQ(robot.stats().simulation_steps, 8);
  EXPECT_NEAR(robot.stats().path_length, 0.7, 1e-9);
  EXPECT_NEAR(std::abs(robot.heading()), 135.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_EQ(robot.reflex_direction().x, 1.0);
  ASSERT_EQ(path.size(), 1u);  // a reflex records its point; moves are the controller's to record
  // The straight run: exactly robot.reflex_straight_steps steps counted off.
  int straight = 0;
  while (robot.going_straight()) {
    ASSERT_NE(robot.step(rng), Robot::Step::Reflex);
    ++straight;
    if (robot.count_straight_step()) break;
  }
  EXPECT_EQ(straight, o.reflex_straight_steps);
  EXPECT_FALSE(robot.going_straight());
  EXPECT_LT(robot.position().x, 4.75);  // it went back, away from the wall
}

TEST(Robot, ReachesTheTargetWithinItsRadiusAndNeverEntersTheWall) {
  const MapSpec map = wall_room();
  const RobotOptions o;
  const RangeSensor sensor(map.world, SensorOptions{});
  Robot robot(sensor, o, map.target, {7.05, 5.0}, nullptr);
  Rng rng(1);
  Robot::Step step = Robot::Step::Moved;
  while (step == Robot::Step::Moved) step = robot.step(rng);
  EXPECT_EQ(step, Robot::Step::Reached);
  EXPECT_TRUE(robot.stats().reached);
  // within target_radius 0.3 at the first step there: 7 moves, 0.25 away
  EXPECT_EQ(robot.stats().simulation_steps, 7);
  EXPECT_NEAR(distance(robot.position(), map.target), 0.25, 1e-9);
  // Driven at the wall from every side it never ends a step inside it.
  for (int k = 0; k < 16; ++k) {
    Robot r(sensor, o, map.target, {4.0, 5.0}, nullptr);
    r.set_heading(k * std::numbers::pi / 8);
    for (int s = 0; s < 500; ++s) {
      r.step(rng);
      ASSERT_FALSE(map.world->blocked(r.position())) << k << " " << s;
    }
  }
}

}  // namespace
}  // namespace rbfnav
