#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <optional>

#include "commands.hpp"
#include "eval_summary_json.hpp"
#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/experiment/evaluation_files.hpp"
#include "rbfnav/scoring/evaluation.hpp"
#include "rbfnav/experiment/model_io.hpp"
#include "rbfnav/learning/parameters.hpp"

namespace rbfnav::app {

namespace {
struct EvalFlags {
  std::string model;
  int starts = 0;
  CLI::Option* starts_flag = nullptr;
  std::uint64_t seed = 1000;
  bool initial = false;
  std::string policy = "learned";
  std::string map;
  bool details = false;
  std::string paths;
  std::vector<std::string> sets;
};
// The evaluation's options: the model's (loaded into m) or the default
// preset's with --map, then --set (with a model, eval.* and potential.*
// only) and --starts; validated.
ExperimentOptions eval_options(const EvalFlags& f, std::optional<LoadedModel>& m) {
  const bool learned = f.policy == "learned";
  if (f.model.empty() && (learned || f.map.empty()))
    throw OptionError("--model", learned ? "the learned policy needs --model DIR" : "give --model DIR or --map FILE");
  if (!f.model.empty() && !f.map.empty())
    throw OptionError("--map", "the model names its map: give --model or --map, not both");
  ExperimentOptions options = preset_options("default");
  if (!f.model.empty()) {
    m.emplace(load_model(f.model));
    options = m->options;
  }
  for (const std::string& s : f.sets) {
    const auto eq = s.find('=');
    const std::string key = eq == std::string::npos ? s : s.substr(0, eq);
    if (eq == std::string::npos) throw OptionError(key, "--set takes KEY=VALUE");
    if (m && !evaluation_key(key))
      throw OptionError(key, "with --model, --set takes eval.* or potential.* (the rest is the model's)");
    set_parameter(options, key, s.substr(eq + 1));
  }
  if (f.starts_flag->count() > 0) options.eval.starts = f.starts;
  validate(options);
  return options;
}

// --details: every rollout's figures.
nlohmann::ordered_json rollouts_json(const EvalSummary& s) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const Rollout& r : s.rollouts) {
    nlohmann::ordered_json escaped_at = nlohmann::ordered_json::array();
    for (const Vec2& p : r.stats.escaped_at) escaped_at.push_back({p.x, p.y});
    rows.push_back({{"start", {r.stats.start.x, r.stats.start.y}},
                    {"success", r.success},
                    {"reached", r.stats.reached},
                    {"path_length", r.stats.path_length},
                    {"shortest_path", r.shortest},
                    {"path_ratio", r.success ? nlohmann::ordered_json(r.path_ratio) : nlohmann::ordered_json()},
                    {"points", r.path.size()},
                    {"budget", r.budget},
                    {"reflexes", r.stats.reflexes},
                    {"escapes", r.stats.escapes},
                    {"escaped_at", escaped_at},
                    {"min_clearance", r.stats.min_clearance}});
  }
  return rows;
}

}  // namespace

Command add_eval_command(CLI::App& app) {
  auto f = std::make_shared<EvalFlags>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "greedy rollouts of a learned network, without learning; JSON to stdout");
  cmd->add_option("--model", f->model, "a `rbfnav train` output folder (its map and parameters)");
  cmd->add_option("--policy", f->policy, "learned (greedy on the model's V), potential_field (the baseline) or dstar_lite (the "
                  "incremental planner baseline, on its first traversal from each start)")
      ->check(CLI::IsMember({"learned", "potential_field", "dstar_lite"}))
      ->capture_default_str();
  cmd->add_option("--map", f->map,
                  "with a baseline policy and no --model: the map (default parameters, --set any key)");
  f->starts_flag = cmd->add_option("--starts", f->starts, "random free starts (default: eval.starts, 100)");
  cmd->add_option("--seed", f->seed, "seed of the starts and the rollouts")
      ->check(unsigned_integer())
      ->capture_default_str();
  cmd->add_flag("--initial", f->initial,
                "evaluate the network before learning (same map and parameters) instead");
  cmd->add_flag("--details", f->details,
                "add every rollout (start, success, path length and ratio, reflexes, where it escaped) to the JSON");
  cmd->add_option("--paths", f->paths,
                  "write every rollout's path (the points it moved straight between) to this CSV file: "
                  "rollout,point,x,y,success")
      ->check(non_empty_path());
  cmd->add_option("--set", f->sets,
                  "override a parameter, KEY=VALUE (repeatable): eval.* and potential.* with a model, any without");
  return [f] {
    std::optional<LoadedModel> m;
    const ExperimentOptions options = eval_options(*f, m);
    const MapSpec map = m ? m->map : load_map(f->map, options.map);
    const bool learned = f->policy == "learned";
    EvalSummary s;
    if (learned) {
      const PrbfNetwork net = f->initial ? make_initial_network(m->network.shared_structure(), map, options)
                                         : m->network;
      s = evaluate(net, map, options, f->seed);
    } else if (f->policy == "potential_field") {
      s = evaluate_potential_field(map, options, f->seed);
    } else {
      s = evaluate_dstar_lite(map, options, f->seed);
    }
    nlohmann::ordered_json j;
    j["map"] = map.path;
    j["target"] = {map.target.x, map.target.y};
    j["policy"] = f->policy;
    if (learned) j["network"] = f->initial ? "initial" : "learned";
    j["seed"] = f->seed;
    j.update(summary_json(s));
    j["budget"] = get_parameter(options, "eval.budget_factor") + " * shortest path + " +
                  get_parameter(options, "eval.budget_extra_steps") + " * R";
    if (f->details) j["rollouts"] = rollouts_json(s);
    if (!f->paths.empty()) write_file_atomic(f->paths, rollout_paths_csv(s));
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  };
}

}  // namespace rbfnav::app
