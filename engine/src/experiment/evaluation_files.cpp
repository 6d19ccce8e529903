#include "rbfnav/experiment/evaluation_files.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace rbfnav {

std::string eval_summary_json(const EvalSummary& s) {
  nlohmann::ordered_json j;
  // Figures over successful rollouts: null where there is none.
  auto over_successes = [&](double v) { return s.successes > 0 ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
  j["starts"] = s.starts;
  j["successes"] = s.successes;
  j["success_rate"] = s.success_rate;
  j["mean_path_ratio"] = over_successes(s.mean_path_ratio);
  j["worst_path_ratio"] = over_successes(s.worst_path_ratio);
  j["mean_straight_ratio"] = over_successes(s.mean_straight_ratio);
  j["mean_path_length"] = over_successes(s.mean_path_length);
  j["mean_shortest_path"] = over_successes(s.mean_shortest_path);
  j["mean_straight_line"] = over_successes(s.mean_straight_line);
  j["mean_reflexes"] = s.mean_reflexes;
  j["min_clearance"] = s.min_clearance;
  j["mean_min_clearance"] = s.mean_min_clearance;
  j["mean_learning_steps"] = over_successes(s.mean_learning_steps);
  return j.dump(2);
}

std::string rollout_paths_csv(const EvalSummary& s) {
  std::string out = "rollout,point,x,y,success\n";
  char line[128];
  for (std::size_t r = 0; r < s.rollouts.size(); ++r) {
    const Rollout& ro = s.rollouts[r];
    for (std::size_t k = 0; k < ro.path.size(); ++k) {
      std::snprintf(line, sizeof line, "%zu,%zu,%.17g,%.17g,%d\n", r, k, ro.path[k].x, ro.path[k].y,
                    ro.success ? 1 : 0);
      out += line;
    }
  }
  return out;
}

}  // namespace rbfnav
