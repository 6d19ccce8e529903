// The scalar kernels against a long-double evaluation written out here, over
// lengths around the vector widths, and the batched and term forms against
// the single one.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rbfnav/kernels/gaussian_sums.hpp"
#include "rbfnav/base/rng.hpp"

namespace rbfnav::kernels {
namespace {

struct Arrays {
  std::vector<double> cx, cy, w, y;
};

Arrays random_arrays(std::size_t n, Rng& rng) {
  Arrays a;
  for (std::size_t i = 0; i < n; ++i) {
    a.cx.push_back(rng.uniform(-5, 5));
    a.cy.push_back(rng.uniform(-5, 5));
    a.w.push_back(rng.uniform(0.1, 2.0));
    a.y.push_back(rng.uniform(-10, 10));
  }
  return a;
}

TEST(GaussianSums, MatchesLongDoubleReference) {
  Rng rng(7);
  for (std::size_t n : {0u, 1u, 7u, 8u, 9u, 15u, 16u, 17u, 31u, 33u, 64u, 100u, 257u}) {
    const Arrays a = random_arrays(n, rng);
    const double qx = rng.uniform(-3, 3), qy = rng.uniform(-3, 3);
    // The header's contract: each term within (|exponent| + 2) ulp, the sum
    // within n ulp more.
    long double num = 0, den = 0, num_tol = 0, den_tol = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const long double dx = qx - a.cx[i], dy = qy - a.cy[i];
      const long double arg = static_cast<long double>(a.w[i]) * (dx * dx + dy * dy);
      const long double g = std::exp(-arg);
      const long double term_tol = (arg + 2 + n) * 0x1.0p-52L;
      num += a.y[i] * g;
      den += g;
      num_tol += std::abs(a.y[i]) * g * term_tol;
      den_tol += g * term_tol;
    }
    const GaussianSums s = gaussian_sums_scalar(qx, qy, n, a.cx.data(), a.cy.data(), a.w.data(), a.y.data());
    EXPECT_NEAR(s.den, static_cast<double>(den), static_cast<double>(den_tol)) << "n=" << n;
    EXPECT_NEAR(s.num, static_cast<double>(num), static_cast<double>(num_tol)) << "n=" << n;
    if (n == 0) {
      EXPECT_EQ(s.num, 0.0);
      EXPECT_EQ(s.den, 0.0);
    }
  }
}

TEST(GaussianSums, KnownValue) {
  // One neuron at distance 1 with w = 0.5: g = exp(-0.5).
  const double cx = 1, cy = 0, w = 0.5, y = 3;
  const GaussianSums s = gaussian_sums_scalar(0, 0, 1, &cx, &cy, &w, &y);
  EXPECT_DOUBLE_EQ(s.den, std::exp(-0.5));
  EXPECT_DOUBLE_EQ(s.num, 3 * std::exp(-0.5));
}

TEST(GaussianSums, BatchAndTermsAgreeWithSingle) {
  Rng rng(11);
  const Arrays a = random_arrays(33, rng);
  std::vector<double> qx, qy;
  for (int j = 0; j < 9; ++j) {
    qx.push_back(rng.uniform(-3, 3));
    qy.push_back(rng.uniform(-3, 3));
  }
  std::vector<double> num(9), den(9), g(33);
  gaussian_sums_batch_scalar(9, qx.data(), qy.data(), 33, a.cx.data(), a.cy.data(), a.w.data(),
                             a.y.data(), num.data(), den.data());
  for (int j = 0; j < 9; ++j) {
    const GaussianSums s = gaussian_sums_scalar(qx[j], qy[j], 33, a.cx.data(), a.cy.data(), a.w.data(), a.y.data());
    EXPECT_EQ(num[j], s.num);
    EXPECT_EQ(den[j], s.den);
    const double sum = gaussian_terms_scalar(qx[j], qy[j], 33, a.cx.data(), a.cy.data(), a.w.data(), g.data());
    EXPECT_EQ(sum, s.den);
    double num_from_terms = 0;
    for (int i = 0; i < 33; ++i) num_from_terms += a.y[i] * g[i];
    EXPECT_EQ(num_from_terms, s.num);
  }
}

}  // namespace
}  // namespace rbfnav::kernels

namespace rbfnav::kernels {
namespace {

// ---- float kernels: every compiled SIMD target against the scalar reference.

struct ArraysF {
  std::vector<float> cx, cy, w, y;
};

ArraysF random_arrays_f(std::size_t n, Rng& rng, double spread) {
  ArraysF a;
  for (std::size_t i = 0; i < n; ++i) {
    a.cx.push_back(static_cast<float>(rng.uniform(-spread, spread)));
    a.cy.push_back(static_cast<float>(rng.uniform(-spread, spread)));
    a.w.push_back(rng.coin() ? 0.5f : 2.0f);  // the engine's two widths
    a.y.push_back(static_cast<float>(rng.uniform(-250, 250)));
  }
  return a;
}

// The header's bound for the float kernels against the reference.
struct Bound {
  double num = 0, den = 0;
};
Bound f32_bound(float qx, float qy, const ArraysF& a, std::size_t lanes) {
  Bound b;
  const std::size_t n = a.cx.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = qx - a.cx[i], dy = qy - a.cy[i];
    const double e = a.w[i] * (dx * dx + dy * dy);
    const double g = std::exp(-e);
    const double rel = (2.0 * e + 4.0 + static_cast<double>(n) / static_cast<double>(lanes)) * 0x1.0p-23;
    b.den += g * rel;
    b.num += std::abs(a.y[i]) * g * rel;
  }
  return b;
}

class SimdTargets : public ::testing::Test {
 protected:
  void TearDown() override { force_simd_target(0); }
};

TEST_F(SimdTargets, EveryTargetMatchesTheScalarReference) {
  const auto targets = simd_targets();
  ASSERT_FALSE(targets.empty());
  Rng rng(21);
  for (std::int64_t target : targets) {
    force_simd_target(target);
    SCOPED_TRACE(simd_target_name(target));
    EXPECT_EQ(simd_target_name(), simd_target_name(target));
    for (std::size_t n : {0u, 1u, 3u, 4u, 5u, 7u, 8u, 9u, 15u, 16u, 17u, 31u, 32u, 33u, 47u, 48u,
                          49u, 63u, 64u, 65u, 100u, 217u, 1000u}) {
      SCOPED_TRACE("n=" + std::to_string(n));
      const ArraysF a = random_arrays_f(n, rng, 8.0);
      const float qx = static_cast<float>(rng.uniform(-2, 2)), qy = static_cast<float>(rng.uniform(-2, 2));
      const GaussianSums ref = gaussian_sums_f32_scalar(qx, qy, n, a.cx.data(), a.cy.data(), a.w.data(), a.y.data());
      const GaussianSums s = gaussian_sums_f32(qx, qy, n, a.cx.data(), a.cy.data(), a.w.data(), a.y.data());
      const Bound b = f32_bound(qx, qy, a, 4);
      EXPECT_NEAR(s.den, ref.den, b.den + 5e-38 * n);
      EXPECT_NEAR(s.num, ref.num, b.num + 1250e-38 * n);
      if (n == 0) {
        EXPECT_EQ(s.den, 0.0);
      }

      std::vector<float> g(n), g_ref(n);
      const double sum = gaussian_terms_f32(qx, qy, n, a.cx.data(), a.cy.data(), a.w.data(), g.data());
      const double sum_ref = gaussian_terms_f32_scalar(qx, qy, n, a.cx.data(), a.cy.data(), a.w.data(), g_ref.data());
      EXPECT_NEAR(sum, sum_ref, b.den + 5e-38 * n);
      for (std::size_t i = 0; i < n; ++i) {
        const double dx = qx - a.cx[i], dy = qy - a.cy[i];
        const double e = a.w[i] * (dx * dx + dy * dy);
        EXPECT_NEAR(g[i], g_ref[i], g_ref[i] * (2 * e + 4) * 0x1.0p-23 + 5e-38) << "i=" << i;
      }

      // Batched: k queries, odd and even k, each as the single kernel gives it.
      for (std::size_t k : {1u, 2u, 5u, 32u}) {
        std::vector<float> bx(k), by(k);
        for (std::size_t j = 0; j < k; ++j) {
          bx[j] = static_cast<float>(rng.uniform(-2, 2));
          by[j] = static_cast<float>(rng.uniform(-2, 2));
        }
        std::vector<double> num(k), den(k), num_ref(k), den_ref(k);
        gaussian_sums_batch_f32(k, bx.data(), by.data(), n, a.cx.data(), a.cy.data(), a.w.data(),
                                a.y.data(), num.data(), den.data());
        gaussian_sums_batch_f32_scalar(k, bx.data(), by.data(), n, a.cx.data(), a.cy.data(),
                                       a.w.data(), a.y.data(), num_ref.data(), den_ref.data());
        for (std::size_t j = 0; j < k; ++j) {
          // The same bits as the single-query kernel, whatever the batch size.
          const GaussianSums one = gaussian_sums_f32(bx[j], by[j], n, a.cx.data(), a.cy.data(), a.w.data(), a.y.data());
          EXPECT_EQ(num[j], one.num) << "k=" << k << " j=" << j;
          EXPECT_EQ(den[j], one.den) << "k=" << k << " j=" << j;
          const Bound bj = f32_bound(bx[j], by[j], a, 4);
          EXPECT_NEAR(den[j], den_ref[j], bj.den + 5e-38 * n) << "k=" << k << " j=" << j;
          EXPECT_NEAR(num[j], num_ref[j], bj.num + 1250e-38 * n) << "k=" << k << " j=" << j;
        }
      }
    }
  }
}

TEST_F(SimdTargets, FarTermsFlushToZeroAndExactCasesAreExact) {
  for (std::int64_t target : simd_targets()) {
    force_simd_target(target);
    SCOPED_TRACE(simd_target_name(target));
    // At the centre: g = 1 exactly, for any width; 40 neighbours there sum exactly.
    const std::vector<float> zero(40, 0.0f), w(40, 2.0f), y(40, 3.0f);
    const GaussianSums s = gaussian_sums_f32(0, 0, 40, zero.data(), zero.data(), w.data(), y.data());
    EXPECT_EQ(s.den, 40.0);
    EXPECT_EQ(s.num, 120.0);
    // Exponent -100: below the flush threshold (-86), contributes exactly 0.
    const float far = 10.0f, one = 1.0f, yy = 1.0f;
    EXPECT_EQ(gaussian_sums_f32(0, 0, 1, &far, &zero[0], &one, &yy).den, 0.0);
  }
}

}  // namespace
}  // namespace rbfnav::kernels
