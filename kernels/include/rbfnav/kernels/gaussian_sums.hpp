// Gaussian sums of a normalized RBF network: the two sums a Nadaraya-Watson
// average needs, of one query point against n neighbour centres.
//
//   num = sum_i y[i] * exp(-w[i] * ((qx - cx[i])^2 + (qy - cy[i])^2))
//   den = sum_i        exp(-w[i] * ((qx - cx[i])^2 + (qy - cy[i])^2))
//
// The arrays are structure-of-arrays, each of length n (n may be 0, which
// gives {0, 0}). They are read only; the functions allocate nothing, throw
// nothing and keep no state, so any number of threads may call them at once.
//
// Accuracy: the scalar reference computes each exponent in double and calls
// std::exp, so a term g_i is within (|e_i| + 2) ulp of exact, e_i = w_i d_i^2
// being its exponent (the rounding of e_i is amplified by its size); the sums
// run in index order and add at most n ulp more. So |den - exact| <=
// sum_i g_i (|e_i| + 2 + n) 2^-52, and the same for num with |y_i| g_i.
// Inside the engine's cutoff |e_i| stays below about 40.
// Widths w must be >= 0; exponents below about -745 underflow to a zero term.
#pragma once

#include <cstddef>

namespace rbfnav::kernels {

/// The numerator and denominator of a normalized Gaussian sum.
struct GaussianSums {
  double num = 0.0;  ///< sum of y_i * g_i
  double den = 0.0;  ///< sum of g_i
};

/// Scalar reference: one query (qx, qy) against n neighbours.
/// cx, cy, w, y: arrays of n doubles (centres, widths 1 / (2 sigma^2), values).
GaussianSums gaussian_sums_scalar(double qx, double qy, std::size_t n,
                                  const double* cx, const double* cy,
                                  const double* w, const double* y) noexcept;

/// Scalar reference, batched: k queries (qx[j], qy[j]) against the same n
/// neighbours; writes num[j] and den[j] for j < k.
void gaussian_sums_batch_scalar(std::size_t k, const double* qx,
                                const double* qy, std::size_t n,
                                const double* cx, const double* cy,
                                const double* w, const double* y, double* num,
                                double* den) noexcept;

/// Scalar reference: the n terms g[i] = exp(-w[i] |q - c_i|^2) themselves,
/// written to g (n doubles); returns their sum (as den above).
double gaussian_terms_scalar(double qx, double qy, std::size_t n, const double* cx,
                             const double* cy, const double* w, double* g) noexcept;

/// The implementation the engine calls (today the scalar reference; the
/// run-time dispatched SIMD version will take this name).
inline GaussianSums gaussian_sums(double qx, double qy, std::size_t n,
                                  const double* cx, const double* cy,
                                  const double* w, const double* y) noexcept {
  return gaussian_sums_scalar(qx, qy, n, cx, cy, w, y);
}

}  // namespace rbfnav::kernels
