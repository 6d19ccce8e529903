// The lattice Gaussian sums: every compiled SIMD target against the scalar
// reference within the header's bound, over query counts around the vector
// widths and rows of every length; against the general kernel on the same
// neurons; a query's sums the same bits in any block of queries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rbfnav/kernels/gaussian_sums.hpp"
#include "rbfnav/kernels/lattice_gaussian_sums.hpp"
#include "rbfnav/base/rng.hpp"

namespace rbfnav::kernels {
namespace {

constexpr float kH = 0.5f, kWPos = 2.0f, kWNeg = 8.0f;  // the default preset's widths

// A disc-shaped window of lattice rows, as a gather around a point leaves
// it: radius `cells`, some rows empty, values of the given signs.
struct Rows {
  std::vector<std::int32_t> row, col;
  std::vector<std::uint32_t> len;
  std::vector<float> y;
  std::size_t columns = 0;
  std::size_t len_max = 0;
};

Rows disc_rows(int cells, Rng& rng, int signs /* 1 positive, -1 negative, 0 mixed */) {
  Rows w;
  std::int32_t c0 = 1 << 30, c1 = -(1 << 30);
  for (int j = -cells; j <= cells; ++j) {
    const int half = static_cast<int>(std::floor(std::sqrt(static_cast<double>(cells * cells - j * j))));
    const bool empty = rng.uniform() < 0.1;  // a row the gather found nothing in
    w.row.push_back(j);
    w.col.push_back(-half);
    w.len.push_back(empty ? 0u : static_cast<std::uint32_t>(2 * half + 1));
    if (!empty) {
      c0 = std::min(c0, -half);
      c1 = std::max(c1, half + 1);
      w.len_max = std::max<std::size_t>(w.len_max, 2 * half + 1);
    }
    for (std::uint32_t i = 0; i < w.len.back(); ++i) {
      const double v = rng.uniform(0.5, 250);
      w.y.push_back(static_cast<float>(signs > 0 ? v : signs < 0 ? -v : (rng.coin() ? v : -v / 10)));
    }
  }
  w.columns = c1 > c0 ? static_cast<std::size_t>(c1 - c0) : 0;
  return w;
}

// f(o, e): for each neuron o (in y's order), the exponent e = w |q - c|^2
// of its term at the query.
template <class F>
void for_each_exponent(float qx, float qy, const Rows& w, F f) {
  std::size_t o = 0;
  for (std::size_t r = 0; r < w.row.size(); ++r)
    for (std::uint32_t i = 0; i < w.len[r]; ++i, ++o) {
      const double wr = w.y[o] > 0 ? kWPos : kWNeg;
      const double dx = qx - (w.col[r] + static_cast<double>(i)) * kH, dy = qy - w.row[r] * kH;
      f(o, wr * (dx * dx + dy * dy));
    }
}

struct Bound {
  double num = 0, den = 0;
};
// The header's bound on the batched sums.
Bound lattice_bound(float qx, float qy, const Rows& w) {
  Bound b;
  for_each_exponent(qx, qy, w, [&](std::size_t o, double e) {
    const double g = std::exp(-e);
    const double rel = (5 * e + 8.0 + static_cast<double>(w.len_max + w.row.size())) * 0x1.0p-24;
    b.den += g * rel + 2.1e-19;
    b.num += std::abs(w.y[o]) * (g * rel + 2.1e-19);
  });
  return b;
}

class LatticeTargets : public ::testing::Test {
 protected:
  void TearDown() override { force_simd_target(0); }
};

TEST_F(LatticeTargets, EveryTargetMatchesTheScalarReference) {
  const auto targets = simd_targets();
  ASSERT_FALSE(targets.empty());
  Rng rng(5);
  for (std::int64_t target : targets) {
    force_simd_target(target);
    SCOPED_TRACE(simd_target_name(target));
    // (30: more mixed neurons than the kernel splits by width per call;
    // the rest take its other path.)
    for (int cells : {0, 1, 3, 8, 30}) {
      for (int signs : {1, -1, 0}) {
        const Rows w = disc_rows(cells, rng, signs);
        std::vector<float> scratch(lattice_gaussian_scratch_floats(w.columns));
        for (std::size_t k : {0u, 1u, 3u, 4u, 5u, 7u, 8u, 9u, 15u, 16u, 17u, 31u, 32u, 33u, 64u}) {
          SCOPED_TRACE("cells=" + std::to_string(cells) + " signs=" + std::to_string(signs) +
                       " k=" + std::to_string(k));
          std::vector<float> qx(k), qy(k);
          for (std::size_t j = 0; j < k; ++j) {
            qx[j] = static_cast<float>(rng.uniform(-1.5, 1.5));
            qy[j] = static_cast<float>(rng.uniform(-1.5, 1.5));
          }
          std::vector<double> num(k, -1), den(k, -1), num_ref(k), den_ref(k);
          lattice_gaussian_sums_batch_f32(k, qx.data(), qy.data(), kH, w.row.size(), w.row.data(), w.col.data(),
                                          w.len.data(), w.y.data(), kWPos, kWNeg, num.data(), den.data(),
                                          scratch.data());
          lattice_gaussian_sums_batch_f32_scalar(k, qx.data(), qy.data(), kH, w.row.size(), w.row.data(),
                                                 w.col.data(), w.len.data(), w.y.data(), kWPos, kWNeg,
                                                 num_ref.data(), den_ref.data());
          for (std::size_t j = 0; j < k; ++j) {
            const Bound b = lattice_bound(qx[j], qy[j], w);
            EXPECT_NEAR(den[j], den_ref[j], b.den) << "j=" << j;
            EXPECT_NEAR(num[j], num_ref[j], b.num) << "j=" << j;
            if (cells == 8) {
              // Queries inside the window: the reference's den is of order 1.
              EXPECT_GT(den_ref[j], 1e-3) << "j=" << j;
            }
            // The same bits alone as in the block.
            double n1 = 0, d1 = 0;
            lattice_gaussian_sums_batch_f32(1, &qx[j], &qy[j], kH, w.row.size(), w.row.data(), w.col.data(),
                                            w.len.data(), w.y.data(), kWPos, kWNeg, &n1, &d1, scratch.data());
            EXPECT_EQ(n1, num[j]) << "j=" << j;
            EXPECT_EQ(d1, den[j]) << "j=" << j;
          }
        }
      }
    }
  }
}

// One query's terms: each g within its bound, the sums within theirs, and
// the same sums without writing g.
TEST_F(LatticeTargets, TermsMatchTheScalarReference) {
  Rng rng(13);
  for (std::int64_t target : simd_targets()) {
    force_simd_target(target);
    SCOPED_TRACE(simd_target_name(target));
    for (int cells : {0, 1, 2, 3, 8, 12}) {
      for (int signs : {1, -1, 0}) {
        SCOPED_TRACE("cells=" + std::to_string(cells) + " signs=" + std::to_string(signs));
        const Rows w = disc_rows(cells, rng, signs);
        const std::size_t n = w.y.size();
        std::vector<float> scratch(lattice_gaussian_terms_scratch_floats(w.columns, w.row.size()));
        for (int q = 0; q < 5; ++q) {
          const float qx = static_cast<float>(rng.uniform(-1.5, 1.5)), qy = static_cast<float>(rng.uniform(-1.5, 1.5));
          std::vector<float> g(n + 1, -1.0f), g_ref(n);
          double num = 0, num_ref = 0, num2 = 0;
          const double den = lattice_gaussian_terms_f32(qx, qy, kH, w.row.size(), w.row.data(), w.col.data(),
                                                        w.len.data(), w.y.data(), kWPos, kWNeg, g.data(), &num,
                                                        scratch.data());
          const double den_ref = lattice_gaussian_terms_f32_scalar(qx, qy, kH, w.row.size(), w.row.data(),
                                                                   w.col.data(), w.len.data(), w.y.data(), kWPos,
                                                                   kWNeg, g_ref.data(), &num_ref);
          const double den2 = lattice_gaussian_terms_f32(qx, qy, kH, w.row.size(), w.row.data(), w.col.data(),
                                                         w.len.data(), w.y.data(), kWPos, kWNeg, nullptr, &num2,
                                                         scratch.data());
          EXPECT_EQ(g[n], -1.0f);  // nothing written past the n terms
          EXPECT_EQ(den2, den);
          EXPECT_EQ(num2, num);
          Bound b;
          for_each_exponent(qx, qy, w, [&](std::size_t o, double e) {
            const double rel = (5 * e + 8.0) * 0x1.0p-24;
            EXPECT_NEAR(g[o], g_ref[o], g_ref[o] * rel + 2.1e-19) << "o=" << o;
            b.den += g_ref[o] * (rel + static_cast<double>(n) * 0x1.0p-24) + 2.1e-19;
            b.num += std::abs(w.y[o]) * (g_ref[o] * (rel + static_cast<double>(n) * 0x1.0p-24) + 2.1e-19);
          });
          EXPECT_NEAR(den, den_ref, b.den);
          EXPECT_NEAR(num, num_ref, b.num);
          if (cells == 8) {
            EXPECT_GT(den_ref, 1e-3);
          }
        }
      }
    }
  }
}

// The same neurons as general SoA arrays: the general kernel's reference
// and the lattice reference agree to double rounding, and the SIMD lattice
// sums sit within the bound of both.
TEST_F(LatticeTargets, AgreesWithTheGeneralKernel) {
  Rng rng(9);
  const Rows w = disc_rows(8, rng, 0);
  std::vector<float> cx, cy, wv;
  std::size_t o = 0;
  for (std::size_t r = 0; r < w.row.size(); ++r)
    for (std::uint32_t i = 0; i < w.len[r]; ++i, ++o) {
      cx.push_back(static_cast<float>(w.col[r] + static_cast<std::int32_t>(i)) * kH);
      cy.push_back(static_cast<float>(w.row[r]) * kH);
      wv.push_back(w.y[o] > 0 ? kWPos : kWNeg);
    }
  ASSERT_EQ(cx.size(), w.y.size());
  const std::size_t k = 32;
  std::vector<float> qx(k), qy(k);
  for (std::size_t j = 0; j < k; ++j) {  // a circle of candidates, as the greedy search has
    qx[j] = static_cast<float>(std::cos(0.19634954 * j) + 0.1);
    qy[j] = static_cast<float>(std::sin(0.19634954 * j) - 0.2);
  }
  std::vector<double> num(k), den(k), gnum(k), gden(k), lnum(k), lden(k);
  std::vector<float> scratch(lattice_gaussian_scratch_floats(w.columns));
  lattice_gaussian_sums_batch_f32(k, qx.data(), qy.data(), kH, w.row.size(), w.row.data(), w.col.data(),
                                  w.len.data(), w.y.data(), kWPos, kWNeg, num.data(), den.data(), scratch.data());
  gaussian_sums_batch_f32_scalar(k, qx.data(), qy.data(), cx.size(), cx.data(), cy.data(), wv.data(), w.y.data(),
                                 gnum.data(), gden.data());
  lattice_gaussian_sums_batch_f32_scalar(k, qx.data(), qy.data(), kH, w.row.size(), w.row.data(), w.col.data(),
                                         w.len.data(), w.y.data(), kWPos, kWNeg, lnum.data(), lden.data());
  for (std::size_t j = 0; j < k; ++j) {
    EXPECT_NEAR(lden[j], gden[j], 1e-13 * gden[j]) << j;
    EXPECT_NEAR(lnum[j], gnum[j], 1e-13 * (std::abs(gnum[j]) + gden[j] * 250)) << j;
    const Bound b = lattice_bound(qx[j], qy[j], w);
    EXPECT_NEAR(den[j], gden[j], b.den) << j;
    EXPECT_NEAR(num[j], gnum[j], b.num) << j;
    // V itself: to float precision of the values (250).
    EXPECT_NEAR(num[j] / den[j], gnum[j] / gden[j], 1e-4) << j;
  }
}

}  // namespace
}  // namespace rbfnav::kernels
