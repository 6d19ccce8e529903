// The Gaussian-sum kernels: scalar references against the SIMD version on
// every target this CPU runs, single and batched (K = 32 queries), over
// neighbour counts around what a query gathers (about 170 with the defaults).
// Counter "contributions/s": neurons x queries per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "rbfnav/kernels/gaussian_sums.hpp"
#include "rbfnav/kernels/lattice_gaussian_sums.hpp"
#include "rbfnav/base/rng.hpp"

namespace {

using namespace rbfnav;

struct Data {
  std::vector<float> cx, cy, w, y, qx, qy;
  std::vector<double> dcx, dcy, dw, dy, num, den;
  explicit Data(std::size_t n, std::size_t k = 32) {
    Rng rng(3);
    for (std::size_t i = 0; i < n; ++i) {
      cx.push_back(static_cast<float>(rng.uniform(-7, 7)));
      cy.push_back(static_cast<float>(rng.uniform(-7, 7)));
      w.push_back(rng.coin() ? 0.5f : 2.0f);
      y.push_back(static_cast<float>(rng.uniform(0, 250)));
    }
    dcx.assign(cx.begin(), cx.end());
    dcy.assign(cy.begin(), cy.end());
    dw.assign(w.begin(), w.end());
    dy.assign(y.begin(), y.end());
    for (std::size_t j = 0; j < k; ++j) {
      qx.push_back(static_cast<float>(rng.uniform(-1, 1)));
      qy.push_back(static_cast<float>(rng.uniform(-1, 1)));
    }
    num.resize(k);
    den.resize(k);
  }
};

void Contributions(benchmark::State& state, double per_iteration) {
  state.counters["contributions/s"] =
      benchmark::Counter(per_iteration, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ScalarDouble(benchmark::State& state) {
  const Data d(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(kernels::gaussian_sums_scalar(0.1, 0.2, d.dcx.size(), d.dcx.data(),
                                                           d.dcy.data(), d.dw.data(), d.dy.data()));
  Contributions(state, static_cast<double>(state.range(0)));
}

void BM_ScalarFloatRef(benchmark::State& state) {
  const Data d(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(kernels::gaussian_sums_f32_scalar(0.1f, 0.2f, d.cx.size(), d.cx.data(),
                                                               d.cy.data(), d.w.data(), d.y.data()));
  Contributions(state, static_cast<double>(state.range(0)));
}

void BM_Simd(benchmark::State& state, std::int64_t target) {
  kernels::force_simd_target(target);
  const Data d(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(kernels::gaussian_sums_f32(0.1f, 0.2f, d.cx.size(), d.cx.data(),
                                                        d.cy.data(), d.w.data(), d.y.data()));
  Contributions(state, static_cast<double>(state.range(0)));
  kernels::force_simd_target(0);
}

void BM_SimdBatch32(benchmark::State& state, std::int64_t target) {
  kernels::force_simd_target(target);
  Data d(state.range(0));
  for (auto _ : state) {
    kernels::gaussian_sums_batch_f32(32, d.qx.data(), d.qy.data(), d.cx.size(), d.cx.data(), d.cy.data(),
                                     d.w.data(), d.y.data(), d.num.data(), d.den.data());
    benchmark::DoNotOptimize(d.num.data());
    benchmark::ClobberMemory();
  }
  Contributions(state, 32.0 * static_cast<double>(state.range(0)));
  kernels::force_simd_target(0);
}

void BM_ScalarBatch32(benchmark::State& state) {
  Data d(state.range(0));
  for (auto _ : state) {
    kernels::gaussian_sums_batch_f32_scalar(32, d.qx.data(), d.qy.data(), d.cx.size(), d.cx.data(),
                                            d.cy.data(), d.w.data(), d.y.data(), d.num.data(), d.den.data());
    benchmark::DoNotOptimize(d.num.data());
    benchmark::ClobberMemory();
  }
  Contributions(state, 32.0 * static_cast<double>(state.range(0)));
}

// The greedy search's gather on a lattice: a disc of radius `cells` lattice
// cells (spacing 0.5; 8 cells: 197 neurons, about the default gather's 203),
// positive values (the default preset's optimistic and planned values,
// away from walls) or, with `mixed`, one in 25 negative (every row then
// takes the kernel's slower two-width path), and 32 candidates on the circle
// of radius R = 1 around its centre.
struct LatticeData {
  std::vector<std::int32_t> row, col;
  std::vector<std::uint32_t> len;
  std::vector<float> y, qx, qy, scratch;
  std::vector<double> num, den;
  std::size_t columns = 0;
  LatticeData(int cells, bool mixed) {
    Rng rng(3);
    for (int j = -cells; j <= cells; ++j) {
      const int half = static_cast<int>(std::sqrt(static_cast<double>(cells * cells - j * j)));
      row.push_back(j);
      col.push_back(-half);
      len.push_back(static_cast<std::uint32_t>(2 * half + 1));
      for (int i = -half; i <= half; ++i)
        y.push_back(static_cast<float>(mixed && rng.uniform() < 0.04 ? -rng.uniform(0, 10) : rng.uniform(0.5, 250)));
    }
    columns = static_cast<std::size_t>(2 * cells + 1);
    scratch.resize(kernels::lattice_gaussian_scratch_floats(columns));
    for (int j = 0; j < 32; ++j) {
      qx.push_back(static_cast<float>(std::cos(0.19634954 * j)));
      qy.push_back(static_cast<float>(std::sin(0.19634954 * j)));
    }
    num.resize(32);
    den.resize(32);
  }
};

void BM_LatticeBatch32(benchmark::State& state, std::int64_t target) {
  kernels::force_simd_target(target);
  LatticeData d(static_cast<int>(state.range(0)), state.range(1) != 0);
  for (auto _ : state) {
    kernels::lattice_gaussian_sums_batch_f32(32, d.qx.data(), d.qy.data(), 0.5f, d.row.size(), d.row.data(),
                                             d.col.data(), d.len.data(), d.y.data(), 2.0f, 8.0f, d.num.data(),
                                             d.den.data(), d.scratch.data());
    benchmark::DoNotOptimize(d.num.data());
    benchmark::ClobberMemory();
  }
  state.counters["neurons"] = static_cast<double>(d.y.size());
  Contributions(state, 32.0 * static_cast<double>(d.y.size()));
  kernels::force_simd_target(0);
}

void BM_LatticeScalarBatch32(benchmark::State& state) {
  LatticeData d(static_cast<int>(state.range(0)), state.range(1) != 0);
  for (auto _ : state) {
    kernels::lattice_gaussian_sums_batch_f32_scalar(32, d.qx.data(), d.qy.data(), 0.5f, d.row.size(),
                                                    d.row.data(), d.col.data(), d.len.data(), d.y.data(), 2.0f,
                                                    8.0f, d.num.data(), d.den.data());
    benchmark::DoNotOptimize(d.num.data());
    benchmark::ClobberMemory();
  }
  state.counters["neurons"] = static_cast<double>(d.y.size());
  Contributions(state, 32.0 * static_cast<double>(d.y.size()));
}

const int kRegistered = [] {
  for (long n : {64, 170, 256, 1024, 4096}) {
    benchmark::RegisterBenchmark("kernel/scalar_f64", BM_ScalarDouble)->Arg(n);
    benchmark::RegisterBenchmark("kernel/scalar_f32_ref", BM_ScalarFloatRef)->Arg(n);
    for (std::int64_t t : kernels::simd_targets())
      benchmark::RegisterBenchmark(("kernel/simd_f32/" + kernels::simd_target_name(t)).c_str(), BM_Simd, t)->Arg(n);
  }
  for (long n : {170, 256}) {
    benchmark::RegisterBenchmark("kernel_batch32/scalar_f32_ref", BM_ScalarBatch32)->Arg(n);
    for (std::int64_t t : kernels::simd_targets())
      benchmark::RegisterBenchmark(("kernel_batch32/simd_f32/" + kernels::simd_target_name(t)).c_str(),
                                   BM_SimdBatch32, t)
          ->Arg(n);
  }
  for (long mixed : {0, 1}) {
    benchmark::RegisterBenchmark("kernel_batch32_lattice/scalar_f32_ref", BM_LatticeScalarBatch32)->Args({8, mixed});
    for (std::int64_t t : kernels::simd_targets())
      benchmark::RegisterBenchmark(("kernel_batch32_lattice/simd_f32/" + kernels::simd_target_name(t)).c_str(),
                                   BM_LatticeBatch32, t)
          ->Args({8, mixed});
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
