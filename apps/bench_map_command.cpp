// rbfnav bench-map: learn and score on a benchmark map. For each of G
// targets (goals of the scenario file, or sampled), learn N epochs from a
// fresh network, then evaluate M seeded starts joined to the target, with
// the learned policy and with the potential field baseline; and the D*
// Lite baseline (dstar_lite_robot.hpp), driven over as many training starts
// as the learner's epochs, then evaluated from the same starts on its first
// traversal (knowing nothing) and with what it mapped. All scored against
// the any-angle shortest path.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "eval_summary_json.hpp"
#include "experiment_flags.hpp"
#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/scoring/dstar_lite_robot.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/scoring/evaluation.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/world/movingai_map.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/sensed_graph_planner.hpp"

namespace rbfnav::app {

namespace {

struct BenchMapFlags {
  std::string map;
  std::string scen;
  int goals = 2;
  int epochs = 100;
  int starts = 20;
  std::uint64_t seed = 1;
  std::string out;
  bool quiet = false;
  bool no_baselines = false;
  ExperimentFlags experiment;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Decisions (learning steps: greedy searches, or D* Lite replans) of an
// evaluation's rollouts.
double decisions(const EvalSummary& s) {
  double n = 0;
  for (const Rollout& r : s.rollouts) n += static_cast<double>(r.stats.learning_steps);
  return n;
}

// An evaluation, timed: its summary JSON with decisions per second.
nlohmann::ordered_json timed_json(const EvalSummary& s, double seconds) {
  nlohmann::ordered_json j = summary_json(s);
  j["eval_seconds"] = seconds;
  j["decisions_per_second"] = seconds > 0 ? decisions(s) / seconds : 0.0;
  return j;
}

// Pools per-target summaries (equal starts each) into one.
struct Pool {
  double starts = 0, successes = 0, path_ratio_sum = 0, worst = 0, reflexes = 0, min_clearance = 1e300;
  double train_seconds = 0, learning_steps = 0, train_distance = 0, eval_seconds = 0, eval_decisions = 0;
  void add(const EvalSummary& s, double seconds) {
    eval_seconds += seconds;
    eval_decisions += decisions(s);
    const double ok = s.success_rate * s.starts;
    starts += s.starts;
    successes += ok;
    path_ratio_sum += s.mean_path_ratio * ok;
    worst = std::max(worst, s.worst_path_ratio);
    reflexes += s.mean_reflexes * s.starts;
    min_clearance = std::min(min_clearance, s.min_clearance);
  }
  nlohmann::ordered_json json(bool learned) const {
    nlohmann::ordered_json j;
    j["success_rate"] = starts > 0 ? successes / starts : 0.0;
    // Over successful rollouts: null where there is none.
    j["mean_path_ratio"] = successes > 0 ? nlohmann::ordered_json(path_ratio_sum / successes) : nlohmann::ordered_json();
    j["worst_path_ratio"] = successes > 0 ? nlohmann::ordered_json(worst) : nlohmann::ordered_json();
    j["mean_reflexes"] = starts > 0 ? reflexes / starts : 0.0;
    j["min_clearance"] = min_clearance;
    j["eval_decisions_per_second"] = eval_seconds > 0 ? eval_decisions / eval_seconds : 0.0;
    if (learned) {
      j["train_seconds"] = train_seconds;
      j["train_distance"] = train_distance;
      j["learning_steps_per_second"] = train_seconds > 0 ? learning_steps / train_seconds : 0.0;
    }
    return j;
  }
};

// The targets: the scenario's goals, else the map's own and G - 1 sampled.
std::vector<Vec2> bench_targets(const BenchMapFlags& f, const MapSpec& base, const GridWorld* grid,
                                const ExperimentOptions& o) {
  if (!f.scen.empty()) {
    if (!grid) throw OptionError("--scen", "scenario files go with MovingAI grid maps");
    return scenario_goal_targets(f.scen, *grid, f.goals);
  }
  std::vector<Vec2> targets;
  Rng rng(f.seed, /*stream=*/7);
  for (int g = 0; g < f.goals; ++g)
    targets.push_back(g == 0 ? base.target : base.world->sample_free(rng, o.learner.start_clearance, base.target, 0.0));
  return targets;
}

// The learner on one target: trained, then evaluated.
struct LearnedRun {
  EvalSummary eval;
  double eval_seconds = 0, train_seconds = 0, train_distance = 0;
  long learning_steps = 0;
  int epochs_reached = 0;
  bool mapped = false;  // graph planning: the unsensed counts below hold
  int unsensed_starts = 0, unsensed_successes = 0;
  std::size_t neurons = 0, network_bytes = 0;  // the network's size
};

LearnedRun learn_and_evaluate(const MapSpec& map, const ExperimentOptions& o, const AnyAngleField& field,
                              std::uint64_t eval_seed) {
  LearnedRun run;
  auto structure = make_network_structure(map, o);
  run.neurons = structure->layout().size();
  run.network_bytes = structure->memory_bytes() + run.neurons * sizeof(double);
  Learner learner(map, structure, o);
  const auto t_train = std::chrono::steady_clock::now();
  for (int e = 0; e < o.epochs; ++e) {
    const EpisodeStats s = learner.run_epoch();
    run.learning_steps += s.learning_steps;
    run.train_distance += s.path_length;
    run.epochs_reached += s.reached;
  }
  learner.finish_training();
  run.train_seconds = seconds_since(t_train);
  const auto t_eval = std::chrono::steady_clock::now();
  run.eval = evaluate(learner.network(), map, o, eval_seed, &field);
  run.eval_seconds = seconds_since(t_eval);
  if (const SensedGraphPlanner* g = learner.graph_planner()) {
    // Where the learned policy failed: evaluation starts in cells training
    // never sensed (V there is still the optimistic initial value) against
    // the rest.
    run.mapped = true;
    for (const Rollout& roll : run.eval.rollouts)
      if (g->cell_at(roll.stats.start) == SensedGraphPlanner::Cell::Unknown) {
        ++run.unsensed_starts;
        run.unsensed_successes += roll.success;
      }
  }
  return run;
}

// D* Lite on one target: driven over as many training starts as the
// learner's epochs (drawn as epochs draw them), then evaluated from the
// evaluation's starts on its first traversal and with what it mapped.
struct DStarRun {
  EvalSummary first, mapped;
  double first_seconds = 0, mapped_seconds = 0, train_seconds = 0, train_distance = 0;
  int epochs_reached = 0;
  std::size_t blocked_cells = 0, expansions = 0;
};

DStarRun dstar_lite_baseline(const MapSpec& map, const ExperimentOptions& o, const AnyAngleField& field,
                             std::uint64_t seed, std::size_t t, std::uint64_t eval_seed) {
  DStarRun run;
  const ExperimentOptions run_options = options_for_map(o, map);
  const RangeSensor sensor(map.world, run_options.sensor);
  DStarLiteRobot dstar(sensor, map.target, DStarLiteOptions::from(run_options));
  const Box bounds = map.world->bounds();
  const EpisodeLimits epoch_limits{run_options.max_epoch_simulation_steps(std::hypot(bounds.width(), bounds.height())),
                                   std::numeric_limits<double>::infinity()};
  Rng dstar_rng(seed, /*stream=*/11 + t);
  const auto t_train = std::chrono::steady_clock::now();
  for (const Vec2& start : draw_starts(map, run_options, o.epochs, seed * 1000 + 500 + t)) {
    const EpisodeStats s = dstar.run(start, epoch_limits, dstar_rng);
    run.train_distance += s.path_length;
    run.epochs_reached += s.reached;
  }
  run.train_seconds = seconds_since(t_train);
  auto t_eval = std::chrono::steady_clock::now();
  run.first = evaluate_dstar_lite(map, run_options, eval_seed, &field);
  run.first_seconds = seconds_since(t_eval);
  t_eval = std::chrono::steady_clock::now();
  run.mapped = evaluate_dstar_lite(map, run_options, eval_seed, &field, &dstar);
  run.mapped_seconds = seconds_since(t_eval);
  run.blocked_cells = dstar.blocked_cells();
  run.expansions = dstar.expansions();
  return run;
}

// One target's entry of the JSON.
// pf, d: null without the baselines (their entries left out).
nlohmann::ordered_json target_json(Vec2 target, const LearnedRun& rl, const EvalSummary* pf, const DStarRun* d,
                                   double field_seconds) {
  nlohmann::ordered_json j;
  j["target"] = {target.x, target.y};
  j["epochs_reached"] = rl.epochs_reached;
  j.update(timed_json(rl.eval, rl.eval_seconds));
  j["train_seconds"] = rl.train_seconds;
  j["train_distance"] = rl.train_distance;
  j["learning_steps_per_second"] = rl.train_seconds > 0 ? rl.learning_steps / rl.train_seconds : 0.0;
  j["shortest_path_seconds"] = field_seconds;
  if (rl.mapped) {
    j["unsensed_starts"] = rl.unsensed_starts;
    j["unsensed_successes"] = rl.unsensed_successes;
  }
  if (pf) j["potential_field"] = summary_json(*pf);
  if (!d) return j;
  nlohmann::ordered_json dj;
  dj["train_epochs_reached"] = d->epochs_reached;
  dj["train_distance"] = d->train_distance;
  dj["train_seconds"] = d->train_seconds;
  dj["blocked_cells"] = d->blocked_cells;
  dj["expansions"] = d->expansions;
  dj["first_traversal"] = timed_json(d->first, d->first_seconds);
  dj["after_training"] = timed_json(d->mapped, d->mapped_seconds);
  j["dstar_lite"] = dj;
  return j;
}

// The whole JSON: the map, the settings, the pooled figures, the targets.
struct BenchTotals {
  Pool rl, pf, dstar_first, dstar_mapped;
  bool mapped = false;
  int unsensed_starts = 0, unsensed_successes = 0;
  std::size_t neurons = 0, network_bytes = 0;

  // potential, d: null without the baselines.
  void add(const LearnedRun& learned, const EvalSummary* potential, const DStarRun* d) {
    rl.add(learned.eval, learned.eval_seconds);
    rl.train_seconds += learned.train_seconds;
    rl.learning_steps += static_cast<double>(learned.learning_steps);
    rl.train_distance += learned.train_distance;
    if (potential) pf.add(*potential, 0.0);
    if (d) {
      dstar_first.add(d->first, d->first_seconds);
      dstar_mapped.add(d->mapped, d->mapped_seconds);
      dstar_mapped.train_seconds += d->train_seconds;
      dstar_mapped.train_distance += d->train_distance;
    }
    mapped |= learned.mapped;
    unsensed_starts += learned.unsensed_starts;
    unsensed_successes += learned.unsensed_successes;
    neurons = learned.neurons;  // the last target's (the same lattice on every target)
    network_bytes = learned.network_bytes;
  }
};

nlohmann::ordered_json bench_json(const BenchMapFlags& f, const MapSpec& base, const GridWorld* grid,
                                  const ExperimentOptions& o, double load_seconds, const BenchTotals& totals,
                                  const nlohmann::ordered_json& per_target) {
  nlohmann::ordered_json j;
  j["map"] = base.path;
  if (!f.scen.empty()) j["scenario"] = std::filesystem::absolute(f.scen).lexically_normal().string();
  if (grid) {
    j["width"] = grid->width();
    j["height"] = grid->height();
    j["cell_size"] = grid->cell_size();
    j["free_cells"] = grid->free_cells();
    j["world_bytes"] = grid->memory_bytes();
  }
  j["load_seconds"] = load_seconds;
  j["neurons"] = totals.neurons;
  j["network_bytes"] = totals.network_bytes;
  j["preset"] = o.preset;
  j["epochs"] = o.epochs;
  j["starts_per_target"] = o.eval.starts;
  j["seed"] = f.seed;
  j.update(totals.rl.json(true));
  if (totals.mapped) {
    j["unsensed_starts"] = totals.unsensed_starts;
    j["unsensed_successes"] = totals.unsensed_successes;
  }
  j["targets"] = per_target;
  if (f.no_baselines) return j;
  j["potential_field"] = totals.pf.json(false);
  nlohmann::ordered_json d;
  d["first_traversal"] = totals.dstar_first.json(false);
  d["after_training"] = totals.dstar_mapped.json(false);
  d["train_seconds"] = totals.dstar_mapped.train_seconds;
  d["train_distance"] = totals.dstar_mapped.train_distance;
  j["dstar_lite"] = d;
  return j;
}

}  // namespace

Command add_bench_map_command(CLI::App& app) {
  auto f = std::make_shared<BenchMapFlags>();
  CLI::App* cmd = app.add_subcommand(
      "bench-map", "learn on a benchmark map for G targets, score RL, the potential field and D* Lite; JSON to stdout");
  cmd->add_option("--map", f->map, "map file (MovingAI .map, ROS .yaml, text .map) or name")->required();
  cmd->add_option("--scen", f->scen, "MovingAI scenario file: targets are its goals (default: sampled)");
  cmd->add_option("--goals", f->goals, "targets G")->check(at_least(1))->capture_default_str();
  cmd->add_option("--epochs", f->epochs, "learning epochs per target")->check(at_least(0))->capture_default_str();
  cmd->add_option("--starts", f->starts, "evaluation starts per target")->check(at_least(1))->capture_default_str();
  cmd->add_option("--seed", f->seed, "seed of learning, sampled targets and starts")
      ->check(unsigned_integer())
      ->capture_default_str();
  cmd->add_option("--out", f->out, "also write the JSON to this file")->check(non_empty_path());
  cmd->add_flag("--quiet", f->quiet, "no progress lines");
  cmd->add_flag("--no-baselines", f->no_baselines,
                "score the learned policy only (no potential field, no D* Lite: their entries are left out)");
  f->experiment.add_to(*cmd);
  return [f] {
    ExperimentOptions o = f->experiment.options();
    o.epochs = f->epochs;
    o.seed = f->seed;
    o.eval.starts = f->starts;
    validate(o);
    const auto t_load = std::chrono::steady_clock::now();
    const MapSpec base = load_map(f->map, o.map);
    const double load_seconds = seconds_since(t_load);
    const auto* grid = dynamic_cast<const GridWorld*>(base.world.get());
    const std::vector<Vec2> targets = bench_targets(*f, base, grid, o);
    BenchTotals totals;
    nlohmann::ordered_json per_target = nlohmann::ordered_json::array();
    for (std::size_t t = 0; t < targets.size(); ++t) {
      MapSpec map = base;
      map.target = targets[t];
      const auto t_field = std::chrono::steady_clock::now();
      const AnyAngleField field = AnyAngleField::for_map(map);
      const double field_seconds = seconds_since(t_field);
      const std::uint64_t eval_seed = f->seed * 1000 + t;
      const LearnedRun rl = learn_and_evaluate(map, o, field, eval_seed);
      std::optional<EvalSummary> pf;
      std::optional<DStarRun> d;
      if (!f->no_baselines) {
        pf = evaluate_potential_field(map, o, eval_seed, &field);
        d = dstar_lite_baseline(map, o, field, f->seed, t, eval_seed);
      }
      totals.add(rl, pf ? &*pf : nullptr, d ? &*d : nullptr);
      per_target.push_back(target_json(map.target, rl, pf ? &*pf : nullptr, d ? &*d : nullptr, field_seconds));
      if (!f->quiet) {
        std::fprintf(stderr, "target %zu/%zu (%.1f, %.1f): %d/%d epochs reached, RL success %.2f path ratio %.3f, ",
                     t + 1, targets.size(), map.target.x, map.target.y, rl.epochs_reached, o.epochs,
                     rl.eval.success_rate, rl.eval.mean_path_ratio);
        if (d)
          std::fprintf(stderr, "potential field success %.2f path ratio %.3f, D* Lite first %.2f / %.3f, mapped %.2f / %.3f, ",
                       pf->success_rate, pf->mean_path_ratio, d->first.success_rate, d->first.mean_path_ratio,
                       d->mapped.success_rate, d->mapped.mean_path_ratio);
        std::fprintf(stderr, "%.1f s\n", rl.train_seconds);
      }
    }
    const std::string text = bench_json(*f, base, grid, o, load_seconds, totals, per_target).dump(2) + "\n";
    if (!f->out.empty()) write_file_atomic(f->out, text);
    std::fputs(text.c_str(), stdout);
    return 0;
  };
}

}  // namespace rbfnav::app
