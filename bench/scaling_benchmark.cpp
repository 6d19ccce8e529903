// The scaling run: for one network size (neurons, on the command line), on a
// room of that size (bench_maps.hpp), with the default parameters, one core:
//   index build time, ns per V(x) at random points, ns per greedy search
//   (per-candidate, one gather, cached), learning steps per second, bytes of
//   the shared structure and of a run's state, and the peak resident memory.
// Prints one JSON object. Each size runs in its own process (bench/run.sh),
// so the peak memory is that size's own.
//   usage: scaling_benchmark NEURONS [SECONDS_PER_FIGURE [learn[=FIGURE]|runs=R]] [KEY=VALUE ...]
//   ("learn": the learning figures only, for profiling, or only one of them
//   with FIGURE obstacles, open or online; "runs=R": only R runs
//   sharing one structure, an epoch each, for the memory figure; KEY=VALUE:
//   parameters)
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_maps.hpp"
#include "rbfnav/learning/candidate_search.hpp"
#include "rbfnav/kernels/gaussian_sums.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/sensed_graph_planner.hpp"

using namespace rbfnav;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Median over 5 rounds of ns per call of f, each round >= budget / 5 seconds.
template <class F>
double median_ns(double budget, F&& f) {
  std::vector<double> rounds;
  for (int r = 0; r < 5; ++r) {
    long calls = 0;
    const auto t0 = Clock::now();
    do {
      for (int i = 0; i < 64; ++i) f();
      calls += 64;
    } while (seconds_since(t0) < budget / 5);
    rounds.push_back(seconds_since(t0) * 1e9 / calls);
  }
  std::sort(rounds.begin(), rounds.end());
  return rounds[2];
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

using Json = nlohmann::ordered_json;

struct Args {
  long neurons = 0;
  double budget = 1.0;  // seconds per figure
  bool learn_only = false;
  std::string learn_figure;  // empty: all three
  int shared_runs = 0;
  std::vector<std::string> sets;
};

// The command line; nullopt (after a message) if it is wrong.
std::optional<Args> parse_args(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s NEURONS [SECONDS_PER_FIGURE [learn[=FIGURE]|runs=R]] [KEY=VALUE ...]\n", argv[0]);
    return std::nullopt;
  }
  Args a;
  a.neurons = std::stol(argv[1]);
  a.budget = argc > 2 ? std::stod(argv[2]) : 1.0;
  for (int k = 3; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "learn") a.learn_only = true;
    else if (arg.rfind("learn=", 0) == 0) a.learn_only = true, a.learn_figure = arg.substr(6);
    else if (arg.rfind("runs=", 0) == 0) a.shared_runs = std::stoi(arg.substr(5));
    else a.sets.push_back(arg);
  }
  if (!a.learn_figure.empty() && a.learn_figure != "obstacles" && a.learn_figure != "open" && a.learn_figure != "online") {
    std::fprintf(stderr, "%s: learn=%s: the figure is obstacles, open or online\n", argv[0], a.learn_figure.c_str());
    return std::nullopt;
  }
  return a;
}

// Memory: R runs on one shared structure, an epoch each.
void shared_runs_figures(Json& j, const MapSpec& map, const ExperimentOptions& o, int shared_runs) {
  const auto t0 = Clock::now();
  const auto st = make_network_structure(map, o);
  std::vector<std::unique_ptr<Learner>> runs;
  long steps = 0;
  for (int r = 0; r < shared_runs; ++r) {
    ExperimentOptions ro = o;
    ro.seed = static_cast<std::uint64_t>(r + 1);
    runs.push_back(std::make_unique<Learner>(map, st, ro));
    steps += runs.back()->run_epoch().learning_steps;
  }
  j["neurons"] = st->layout().size();
  j["runs"] = shared_runs;
  j["structure_bytes"] = st->memory_bytes();
  j["run_state_bytes"] = runs.front()->network().memory_bytes();
  j["learning_steps"] = steps;
  j["seconds"] = seconds_since(t0);
  j["peak_rss_mib"] = peak_rss_mib();
}

// Index build time and structure bytes with each index.
void build_figures(Json& j, const MapSpec& map, ExperimentOptions o) {
  for (IndexKind kind : {IndexKind::KdTree, IndexKind::Lattice}) {
    o.network.index = kind;
    const auto t0 = Clock::now();
    const auto s = make_network_structure(map, o);
    j[kind == IndexKind::KdTree ? "build_s_kdtree" : "build_s_lattice"] = seconds_since(t0);
    j[kind == IndexKind::KdTree ? "structure_bytes_kdtree" : "structure_bytes_lattice"] = s->memory_bytes();
  }
}

// ns per V(x) at random points, and per greedy search along a walk of steps
// of R (the robot's own pattern): per candidate, one gather, cached.
void query_figures(Json& j, const PrbfNetwork& net, const MapSpec& map, const ExperimentOptions& o, double budget,
                   Rng& rng, double& sink) {
  EvalWorkspace ws;
  const std::vector<Vec2> points = bench::random_points(map, 4096, rng);
  std::size_t next = 0;
  j["ns_per_value"] = median_ns(budget, [&] { sink += net.value(points[next++ % points.size()], ws); });
  net.value(points[0], ws);
  j["neighbours_per_value"] = ws.near.size();
  const std::vector<Vec2> walk = bench::robot_walk(map, o.search_radius(), 4096, rng);
  const auto search_ns = [&](SearchOptions so) {
    const CandidateSearch cs(o.learner.candidates, o.search_radius(), o.learner.reachable_candidates, so);
    EvalWorkspace w2;
    const RangeSensor sensor(map.world, o.sensor);
    std::size_t k = 0;
    return median_ns(budget, [&] { sink += cs.choose(net, sensor, walk[k++ % walk.size()], w2).value; });
  };
  SearchOptions per;
  per.shared_gather = false;
  SearchOptions shared;
  shared.cache_margin = 0.0;
  j["ns_per_search_per_candidate"] = search_ns(per);
  j["ns_per_search_shared"] = search_ns(shared);
  j["ns_per_search_cached"] = search_ns(SearchOptions{});
}

// Learning: whole epochs from random starts until the budget is spent; the
// median of 3 rounds, under `key`. Returns the positions the graph planner
// sensed from (empty without it).
std::vector<Vec2> learning_rate(Json& j, const MapSpec& m, std::shared_ptr<const NetworkStructure> st, const char* key,
                                const ExperimentOptions& lo, double budget) {
  std::vector<double> rates;
  Learner learner(m, st, lo);
  long total = 0;
  double seconds = 0;
  for (int round = 0; round < 3; ++round) {
    long steps = 0;
    const auto t0 = Clock::now();
    do steps += learner.run_epoch().learning_steps;
    while (seconds_since(t0) < budget);
    rates.push_back(steps / seconds_since(t0));
    seconds += seconds_since(t0);
    total += steps;
  }
  std::sort(rates.begin(), rates.end());
  j[key] = rates[1];
  j[std::string(key) + "_steps"] = total;
  // Over all 3 rounds: a plan much longer than the others (the open room at
  // 10^7 plans once, late) lands in one round, which the median leaves out.
  j[std::string(key) + "_all_rounds"] = total / seconds;
  // With graph planning: the lattice cells sensed (nodes and walls) per
  // learning step, what its sensing and planning work grows with.
  const SensedGraphPlanner* planner = learner.graph_planner();
  if (!planner) return {};
  j[std::string(key) + "_sensed_per_step"] = static_cast<double>(planner->sensed()) / total;
  return planner->memory();
}

// The graph planner's two costs apart, on what a learner sensed from
// (`walk`): a fresh planner senses from all of it (ns per cell sensed), then
// plans once from nothing on the initial network (ns per node valued).
// Median of rounds until about the budget is spent (at least 3).
void planner_costs(Json& j, const MapSpec& m, std::shared_ptr<const NetworkStructure> st, const std::vector<Vec2>& walk,
                   const ExperimentOptions& o, double budget) {
  std::vector<double> sense_ns, plan_ns;
  const auto t_all = Clock::now();
  do {
    const RangeSensor sensor(m.world, o.sensor);
    SensedGraphPlanner planner(sensor, m.target, st, GraphPlannerOptions::from(o));
    PrbfNetwork net = make_initial_network(st, m, o);
    const auto t0 = Clock::now();
    planner.sense(walk);
    sense_ns.push_back(seconds_since(t0) * 1e9 / static_cast<double>(planner.sensed()));
    const auto t1 = Clock::now();
    const std::size_t valued = planner.plan(net);
    plan_ns.push_back(seconds_since(t1) * 1e9 / static_cast<double>(valued));
    j["planner_cells_sensed"] = planner.sensed();
    j["planner_nodes_valued"] = valued;
  } while (sense_ns.size() < 3 || seconds_since(t_all) < budget);
  std::sort(sense_ns.begin(), sense_ns.end());
  std::sort(plan_ns.begin(), plan_ns.end());
  j["planner_ns_per_cell_sensed"] = sense_ns[sense_ns.size() / 2];
  j["planner_ns_per_node_planned"] = plan_ns[plan_ns.size() / 2];
}

// The learning figures: in the room with obstacles and in the open room,
// with and without graph planning (learn_figure: only one of them).
void learning_figures(Json& j, const Args& a, const MapSpec& map, std::shared_ptr<const NetworkStructure> structure,
                      const ExperimentOptions& o) {
  const auto wanted = [&](const char* figure) { return a.learn_figure.empty() || a.learn_figure == figure; };
  if (wanted("obstacles")) learning_rate(j, map, structure, "learning_steps_per_s", o, a.budget);
  // The online learning step alone: graph planning (a per-epoch cost that
  // grows with the space the robot has sensed) off.
  ExperimentOptions online = o;
  online.learner.graph_planning = false;
  if (wanted("open")) {
    const MapSpec open = bench::room_map(a.neurons, o.network.lattice_spacing, false);
    const auto open_structure = make_network_structure(open, o);
    const std::vector<Vec2> walk = learning_rate(j, open, open_structure, "learning_steps_per_s_open", o, a.budget);
    learning_rate(j, open, open_structure, "learning_steps_per_s_open_online", online, a.budget);
    planner_costs(j, open, open_structure, walk, o, a.budget);
  }
  if (wanted("online")) learning_rate(j, map, structure, "learning_steps_per_s_online", online, a.budget);
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<Args> args = parse_args(argc, argv);
  if (!args) return 2;
  ExperimentOptions o = preset_options("default");
  Json j;
  for (const std::string& kv : args->sets) {
    set_parameter_assignment(o, kv);
    j["set"].push_back(kv);
  }
  validate(o);
  const MapSpec map = bench::room_map(args->neurons, o.network.lattice_spacing);
  j["neurons_requested"] = args->neurons;
  j["simd_target"] = kernels::simd_target_name();
  if (args->shared_runs > 0) {
    shared_runs_figures(j, map, o, args->shared_runs);
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  if (!args->learn_only) build_figures(j, map, o);
  o.network.index = IndexKind::Lattice;
  const auto structure = make_network_structure(map, o);
  j["neurons"] = structure->layout().size();
  j["cutoff"] = structure->cutoff();
  j["lattice_spacing"] = o.network.lattice_spacing;
  j["sigma_negative"] = o.network.sigma_negative;
  j["sigma_positive"] = o.network.sigma_negative * o.network.positive_width_ratio;
  const PrbfNetwork net = make_initial_network(structure, map, o);
  j["run_state_bytes"] = net.memory_bytes();
  Rng rng(1);
  double sink = 0;
  if (!args->learn_only) query_figures(j, net, map, o, args->budget, rng, sink);
  learning_figures(j, *args, map, structure, o);
  j["peak_rss_mib"] = peak_rss_mib();
  j["sink"] = sink != 0;
  std::printf("%s\n", j.dump().c_str());
  return 0;
}
