// The JSON of an evaluation summary, shared by `eval` and `bench-map`.
#pragma once

#include <nlohmann/json.hpp>

#include "rbfnav/evaluation.hpp"

namespace rbfnav::app {

/// success_rate, mean_path_ratio, worst_path_ratio, mean_reflexes,
/// min_clearance, and the other figures of `s`.
inline nlohmann::ordered_json summary_json(const EvalSummary& s) {
  nlohmann::ordered_json j;
  j["starts"] = s.starts;
  j["success_rate"] = s.success_rate;
  j["mean_path_ratio"] = s.mean_path_ratio;
  j["worst_path_ratio"] = s.worst_path_ratio;
  j["mean_straight_ratio"] = s.mean_straight_ratio;
  j["mean_path_length"] = s.mean_path_length;
  j["mean_shortest_path"] = s.mean_shortest_path;
  j["mean_straight_line"] = s.mean_straight_line;
  j["mean_reflexes"] = s.mean_reflexes;
  j["min_clearance"] = s.min_clearance;
  j["mean_min_clearance"] = s.mean_min_clearance;
  j["mean_learning_steps"] = s.mean_learning_steps;
  return j;
}

}  // namespace rbfnav::app
