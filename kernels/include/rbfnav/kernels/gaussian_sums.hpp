// Gaussian sums of a normalized RBF network: the two sums a Nadaraya-Watson
// average needs, of one query point q against n neighbour centres c_i.
//
//   num = sum_i y[i] * g_i,   den = sum_i g_i,
//   g_i = exp(-w[i] * ((qx - cx[i])^2 + (qy - cy[i])^2))
//
// The arrays are structure-of-arrays, each of length n (n may be 0, which
// gives {0, 0}). They are read only; the functions allocate nothing, throw
// nothing and keep no state, so any number of threads may call them at once.
// Widths w must be >= 0, in 1 / (the coordinates' unit)^2. The pointers need
// no alignment and are not kept after the call; outputs must not overlap
// the inputs.
//
// Two precisions:
//  - double (the engine's dense reference): scalar, std::exp, index order.
//    Each term is within (|e_i| + 2) ulp of exact, e_i = w_i d_i^2 being its
//    exponent, and the sums add at most n ulp more: |den - exact| <=
//    sum_i g_i (|e_i| + 2 + n) 2^-52, and the same for num with |y_i| g_i.
//  - float (the hot path): a SIMD version chosen at run time for the CPU
//    (Google Highway: AVX-512, AVX2, SSE4, SSSE3, ...), and its scalar
//    reference, which computes in double from the same float inputs. The
//    SIMD version evaluates in float (the exponent e_i rounds about 3 times;
//    exp is 2^n times a degree-6 polynomial, about 1 ulp) and sums in float
//    lanes, so against the reference
//        |den - den_ref| <= sum_i g_i (2 |e_i| + 4 + n / L) 2^-23,
//    and the same for num with |y_i| g_i (L >= 4 lanes; tests check this
//    bound for every compiled target over lengths around the vector widths).
//    Exponents below -86 (g < 4.5e-38) flush the term to 0. Use local
//    coordinates (centres relative to a nearby origin) so that |q - c| is
//    not rounded away in float.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rbfnav::kernels {

/// The numerator and denominator of a normalized Gaussian sum.
struct GaussianSums {
  double num = 0.0;  ///< sum of y_i * g_i
  double den = 0.0;  ///< sum of g_i
};

// ---- double, scalar (dense reference) ---------------------------------------

/// One query (qx, qy) against n neighbours; cx, cy, w, y: n doubles each.
GaussianSums gaussian_sums_scalar(double qx, double qy, std::size_t n,
                                  const double* cx, const double* cy,
                                  const double* w, const double* y) noexcept;

/// k queries (qx[j], qy[j]) against the same n neighbours; writes num[j],
/// den[j] for j < k.
void gaussian_sums_batch_scalar(std::size_t k, const double* qx,
                                const double* qy, std::size_t n,
                                const double* cx, const double* cy,
                                const double* w, const double* y, double* num,
                                double* den) noexcept;

/// The n terms g[i] themselves, written to g (n doubles); returns their sum.
double gaussian_terms_scalar(double qx, double qy, std::size_t n, const double* cx,
                             const double* cy, const double* w, double* g) noexcept;

// ---- float: SIMD (dispatched) and its scalar reference ----------------------

/// One query against n neighbours (float arrays); SIMD.
GaussianSums gaussian_sums_f32(float qx, float qy, std::size_t n, const float* cx,
                               const float* cy, const float* w, const float* y) noexcept;
/// The same, scalar reference (double arithmetic on the float inputs).
GaussianSums gaussian_sums_f32_scalar(float qx, float qy, std::size_t n, const float* cx,
                                      const float* cy, const float* w, const float* y) noexcept;

/// k queries against the same n neighbours; SIMD. qx, qy: k floats each;
/// num, den: k doubles each.
void gaussian_sums_batch_f32(std::size_t k, const float* qx, const float* qy, std::size_t n,
                             const float* cx, const float* cy, const float* w, const float* y,
                             double* num, double* den) noexcept;
/// The same, scalar reference.
void gaussian_sums_batch_f32_scalar(std::size_t k, const float* qx, const float* qy,
                                    std::size_t n, const float* cx, const float* cy,
                                    const float* w, const float* y, double* num,
                                    double* den) noexcept;

/// The n terms g[i] (written to g, n floats) and their sum; SIMD.
double gaussian_terms_f32(float qx, float qy, std::size_t n, const float* cx, const float* cy,
                          const float* w, float* g) noexcept;
/// The same, scalar reference.
double gaussian_terms_f32_scalar(float qx, float qy, std::size_t n, const float* cx,
                                 const float* cy, const float* w, float* g) noexcept;

// ---- dispatch ---------------------------------------------------------------

/// The name of the SIMD target the float kernels run on here ("AVX3", "AVX2", ...).
std::string simd_target_name();

/// Every SIMD target compiled in and supported by this CPU (Highway target bits).
std::vector<std::int64_t> simd_targets();

/// For tests and benchmarks: restrict dispatch to one target (from
/// simd_targets()); 0 restores the default (the best supported). Not thread
/// safe: it changes the dispatch for every thread.
void force_simd_target(std::int64_t target);

/// The name of a target from simd_targets().
std::string simd_target_name(std::int64_t target);

}  // namespace rbfnav::kernels
