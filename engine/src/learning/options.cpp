#include "rbfnav/learning/options.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rbfnav/base/csv_format.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/learning/parameters.hpp"

namespace rbfnav {

namespace {

void check(bool ok, const char* key, const std::string& message) {
  if (!ok) throw OptionError(key, message);
}

}  // namespace

long ExperimentOptions::max_epoch_simulation_steps(double diagonal) const {
  return std::max(1L, std::lround(learner.max_epoch_length * diagonal / robot.speed));
}

void validate(const ExperimentOptions& o) {
  parse_target_option(o.map.target);
  // Each parameter's own range: the table's (parameters.cpp).
  check_parameter_ranges(o);
  // What relates one parameter to another.
  const RobotOptions& r = o.robot;
  const SensorOptions& sn = o.sensor;
  check(r.sensor_range >= r.speed, "robot.sensor_range",
        "must be >= robot.speed (" + format_double(r.speed) + "), got " + format_double(r.sensor_range));
  check(r.sensor_range <= sn.range, "robot.sensor_range",
        "must be <= sensor.range (" + format_double(sn.range) + "): the reflex reads the range sensor, got " +
            format_double(r.sensor_range));
  check(r.reward_radius <= sn.range, "robot.reward_radius",
        "must be <= sensor.range (" + format_double(sn.range) + "): r_n comes from the range sensor, got " +
            format_double(r.reward_radius));
  const LearnerOptions& l = o.learner;
  check(!l.reflex_free_candidates || l.reachable_candidates, "learner.reflex_free_candidates",
        "needs learner.reachable_candidates=true (it extends that test)");
  check(l.replay_batch == 1 || l.replay_order == ReplayOrder::Prioritized, "learner.replay_batch",
        "batches prioritized replay only: with learner.replay_order=uniform it must be 1, got " +
            std::to_string(l.replay_batch));
  check(l.replay_interval == 0 || l.replay_budget > 0.0, "learner.replay_interval",
        "replays during the epoch only with learner.replay_budget > 0, got " + std::to_string(l.replay_interval));
  check(!l.reachable_candidates || o.candidate_reach() <= sn.range, "learner.reachable_candidates",
        "tests rays of " + format_double(o.candidate_reach()) + " map units to the candidates, beyond sensor.range (" +
            format_double(sn.range) + ")");
}

}  // namespace rbfnav
