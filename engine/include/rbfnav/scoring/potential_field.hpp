// The potential field baseline the paper compares its trajectories with: an
// attractive conic potential toward the target plus the classic repulsive
// one of Khatib (1986) near obstacles. The robot is the learner's (Robot,
// robot.hpp): same speed, same obstacle reflex (turn 135 degrees, then
// straight), same target radius; only the heading comes from the field
// instead of V.
// Local minima (a U-shaped trap facing the target) hold it: that is the
// point of the comparison.
//
// Thread safety: reentrant; each rollout draws from the Rng its caller passes.
#pragma once

#include "rbfnav/learning/learner.hpp"

namespace rbfnav {

/// The field's force at p: k_a u_T + k_r (1/d - 1/d0) / d^2 grad d for
/// clearance d < d0 (grad d by central differences), else k_a u_T. Only its
/// direction steers the robot; 0 at the target.
Vec2 potential_field_force(const MapSpec& map, const PotentialFieldOptions& options, Vec2 p);

/// One rollout from `start` under the field, within `limits`; rng draws the
/// reflex turns. Fills the same statistics as a learner's greedy rollout
/// (learning_steps counts heading updates: every simulation step outside the
/// straight run after a reflex). trajectory: appended to if not null (the
/// start, each reflex, every simulation step, the end: the robot moves
/// straight between them). The field reads the ground-truth map: a baseline
/// that knows the map, not a learner.
EpisodeStats potential_field_rollout(const MapSpec& map, const ExperimentOptions& options, Vec2 start,
                                     const EpisodeLimits& limits, Rng& rng, Trajectory* trajectory);

}  // namespace rbfnav
