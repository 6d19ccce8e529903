#include "rbfnav/learning/options.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rbfnav/base/error.hpp"
#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {

ExperimentOptions preset_options(const std::string& name) {
  ExperimentOptions o;  // the struct's defaults are the paper preset
  o.preset = name;
  if (name == "paper") return o;
  const std::string rules = name == "default" ? kDefaultPreset : name;
  if (rules != "model-free" && rules != "mapping")
    throw OptionError("preset", "unknown preset '" + name + "' (default, paper, model-free or mapping)");
  // model-free: the departures that make TD learn from the robot's own
  // transitions (README, "The presets"; docs/learning.md measures each).
  o.network.init = InitRule::Optimistic;
  o.learner.reachable_candidates = true;
  o.learner.update = UpdateRule::Gradient;
  o.learner.eta = 0.5;
  o.learner.gamma = 0.99;
  o.learner.lambda = 0.9;
  o.learner.traces = TraceRule::Replacing;
  // A stuck robot escapes after 20 learning steps in place, not 500.
  o.learner.stuck_check_interval = 20;
  // Candidates the robot reaches without a reflex. model-free: env1 path /
  // straight line 1.10-1.13 over seeds 1-10 (1.12-1.26 without), no
  // reflexes; lak303d the same success (0.62 over seeds 1-3), 19 reflexes
  // per rollout, not 62. mapping: maze512-32-9 seed 1 the same success and
  // path ratio (1.00, 1.07), 1.8 reflexes per rollout, not 31; lak303d and
  // Berlin_0_256 seeds 1-4 the same success (0.975 / 0.996 against 0.983 /
  // 0.996), path ratios 1.129 / 1.115 against 1.150 / 1.125.
  o.learner.reflex_free_candidates = true;
  if (rules == "model-free") return o;
  // mapping: planning on the occupancy map its sensor builds. Its lattice is
  // finer, with narrower widths, so the network holds a value step across
  // walls 1 unit thick (env3).
  o.learner.graph_planning = true;
  o.learner.target_candidate = true;  // the planner values a target in sight
  o.network.lattice_spacing = 0.5;
  o.network.sigma_negative = 0.25;
  // The trained V leads along known ways, not to the unknown cells a
  // learning robot would explore (bench-map, 10 seeds x 3 targets x 20
  // starts: lak303d 0.980 -> 0.998, path ratio 1.100 -> 1.027;
  // Berlin_0_256 0.997 -> 1.000, 1.105 -> 1.014). Training is unchanged.
  o.learner.exploit_final_plan = true;
  return o;
}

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
  check(o.map.movingai_cell_size > 0, "map.movingai_cell_size",
        "must be > 0, got " + format_double(o.map.movingai_cell_size));
  const auto& n = o.network;
  const auto& r = o.robot;
  const auto& l = o.learner;
  const auto& e = o.eval;
  check(o.epochs >= 1, "epochs", "must be >= 1, got " + std::to_string(o.epochs));
  check(n.lattice_spacing > 0, "network.lattice_spacing", "must be > 0, got " + format_double(n.lattice_spacing));
  check(n.sigma_negative > 0, "network.sigma_negative", "must be > 0, got " + format_double(n.sigma_negative));
  check(n.positive_width_ratio > 0, "network.positive_width_ratio",
        "must be > 0, got " + format_double(n.positive_width_ratio));
  check(n.truncation_tolerance > 0 && n.truncation_tolerance < 1, "network.truncation_tolerance",
        "must be in (0, 1), got " + format_double(n.truncation_tolerance));
  check(n.init_sigma_scale > 0, "network.init_sigma_scale", "must be > 0, got " + format_double(n.init_sigma_scale));
  const SensorOptions& sn = o.sensor;
  check(std::isfinite(sn.range) && sn.range > 0, "sensor.range", "must be > 0 (map units), got " + format_double(sn.range));
  check(sn.beams >= 1 && sn.beams <= 100000, "sensor.beams", "must be in [1, 100000], got " + std::to_string(sn.beams));
  check(std::isfinite(sn.scan_spacing) && sn.scan_spacing > 0, "sensor.scan_spacing",
        "must be > 0 (map units), got " + format_double(sn.scan_spacing));
  check(r.speed > 0, "robot.speed", "must be > 0, got " + format_double(r.speed));
  check(r.steps_per_learning_step >= 1, "robot.steps_per_learning_step",
        "must be >= 1, got " + std::to_string(r.steps_per_learning_step));
  check(r.sensor_range >= r.speed, "robot.sensor_range",
        "must be >= robot.speed (" + format_double(r.speed) + "), got " + format_double(r.sensor_range));
  check(r.sensor_range <= sn.range, "robot.sensor_range",
        "must be <= sensor.range (" + format_double(sn.range) + "): the reflex reads the range sensor, got " +
            format_double(r.sensor_range));
  check(r.reflex_turn_degrees > 0 && r.reflex_turn_degrees <= 180, "robot.reflex_turn_degrees",
        "must be in (0, 180], got " + format_double(r.reflex_turn_degrees));
  check(r.reflex_straight_steps >= 1, "robot.reflex_straight_steps",
        "must be >= 1, got " + std::to_string(r.reflex_straight_steps));
  check(r.reward_radius >= 0, "robot.reward_radius", "must be >= 0, got " + format_double(r.reward_radius));
  check(r.reward_radius <= sn.range, "robot.reward_radius",
        "must be <= sensor.range (" + format_double(sn.range) + "): r_n comes from the range sensor, got " +
            format_double(r.reward_radius));
  check(r.target_radius > 0, "robot.target_radius", "must be > 0, got " + format_double(r.target_radius));
  // Upper bounds: each figure sizes work or memory per step or per run, and
  // past these nothing gains (a circle of R = 1 with 4096 candidates puts
  // them 0.0015 apart; a value grid of 4096 x 4096 is 16.8 million points).
  check(l.candidates >= 1 && l.candidates <= 4096, "learner.candidates",
        "must be from 1 to 4096, got " + std::to_string(l.candidates));
  check(l.eta > 0 && l.eta <= 1, "learner.eta", "must be in (0, 1], got " + format_double(l.eta));
  check(l.gamma >= 0 && l.gamma < 1, "learner.gamma", "must be in [0, 1), got " + format_double(l.gamma));
  check(!l.reflex_free_candidates || l.reachable_candidates, "learner.reflex_free_candidates",
        "needs learner.reachable_candidates=true (it extends that test)");
  check(!l.reachable_candidates || o.candidate_reach() <= sn.range, "learner.reachable_candidates",
        "tests rays of " + format_double(o.candidate_reach()) + " map units to the candidates, beyond sensor.range (" +
            format_double(sn.range) + ")");
  check(l.lambda >= 0 && l.lambda <= 1, "learner.lambda", "must be in [0, 1], got " + format_double(l.lambda));
  check(l.trace_threshold >= 0 && l.trace_threshold < 1, "learner.trace_threshold",
        "must be in [0, 1), got " + format_double(l.trace_threshold));
  check(l.stuck_check_interval >= 1, "learner.stuck_check_interval",
        "must be >= 1, got " + std::to_string(l.stuck_check_interval));
  check(l.stuck_threshold >= 0, "learner.stuck_threshold", "must be >= 0, got " + format_double(l.stuck_threshold));
  check(l.escape_steps >= 0, "learner.escape_steps", "must be >= 0, got " + std::to_string(l.escape_steps));
  check(l.max_epoch_length > 0, "learner.max_epoch_length", "must be > 0, got " + format_double(l.max_epoch_length));
  check(l.start_clearance >= 0, "learner.start_clearance", "must be >= 0, got " + format_double(l.start_clearance));
  check(l.start_min_distance >= 0, "learner.start_min_distance",
        "must be >= 0, got " + format_double(l.start_min_distance));
  const PotentialFieldOptions& pf = o.potential;
  check(pf.attractive_gain > 0, "potential.attractive_gain", "must be > 0, got " + format_double(pf.attractive_gain));
  check(pf.repulsive_gain >= 0, "potential.repulsive_gain", "must be >= 0, got " + format_double(pf.repulsive_gain));
  check(pf.influence_distance > 0, "potential.influence_distance",
        "must be > 0, got " + format_double(pf.influence_distance));
  check(e.starts >= 1, "eval.starts", "must be >= 1, got " + std::to_string(e.starts));
  check(e.budget_factor >= 1, "eval.budget_factor", "must be >= 1, got " + format_double(e.budget_factor));
  check(e.budget_extra_steps >= 0, "eval.budget_extra_steps",
        "must be >= 0, got " + format_double(e.budget_extra_steps));
  check(o.search.cache_margin >= 0, "search.cache_margin", "must be >= 0, got " + format_double(o.search.cache_margin));
  check(o.search.parallel_threshold >= 0, "search.parallel_threshold",
        "must be >= 0, got " + std::to_string(o.search.parallel_threshold));
  check(l.planning_sweeps >= 0, "learner.planning_sweeps", "must be >= 0, got " + std::to_string(l.planning_sweeps));
  check(l.planning_step > 0 && l.planning_step <= 1, "learner.planning_step",
        "must be in (0, 1], got " + format_double(l.planning_step));
  check(std::isfinite(l.horizon) && l.horizon >= 0, "learner.horizon", "must be >= 0, got " + format_double(l.horizon));
  check(std::isfinite(l.replan_steps_per_node) && l.replan_steps_per_node >= 0, "learner.replan_steps_per_node",
        "must be >= 0, got " + format_double(l.replan_steps_per_node));
  const CurriculumOptions& c = o.curriculum;
  check(c.initial_radius > 0, "curriculum.initial_radius", "must be > 0, got " + format_double(c.initial_radius));
  check(c.growth > 1, "curriculum.growth", "must be > 1, got " + format_double(c.growth));
  check(c.window >= 1, "curriculum.window", "must be >= 1, got " + std::to_string(c.window));
  check(c.success_rate > 0 && c.success_rate <= 1, "curriculum.success_rate",
        "must be in (0, 1], got " + format_double(c.success_rate));
  check(o.output.value_grid_points >= 2 && o.output.value_grid_points <= 4096, "output.value_grid_points",
        "must be from 2 to 4096, got " + std::to_string(o.output.value_grid_points));
}

}  // namespace rbfnav
