// The network's operations on a room of 10^6 neurons (bench_maps.hpp), the
// default parameters: a spatial query (KD-tree against lattice arithmetic),
// V(x) truncated against dense (the dense sum through the same SIMD kernel),
// the greedy search (per candidate, one gather, cached, parallel with 2
// threads), and learning epochs. Counters give per-item rates.
#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <memory>
#include <vector>

#include "bench_maps.hpp"
#include "rbfnav/learning/candidate_search.hpp"
#include "rbfnav/kernels/gaussian_sums.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/base/rng.hpp"

namespace {

using namespace rbfnav;

constexpr long kNeurons = 1000000;

struct Fixture {
  ExperimentOptions options = preset_options("default");
  MapSpec map = bench::room_map(kNeurons, options.network.lattice_spacing);
  std::shared_ptr<const NetworkStructure> lattice, kdtree;
  std::unique_ptr<PrbfNetwork> net, net_kdtree;
  std::vector<Vec2> random_points, walk;
  Fixture() {
    options.network.index = IndexKind::KdTree;
    kdtree = make_network_structure(map, options);
    options.network.index = IndexKind::Lattice;
    lattice = make_network_structure(map, options);
    net = std::make_unique<PrbfNetwork>(make_initial_network(lattice, map, options));
    net_kdtree = std::make_unique<PrbfNetwork>(make_initial_network(kdtree, map, options));
    Rng rng(1);
    random_points = bench::random_points(map, 4096, rng);
    walk = bench::robot_walk(map, options.search_radius(), 4096, rng);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_RadiusQuery(benchmark::State& state, bool lattice, bool along_walk) {
  Fixture& f = fixture();
  const SpatialIndex& index = (lattice ? f.lattice : f.kdtree)->index();
  const auto& points = along_walk ? f.walk : f.random_points;
  const double r = f.lattice->cutoff();
  std::vector<Neighbour> out;
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    index.radius_query(points[i++ % points.size()], r * r, out);
    found += out.size();
  }
  state.counters["neighbours"] = static_cast<double>(found) / static_cast<double>(state.iterations());
}

void BM_ValueTruncated(benchmark::State& state) {
  Fixture& f = fixture();
  EvalWorkspace ws;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.net->value(f.random_points[i++ % 4096], ws));
}

// The dense sum through the same float SIMD kernel: every neuron, laid out
// once in local float coordinates (relative to the map's centre).
void BM_ValueDenseSimd(benchmark::State& state) {
  Fixture& f = fixture();
  const NeuronLayout& l = f.lattice->layout();
  const Box b = f.map.world->bounds();
  const Vec2 c{0.5 * (b.lo.x + b.hi.x), 0.5 * (b.lo.y + b.hi.y)};
  std::vector<float> cx(l.size()), cy(l.size()), w(l.size()), y(l.size());
  for (std::size_t i = 0; i < l.size(); ++i) {
    cx[i] = static_cast<float>(l.cx()[i] - c.x);
    cy[i] = static_cast<float>(l.cy()[i] - c.y);
    w[i] = static_cast<float>(f.net->w(i));
    y[i] = static_cast<float>(f.net->y(i));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec2 p = f.random_points[i++ % 4096] - c;
    benchmark::DoNotOptimize(kernels::gaussian_sums_f32(static_cast<float>(p.x), static_cast<float>(p.y),
                                                        l.size(), cx.data(), cy.data(), w.data(), y.data()));
  }
}

void BM_GreedySearch(benchmark::State& state, SearchOptions so, int threads, bool kdtree) {
  Fixture& f = fixture();
  const PrbfNetwork& net = kdtree ? *f.net_kdtree : *f.net;
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
  const ExperimentOptions& o = f.options;
  const CandidateSearch cs(o.learner.candidates, o.search_radius(), o.learner.reachable_candidates, so);
  EvalWorkspace ws;
  const RangeSensor sensor(f.map.world, o.sensor);
  std::size_t i = 0, gathered = 0;
  for (auto _ : state) {
    // As the learner does: the proximity reading lets open space skip the
    // reachability rays.
    const Vec2 p = f.walk[i++ % 4096];
    benchmark::DoNotOptimize(cs.choose(net, sensor, p, ws, sensor.proximity(p, cs.reach())).value);
    gathered += so.shared_gather ? ws.search.size() : 0;
  }
  state.counters["neighbours"] = static_cast<double>(gathered) / static_cast<double>(state.iterations());
}

// The batched kernel over K = 32 candidates and n neighbours, serial against
// TBB blocks of 2 candidates on 2 threads: where the threshold lies.
void BM_BatchThreads(benchmark::State& state) {
  const std::size_t n = state.range(0), k = 32;
  const int threads = static_cast<int>(state.range(1));
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
  Rng rng(2);
  std::vector<float> cx(n), cy(n), w(n), y(n), qx(k), qy(k);
  std::vector<double> num(k), den(k);
  for (std::size_t i = 0; i < n; ++i) {
    cx[i] = static_cast<float>(rng.uniform(-7, 7));
    cy[i] = static_cast<float>(rng.uniform(-7, 7));
    w[i] = 0.5f;
    y[i] = 1.0f;
  }
  for (std::size_t j = 0; j < k; ++j) qx[j] = qy[j] = static_cast<float>(rng.uniform(-1, 1));
  for (auto _ : state) {
    if (threads == 1) {
      kernels::gaussian_sums_batch_f32(k, qx.data(), qy.data(), n, cx.data(), cy.data(), w.data(), y.data(),
                                       num.data(), den.data());
    } else {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, k, 2), [&](const tbb::blocked_range<std::size_t>& r) {
        kernels::gaussian_sums_batch_f32(r.end() - r.begin(), qx.data() + r.begin(), qy.data() + r.begin(), n,
                                         cx.data(), cy.data(), w.data(), y.data(), num.data() + r.begin(),
                                         den.data() + r.begin());
      });
    }
    benchmark::DoNotOptimize(num.data());
  }
  state.counters["work"] = static_cast<double>(k * n);
}

void BM_LearningEpochs(benchmark::State& state) {
  Fixture& f = fixture();
  Learner learner(f.map, f.lattice, f.options);
  long steps = 0;
  for (auto _ : state) steps += learner.run_epoch().learning_steps;
  state.counters["learning_steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

const int kRegistered = [] {
  benchmark::RegisterBenchmark("query/kdtree/random", BM_RadiusQuery, false, false);
  benchmark::RegisterBenchmark("query/kdtree/walk", BM_RadiusQuery, false, true);
  benchmark::RegisterBenchmark("query/lattice/random", BM_RadiusQuery, true, false);
  benchmark::RegisterBenchmark("query/lattice/walk", BM_RadiusQuery, true, true);
  benchmark::RegisterBenchmark("value/truncated", BM_ValueTruncated);
  benchmark::RegisterBenchmark("value/dense_simd", BM_ValueDenseSimd)->Unit(benchmark::kMillisecond);
  SearchOptions per;
  per.shared_gather = false;
  SearchOptions shared;
  shared.cache_margin = 0.0;
  SearchOptions cached;
  cached.cache_margin = 1.0;
  SearchOptions parallel = shared;
  parallel.parallel_threshold = 1;
  benchmark::RegisterBenchmark("search/per_candidate", BM_GreedySearch, per, 1, false);
  benchmark::RegisterBenchmark("search/shared", BM_GreedySearch, shared, 1, false);
  benchmark::RegisterBenchmark("search/cached", BM_GreedySearch, cached, 1, false);
  benchmark::RegisterBenchmark("search/shared_parallel_2threads", BM_GreedySearch, parallel, 2, false);
  benchmark::RegisterBenchmark("search/kdtree_per_candidate", BM_GreedySearch, per, 1, true);
  benchmark::RegisterBenchmark("search/kdtree_shared", BM_GreedySearch, shared, 1, true);
  benchmark::RegisterBenchmark("search/kdtree_cached", BM_GreedySearch, cached, 1, true);
  benchmark::RegisterBenchmark("learning/epochs", BM_LearningEpochs)->Unit(benchmark::kMillisecond);
  for (long n : {32, 64, 128, 256, 512, 1024, 2048})
    for (long t : {1, 2}) benchmark::RegisterBenchmark("batch32_threads", BM_BatchThreads)->Args({n, t});
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
