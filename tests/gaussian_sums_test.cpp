// The scalar kernels against a long-double evaluation written out here, over
// lengths around the vector widths, and the batched and term forms against
// the single one.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rbfnav/kernels/gaussian_sums.hpp"
#include "rbfnav/rng.hpp"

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
