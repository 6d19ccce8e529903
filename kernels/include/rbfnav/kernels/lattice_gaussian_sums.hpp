// Gaussian sums of k query points against neurons on a square lattice: the
// greedy search's batched sums (gaussian_sums.hpp) for the layout rbfnav's
// networks have, computed from the Gaussian's separability.
//
// The neurons lie on rows of a lattice of spacing h: row r (r < rows) holds
// len[r] neurons, the i-th (i < len[r]) at
//     (x, y) = ((col[r] + i) h, row[r] h),
// in the coordinates of the queries (relative to a lattice point near them,
// so that float keeps |q - c| exact enough). Their values are y[o_r + i],
// o_r = len[0] + ... + len[r - 1]. A neuron's width is w_pos if its value is
// > 0, else w_neg (the PRBF sign rule: prbf_network.hpp). For each query j,
//
//   num[j] = sum y g,   den[j] = sum g,   g = exp(-w ((qx - x)^2 + (qy - y)^2))
//
// as the general kernel, but g = exp(-w dx^2) exp(-w dy^2): per query, one
// exponential per column and per row (and width) instead of one per neuron,
// and the sums are row-wise dot products. The SIMD version puts one query
// in each lane (so a query's sums are the same bits whichever block of
// queries it is computed with); it needs caller scratch of
// lattice_gaussian_scratch_floats(columns) floats, columns = the span of
// columns the rows cover (max of col + len minus min of col).
//
// Accuracy against the scalar reference (double arithmetic on the same float
// inputs, exp of the whole exponent): each factor is within (5 |e_f| + 3)
// 2^-24 relative (e_f its exponent: the difference rounds once, which its
// square doubles, then two products and the rounded constant w log2(e);
// exp about 1 ulp), their product within one ulp more, and a row's float
// sum and the sum over rows add at most len_max + rows ulp, so
//   |den - den_ref| <= sum_i g_i (5 |e_x,i| + 5 |e_y,i| + 8 + len_max + rows) 2^-24 + n 2.1e-19,
// and the same for num with |y_i| g_i (and sum_i |y_i| 2.1e-19): a term is
// dropped when one of its two factors is below exp(-43) = 2.1e-19, so that
// their product never falls into float's denormals (slow on x86). With a
// PRBF denominator of order 1 that is far below any truncation error.
//
// Read-only inputs, nothing allocated or kept, no exceptions: any number of
// threads may call these at once (each with its own scratch).
#pragma once

#include <cstddef>
#include <cstdint>

namespace rbfnav::kernels {

/// Floats of scratch the SIMD version needs for rows spanning `columns`
/// lattice columns (two factors per column and width, one per lane).
std::size_t lattice_gaussian_scratch_floats(std::size_t columns) noexcept;

/// k queries (qx[j], qy[j]) against the lattice rows; writes num[j], den[j]
/// for j < k. SIMD (the best target of this CPU: gaussian_sums.hpp's
/// dispatch, force_simd_target included). h > 0; scratch: at least
/// lattice_gaussian_scratch_floats(columns) floats.
void lattice_gaussian_sums_batch_f32(std::size_t k, const float* qx, const float* qy, float h,
                                     std::size_t rows, const std::int32_t* row,
                                     const std::int32_t* col, const std::uint32_t* len,
                                     const float* y, float w_pos, float w_neg, double* num,
                                     double* den, float* scratch) noexcept;

/// The same, scalar reference: each neuron's term exp(-w d^2) in double.
void lattice_gaussian_sums_batch_f32_scalar(std::size_t k, const float* qx, const float* qy,
                                            float h, std::size_t rows, const std::int32_t* row,
                                            const std::int32_t* col, const std::uint32_t* len,
                                            const float* y, float w_pos, float w_neg,
                                            double* num, double* den) noexcept;

// ---- one query: the terms themselves ----------------------------------------
//
// For one query (a V(x), a TD update's support): every neuron's g, in the
// order of y, and the sums. SIMD over the columns of a row (the factors of
// 16 columns or rows in one vector), so one query costs a few vector
// exponentials however many neurons the rows hold. Accuracy of each g as
// above, (5 |e_x| + 5 |e_y| + 8) 2^-24 relative (and 0 where a factor is
// below exp(-43)); the sums, in float lanes, add at most n ulp:
//   |den - den_ref| <= sum_i g_i (5 |e_x,i| + 5 |e_y,i| + 8 + n) 2^-24 + n 2.1e-19,
// the same for num with |y_i|.

/// Floats of scratch lattice_gaussian_terms_f32 needs for `rows` rows
/// spanning `columns` columns.
std::size_t lattice_gaussian_terms_scratch_floats(std::size_t columns, std::size_t rows) noexcept;

/// The terms g[i] of query (qx, qy) (written to g, n = sum of len floats;
/// g may be nullptr), returning their sum; *num (if num is not nullptr)
/// gets sum_i y[i] g[i]. SIMD; scratch: at least
/// lattice_gaussian_terms_scratch_floats(columns, rows) floats.
double lattice_gaussian_terms_f32(float qx, float qy, float h, std::size_t rows, const std::int32_t* row,
                                  const std::int32_t* col, const std::uint32_t* len, const float* y,
                                  float w_pos, float w_neg, float* g, double* num, float* scratch) noexcept;

/// The same, scalar reference (each term in double, stored as float; the
/// sums in double).
double lattice_gaussian_terms_f32_scalar(float qx, float qy, float h, std::size_t rows, const std::int32_t* row,
                                         const std::int32_t* col, const std::uint32_t* len, const float* y,
                                         float w_pos, float w_neg, float* g, double* num) noexcept;

}  // namespace rbfnav::kernels
