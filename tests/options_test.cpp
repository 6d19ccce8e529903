// Presets, --set parsing and validation: each impossible value is refused
// with a message naming its key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rbfnav/base/csv_format.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {
namespace {

// validate(o)'s message, or "valid".
std::string validate_error(const ExperimentOptions& o) {
  try {
    validate(o);
    return "valid";
  } catch (const OptionError& e) {
    return e.what();
  }
}

std::string validation_error(const std::string& key, const std::string& value) {
  ExperimentOptions o = preset_options("default");
  try {
    set_parameter(o, key, value);
  } catch (const OptionError& e) {
    return e.what();
  }
  return validate_error(o);
}

TEST(Options, PaperPresetHasThePapersValues) {
  const ExperimentOptions p = preset_options("paper");
  EXPECT_EQ(p.network.init_peak, 10.0);
  EXPECT_EQ(p.learner.reward_obstacle, -0.1);
  EXPECT_EQ(p.learner.reward_target, 2.5);
  EXPECT_EQ(p.learner.eta, 0.1);
  EXPECT_EQ(p.learner.gamma, 0.9);
  EXPECT_EQ(p.robot.steps_per_learning_step, 10);
  EXPECT_EQ(p.learner.stuck_check_interval, 500);
  EXPECT_EQ(p.robot.reflex_turn_degrees, 135.0);
  EXPECT_EQ(p.network.positive_width_ratio, 2.0);
  EXPECT_EQ(p.network.init, InitRule::Bump);
  EXPECT_EQ(p.learner.update, UpdateRule::Nearest);
  EXPECT_EQ(p.learner.lambda, 0.0);
  EXPECT_FALSE(p.learner.reachable_candidates);
  // Nothing the paper does not have: no planner, no Dyna sweeps, no
  // curriculum, no traces, no reflex-free candidates, the nearest-neuron
  // update; and every other parameter at the options' member initialisers
  // (the values the paper gives or leaves open), key by key.
  EXPECT_FALSE(p.learner.graph_planning);
  EXPECT_EQ(p.learner.planning_sweeps, 0);
  EXPECT_FALSE(p.curriculum.enabled);
  EXPECT_FALSE(p.learner.reflex_free_candidates);
  EXPECT_EQ(p.learner.horizon, 0.0);
  EXPECT_EQ(p.learner.bootstrap, BootstrapRule::Position);
  EXPECT_EQ(p.network.lattice_spacing, 1.0);
  EXPECT_TRUE(p.sensor.line_of_sight);
  EXPECT_EQ(parameter_values(p), parameter_values(ExperimentOptions{}));
  EXPECT_NO_THROW(validate(p));
  EXPECT_THROW(preset_options("fast"), OptionError);
}

TEST(Options, PresetsAreNamedForWhatTheyLearnFrom) {
  // model-free: the robot's own transitions and rewards only (no planner,
  // no Dyna, no curriculum); mapping: model-free plus graph planning on the
  // sensed map; default: the preset the measurements favour, by name.
  const ExperimentOptions mf = preset_options("model-free");
  EXPECT_FALSE(mf.learner.graph_planning);
  EXPECT_EQ(mf.learner.planning_sweeps, 0);
  EXPECT_FALSE(mf.curriculum.enabled);
  EXPECT_EQ(mf.network.init, InitRule::Optimistic);
  EXPECT_EQ(mf.learner.update, UpdateRule::Gradient);
  EXPECT_GT(mf.learner.lambda, 0.0);
  const ExperimentOptions mapping = preset_options("mapping");
  EXPECT_TRUE(mapping.learner.graph_planning);
  EXPECT_FALSE(mapping.curriculum.enabled);
  EXPECT_EQ(mapping.learner.planning_sweeps, 0);
  EXPECT_TRUE(mapping.learner.exploit_final_plan);
  EXPECT_FALSE(mf.learner.exploit_final_plan);
  ExperimentOptions def = preset_options("default");
  EXPECT_EQ(def.preset, "default");
  def.preset = kDefaultPreset;
  EXPECT_EQ(parameter_values(def), parameter_values(preset_options(kDefaultPreset)));
  for (const char* name : kPresetNames) EXPECT_NO_THROW(validate(preset_options(name))) << name;
}

TEST(Options, ImpossibleValuesNameTheirKey) {
  EXPECT_EQ(validation_error("learner.eta", "0"), "option 'learner.eta': must be in (0, 1], got 0");
  {  // reflex-free candidates extend the reachability test: without it, an error
    ExperimentOptions o = preset_options("paper");
    set_parameter(o, "learner.reflex_free_candidates", "true");
    EXPECT_EQ(validate_error(o), "option 'learner.reflex_free_candidates': needs "
                                 "learner.reachable_candidates=true (it extends that test)");
    EXPECT_EQ(validation_error("learner.reflex_free_candidates", "true"), "valid");  // default: reachable
    EXPECT_DOUBLE_EQ(o.candidate_reach(), 1.0 + 0.3 - 0.1);  // R + sensor range - speed
  }
  {  // batches are prioritized replay's: with uniform draws, an error
    ExperimentOptions o = preset_options("model-free");
    set_parameter(o, "learner.replay_order", "uniform");
    set_parameter(o, "learner.replay_batch", "64");
    EXPECT_EQ(validate_error(o), "option 'learner.replay_batch': batches prioritized replay only: with "
                                 "learner.replay_order=uniform it must be 1, got 64");
    EXPECT_EQ(validation_error("learner.replay_batch", "64"), "valid");  // default order: prioritized
    EXPECT_EQ(validation_error("learner.replay_batch", "0"), "option 'learner.replay_batch': must be from 1 to 4096, got 0");
  }
  EXPECT_EQ(validation_error("learner.eta", "1.5"), "option 'learner.eta': must be in (0, 1], got 1.5");
  EXPECT_EQ(validation_error("learner.eta", "1"), "valid");
  EXPECT_EQ(validation_error("learner.gamma", "1"), "option 'learner.gamma': must be in [0, 1), got 1");
  EXPECT_EQ(validation_error("learner.gamma", "-0.1"), "option 'learner.gamma': must be in [0, 1), got -0.1");
  EXPECT_EQ(validation_error("network.lattice_spacing", "0"),
            "option 'network.lattice_spacing': must be > 0, got 0");
  EXPECT_EQ(validation_error("network.lattice_spacing", "-2"),
            "option 'network.lattice_spacing': must be > 0, got -2");
  EXPECT_EQ(validation_error("robot.sensor_range", "0.05"),
            "option 'robot.sensor_range': must be >= robot.speed (0.1), got 0.05");
  EXPECT_EQ(validation_error("learner.candidates", "0"), "option 'learner.candidates': must be from 1 to 4096, got 0");
  EXPECT_EQ(validation_error("learner.candidates", "100000"),
            "option 'learner.candidates': must be from 1 to 4096, got 100000");
  EXPECT_EQ(validation_error("output.value_grid_points", "100000"),
            "option 'output.value_grid_points': must be from 2 to 4096, got 100000");
  EXPECT_EQ(validation_error("learner.horizon", "-1"), "option 'learner.horizon': must be >= 0, got -1");
  EXPECT_EQ(validation_error("sensor.range", "0"), "option 'sensor.range': must be > 0, got 0");
  EXPECT_EQ(validation_error("sensor.range", "-2"), "option 'sensor.range': must be > 0, got -2");
  EXPECT_EQ(validation_error("sensor.beams", "0"), "option 'sensor.beams': must be from 1 to 100000, got 0");
  EXPECT_EQ(validation_error("sensor.scan_spacing", "0"), "option 'sensor.scan_spacing': must be > 0, got 0");
  EXPECT_EQ(validation_error("sensor.scan_spacing", "-0.5"),
            "option 'sensor.scan_spacing': must be > 0, got -0.5");
  EXPECT_EQ(validation_error("sensor.range", "0.2"),
            "option 'robot.sensor_range': must be <= sensor.range (0.2): the reflex reads the range sensor, got 0.3");
  EXPECT_EQ(validation_error("learner.sensing_radius", "4"),
            "option 'learner.sensing_radius': unknown parameter");
  EXPECT_EQ(validation_error("learner.replan_steps_per_node", "-0.5"),
            "option 'learner.replan_steps_per_node': must be >= 0, got -0.5");
}

// validate() walks the table: every range the table states is enforced, at
// both ends, for every parameter (a range written but not checked fails here).
TEST(Options, EveryRangeOfTheTableIsEnforced) {
  int ranges = 0;
  for (const ParameterInfo& p : parameter_table()) {
    if (!p.range) continue;
    ++ranges;
    const bool integer = p.paper_preset.find_first_of(".e") == std::string::npos;
    const auto outside = [&](double bound, bool open, double step) {
      const double v = open ? bound : bound + step;
      return integer ? std::to_string(static_cast<long long>(v)) : format_double(v);
    };
    const std::string low = outside(p.range->lo, p.range->lo_open, -1);
    EXPECT_EQ(validation_error(p.key, low).rfind("option '" + p.key + "': must be", 0), 0u) << p.key << "=" << low;
    if (std::isfinite(p.range->hi)) {
      const std::string high = outside(p.range->hi, p.range->hi_open, 1);
      EXPECT_EQ(validation_error(p.key, high).rfind("option '" + p.key + "': must be", 0), 0u)
          << p.key << "=" << high;
    }
    EXPECT_EQ(validation_error(p.key, p.mapping_preset), "valid") << p.key;  // validation_error starts from mapping
  }
  EXPECT_GE(ranges, 40);
}

TEST(Options, HorizonSetsGammaFromTheMapsDiagonal) {
  // A 30 x 40 map (diagonal 50), R = 1: horizon 2 gives 1 - 1 / 100.
  const MapSpec map = parse_text_map("name box\nbounds 0 0 30 40\ntarget 15 20\n", "box");
  ExperimentOptions o = preset_options("default");
  EXPECT_EQ(options_for_map(o, map).learner.gamma, o.learner.gamma);  // horizon 0: as given
  o.learner.horizon = 2.0;
  EXPECT_DOUBLE_EQ(options_for_map(o, map).learner.gamma, 0.99);
  // The optimistic initial values use it: V_T = r_p / (1 - gamma) at the target.
  const PrbfNetwork net = make_initial_network(make_network_structure(map, o), map, o);
  EXPECT_NEAR(net.y(net.structure().layout().target_index()), 2.5 / 0.01, 1e-9);
  // A horizon too short for the map: gamma would be below 0.
  o.learner.horizon = 0.01;
  try {
    options_for_map(o, map);
    ADD_FAILURE() << "no error";
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("learner.horizon"), std::string::npos) << e.what();
  }
}

TEST(Options, SetParameterParsesAndRefuses) {
  ExperimentOptions o = preset_options("paper");
  set_parameter(o, "learner.update", "gradient");
  EXPECT_EQ(o.learner.update, UpdateRule::Gradient);
  set_parameter(o, "learner.reachable_candidates", "true");
  EXPECT_TRUE(o.learner.reachable_candidates);
  set_parameter(o, "seed", "18446744073709551615");
  EXPECT_EQ(o.seed, 18446744073709551615ull);
  auto message = [&](const std::string& k, const std::string& v) {
    try {
      set_parameter(o, k, v);
    } catch (const OptionError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("learner.etta", "0.1"),
            "option 'learner.etta': unknown parameter (did you mean learner.eta?)");
  EXPECT_EQ(message("learner.eta", "fast"), "option 'learner.eta': expected a number, got 'fast'");
  EXPECT_EQ(message("learner.eta", "0.1x"), "option 'learner.eta': expected a number, got '0.1x'");
  EXPECT_EQ(message("learner.candidates", "3.5"), "option 'learner.candidates': expected an integer, got '3.5'");
  EXPECT_EQ(message("learner.update", "all"), "option 'learner.update': expected nearest or gradient, got 'all'");
}

TEST(Options, EveryParameterRoundTrips) {
  const ExperimentOptions d = preset_options("default");
  ExperimentOptions p = preset_options("paper");
  for (const ParameterInfo& info : parameter_table()) set_parameter(p, info.key, get_parameter(d, info.key));
  EXPECT_EQ(parameter_values(p), parameter_values(d));
  EXPECT_NE(parameter_values(preset_options("paper")), parameter_values(d));
}

}  // namespace
}  // namespace rbfnav
