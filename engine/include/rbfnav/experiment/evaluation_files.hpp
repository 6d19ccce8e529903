// An evaluation's figures and paths as the files eval, bench-map and sweep
// write: eval.json's summary object and paths.csv.
#pragma once

#include <string>

#include "rbfnav/scoring/evaluation.hpp"

namespace rbfnav {

/// The summary's figures as a JSON object (no rollouts): starts,
/// successes, success_rate, mean_path_ratio, worst_path_ratio,
/// mean_straight_ratio, mean_path_length, mean_shortest_path,
/// mean_straight_line, mean_reflexes, min_clearance, mean_min_clearance,
/// mean_learning_steps. Figures over successful rollouts are null where
/// there is none.
std::string eval_summary_json(const EvalSummary& s);

/// Every rollout's path as CSV: a header line "rollout,point,x,y,success",
/// then one line per point (rollout and point numbered from 0, x and y in
/// map units, success 0 or 1: the rollout's).
std::string rollout_paths_csv(const EvalSummary& s);

}  // namespace rbfnav
