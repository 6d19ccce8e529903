#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rbfnav/error.hpp"
#include "rbfnav/evaluation.hpp"
#include "rbfnav/model_io.hpp"
#include "rbfnav/parameters.hpp"

namespace rbfnav::app {

namespace {
struct EvalFlags {
  std::string model;
  int starts = 0;
  CLI::Option* starts_flag = nullptr;
  std::uint64_t seed = 1000;
  bool initial = false;
  bool details = false;
  std::vector<std::string> sets;
};
}  // namespace

Command add_eval_command(CLI::App& app) {
  auto f = std::make_shared<EvalFlags>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "greedy rollouts of a learned network, without learning; JSON to stdout");
  cmd->add_option("--model", f->model, "a `rbfnav train` output folder")->required();
  f->starts_flag = cmd->add_option("--starts", f->starts, "random free starts (default: eval.starts, 100)");
  cmd->add_option("--seed", f->seed, "seed of the starts and the rollouts")
      ->check(unsigned_integer())
      ->capture_default_str();
  cmd->add_flag("--initial", f->initial,
                "evaluate the network before learning (same map and parameters) instead");
  cmd->add_flag("--details", f->details, "add every rollout (start, reached, path, reflexes) to the JSON");
  cmd->add_option("--set", f->sets, "override an eval.* parameter, KEY=VALUE (repeatable)");
  return [f] {
    LoadedModel m = load_model(f->model);
    for (const std::string& s : f->sets) {
      const auto eq = s.find('=');
      const std::string key = eq == std::string::npos ? s : s.substr(0, eq);
      if (eq == std::string::npos || key.rfind("eval.", 0) != 0)
        throw OptionError(key, "eval --set takes eval.KEY=VALUE");
      set_parameter(m.options, key, s.substr(eq + 1));
    }
    if (f->starts_flag->count() > 0) m.options.eval.starts = f->starts;
    validate(m.options);
    const PrbfNetwork net = f->initial ? make_initial_network(m.network.shared_structure(), m.map, m.options)
                                       : m.network;
    const EvalSummary s = evaluate(net, m.map, m.options, f->seed);
    nlohmann::ordered_json j;
    j["map"] = m.map.path;
    j["network"] = f->initial ? "initial" : "learned";
    j["seed"] = f->seed;
    j["starts"] = s.starts;
    j["success_rate"] = s.success_rate;
    j["mean_path_length"] = s.mean_path_length;
    j["mean_straight_line"] = s.mean_straight_line;
    j["mean_path_ratio"] = s.mean_path_ratio;
    j["mean_reflexes"] = s.mean_reflexes;
    j["min_clearance"] = s.min_clearance;
    j["mean_min_clearance"] = s.mean_min_clearance;
    j["mean_learning_steps"] = s.mean_learning_steps;
    j["budget"] = get_parameter(m.options, "eval.budget_factor") + " * straight line + " +
                  get_parameter(m.options, "eval.budget_extra_steps") + " * R";
    if (f->details) {
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      for (const Rollout& r : s.rollouts)
        rows.push_back({{"start", {r.stats.start.x, r.stats.start.y}},
                        {"success", r.success},
                        {"reached", r.stats.reached},
                        {"path_length", r.stats.path_length},
                        {"budget", r.budget},
                        {"reflexes", r.stats.reflexes},
                        {"escapes", r.stats.escapes},
                        {"min_clearance", r.stats.min_clearance}});
      j["rollouts"] = rows;
    }
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  };
}

}  // namespace rbfnav::app
