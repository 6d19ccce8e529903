// Replay of the robot's own transitions (issue 22) on a room of 10^6
// neurons (bench_maps.hpp) with the model-free preset: the prioritized
// phase (PrioritizedReplay::run) over a memory of a robot walk's
// transitions, every entry due (priority reset before each pass), one
// backup at a time and in batches (learner.replay_batch). A transition
// evaluated is one truncated V(x') and one support of x; a backup adds the
// sparse update and the lookup of the arrivals near x (near its group, in
// batches).
// Counters: transitions evaluated and backups per second, one core.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "bench_maps.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/prioritized_replay.hpp"
#include "rbfnav/learning/replay_memory.hpp"

namespace {

using namespace rbfnav;

constexpr long kNeurons = 1000000;

struct Fixture {
  ExperimentOptions options = preset_options("model-free");
  MapSpec map = bench::room_map(kNeurons, options.network.lattice_spacing);
  std::shared_ptr<const NetworkStructure> structure = make_network_structure(map, options);
  std::unique_ptr<PrbfNetwork> net;
  std::unique_ptr<ReplayMemory> memory;
  Fixture() {
    net = std::make_unique<PrbfNetwork>(make_initial_network(structure, map, options));
    memory = std::make_unique<ReplayMemory>(structure->layout().lattice(), options.learner.replay_directions);
    Rng rng(1);
    const std::vector<Vec2> walk = bench::robot_walk(map, options.search_radius(), 65536, rng);
    for (std::size_t i = 1; i < walk.size(); ++i)
      memory->add({walk[i - 1], walk[i], rng.coin() ? 0.0 : options.learner.reward_obstacle, false});
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// Argument: learner.replay_batch (1: one backup at a time).
void BM_PrioritizedReplayPass(benchmark::State& state) {
  Fixture& f = fixture();
  ExperimentOptions o = f.options;
  o.learner.replay_batch = static_cast<int>(state.range(0));
  PrioritizedReplay replay(ReplayOptions::from(o, f.map.target));
  std::size_t evaluated = 0, backups = 0;
  for (auto _ : state) {
    state.PauseTiming();
    for (float& p : f.memory->priorities()) p = ReplayMemory::kNew;
    state.ResumeTiming();
    const ReplayStats s = replay.run(*f.net, *f.memory, f.memory->size());
    evaluated += s.evaluated;
    backups += s.backups;
  }
  state.counters["transitions"] = static_cast<double>(f.memory->size());
  state.counters["evaluated_per_s"] = benchmark::Counter(static_cast<double>(evaluated), benchmark::Counter::kIsRate);
  state.counters["backups_per_s"] = benchmark::Counter(static_cast<double>(backups), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PrioritizedReplayPass)->Arg(1)->Arg(16)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

// The lookup a backup makes to raise its predecessors: the transitions
// arriving within the network's cutoff of x, for every x of the memory
// (none raised: every priority above the value).
void BM_RaiseArrivalsWithinCutoff(benchmark::State& state) {
  Fixture& f = fixture();
  f.memory->index_arrivals();
  for (float& p : f.memory->priorities()) p = ReplayMemory::kNew;
  const double cutoff = f.structure->cutoff();
  std::size_t lookups = 0, found = 0;
  for (auto _ : state) {
    for (const Transition& t : f.memory->transitions())
      found += f.memory->raise_arrivals(t.from, cutoff, 1.0f, 0, [](std::uint32_t) {});
    lookups += f.memory->size();
  }
  state.counters["arrivals_per_lookup"] = static_cast<double>(found) / static_cast<double>(lookups);
  state.counters["lookups_per_s"] = benchmark::Counter(static_cast<double>(lookups), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RaiseArrivalsWithinCutoff)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
